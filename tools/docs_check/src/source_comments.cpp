// Comments of source files, for the paths they name (docs/reliability.md#documentation).
#include "usvdocs/source_comments.hpp"

#include <cctype>

namespace usv::docs {
namespace {

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string base_name(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Appends `text[from, to)` as comment lines, the first on line `line`.
void add_comment(std::string_view text, std::size_t from, std::size_t to, int line,
                 std::vector<Span>& out) {
  std::size_t start = from;
  while (start <= to) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos || end > to) end = to;
    out.push_back({line++, std::string(text.substr(start, end - start))});
    if (end == to) break;
    start = end + 1;
  }
}

bool identifier_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// Whether the `"` at `at` opens a raw string: R, or u8R, uR, UR, LR, not ending a longer name.
bool raw_string(std::string_view text, std::size_t at) {
  if (at == 0 || text[at - 1] != 'R') return false;
  std::size_t begin = at - 1;
  while (begin > 0 && identifier_char(text[begin - 1])) --begin;
  const std::string_view prefix = text.substr(begin, at - 1 - begin);
  return prefix.empty() || prefix == "u8" || prefix == "u" || prefix == "U" || prefix == "L";
}

// The end of the literal opening at `at` (after its closing quote). Raw strings run to
// `)delimiter"`; a backslash escapes the next character in the others.
std::size_t literal_end(std::string_view text, std::size_t at) {
  const bool raw = text[at] == '"' && raw_string(text, at);
  if (raw) {
    const std::size_t open = text.find('(', at);
    if (open == std::string_view::npos) return text.size();
    // built by appending: GCC 12 at -O3 gives a false -Wrestrict on ")" + std::string&&
    std::string close = ")";
    close += text.substr(at + 1, open - at - 1);
    close += '"';
    const std::size_t end = text.find(close, open);
    return end == std::string_view::npos ? text.size() : end + close.size();
  }
  for (std::size_t k = at + 1; k < text.size(); ++k) {
    if (text[k] == '\\') {
      ++k;
    } else if (text[k] == text[at] || text[k] == '\n') {
      return k + 1;
    }
  }
  return text.size();
}

std::vector<Span> c_comments(std::string_view text) {
  std::vector<Span> out;
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    std::size_t end = i + 1;
    if (c == '/' && next == '/') {
      end = std::min(text.find('\n', i), text.size());
      add_comment(text, i + 2, end, line, out);
    } else if (c == '/' && next == '*') {
      const std::size_t close = text.find("*/", i + 2);
      end = close == std::string_view::npos ? text.size() : close + 2;
      add_comment(text, i + 2, close == std::string_view::npos ? text.size() : close, line, out);
    } else if (c == '"' ||
               (c == '\'' && (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1]))))) {
      // a ' after a digit or letter is a digit separator (1'000) or a prefix's quote (u8'x')
      end = literal_end(text, i);
    }
    for (std::size_t k = i; k < end; ++k) line += text[k] == '\n' ? 1 : 0;
    i = end;
  }
  return out;
}

std::vector<Span> hash_comments(std::string_view text) {
  std::vector<Span> out;
  int line = 1;
  for (std::size_t start = 0; start < text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view row = text.substr(start, end - start);
    const std::size_t first = row.find_first_not_of(" \t");
    if (first != std::string_view::npos && row[first] == '#') {
      out.push_back({line, std::string(row.substr(first + 1))});
    }
    start = end + 1;
  }
  return out;
}

}  // namespace

CommentStyle comment_style(const std::string& file, std::string_view text) {
  // a template (`usvpolicy.pc.in`) is commented as what it generates
  const std::string path = ends_with(file, ".in") ? file.substr(0, file.size() - 3) : file;
  for (const char* suffix : {".c", ".h", ".cpp", ".hpp"}) {
    if (ends_with(path, suffix)) return CommentStyle::kC;
  }
  for (const char* suffix : {".cmake", ".sh", ".py", ".toml", ".pc"}) {
    if (ends_with(path, suffix)) return CommentStyle::kHash;
  }
  const std::string name = base_name(path);
  if (name == "CMakeLists.txt" || name == ".clang-format" || text.substr(0, 2) == "#!") {
    return CommentStyle::kHash;
  }
  return CommentStyle::kNone;
}

std::vector<Span> comments_of(std::string_view text, CommentStyle style) {
  switch (style) {
    case CommentStyle::kC:
      return c_comments(text);
    case CommentStyle::kHash:
      return hash_comments(text);
    case CommentStyle::kNone:
      break;
  }
  return {};
}

}  // namespace usv::docs
