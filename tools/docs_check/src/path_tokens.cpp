// The repository paths named in prose and comments (docs/reliability.md#documentation).
#include "usvdocs/path_tokens.hpp"

#include <algorithm>
#include <cctype>

namespace usv::docs {
namespace {

constexpr std::string_view kEllipsis = "\xE2\x80\xA6";  // …

bool path_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 ||
         std::string_view("_-.+~@%/#").find(c) != std::string_view::npos;
}

// The end of a `<...>` or `{...}` group opening at `at`, when it closes before any space.
std::size_t group_end(std::string_view text, std::size_t at, char close) {
  for (std::size_t k = at + 1; k < text.size(); ++k) {
    if (text[k] == close) return k + 1;
    if (std::isspace(static_cast<unsigned char>(text[k])) != 0 || text[k] == text[at]) break;
  }
  return std::string_view::npos;
}

std::size_t word_end(std::string_view text, std::size_t at) {
  std::size_t j = at;
  while (j < text.size()) {
    const char c = text[j];
    if (path_char(c) || c == '*') {
      ++j;
    } else if (text.substr(j, kEllipsis.size()) == kEllipsis) {
      j += kEllipsis.size();
    } else if (c == '<' || c == '{') {
      const std::size_t end = group_end(text, j, c == '<' ? '>' : '}');
      if (end == std::string_view::npos) break;
      j = end;
    } else {
      break;
    }
  }
  while (j > at && text[j - 1] == '.' &&
         text.substr(at, j - at).find("...") == std::string_view::npos) {
    --j;
  }
  return j;
}

}  // namespace

std::vector<std::string> path_tokens(std::string_view text,
                                     const std::vector<std::string>& starts) {
  std::vector<std::string> words;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i > 0 && path_char(text[i - 1])) continue;
    for (const std::string& start : starts) {
      if (text.substr(i, start.size()) != start) continue;
      const std::size_t end = word_end(text, i);
      words.emplace_back(text.substr(i, end - i));
      i = end;
      break;
    }
  }
  return words;
}

std::vector<std::string> expand_braces(const std::string& word) {
  const std::size_t open = word.find('{');
  const std::size_t close = open == std::string::npos ? open : word.find('}', open);
  if (close == std::string::npos) return {word};
  std::vector<std::string> paths;
  const std::string head = word.substr(0, open);
  const std::string tail = word.substr(close + 1);
  std::size_t from = open + 1;
  while (from <= close) {
    std::size_t comma = word.find(',', from);
    if (comma == std::string::npos || comma > close) comma = close;
    for (std::string& path : expand_braces(head + word.substr(from, comma - from) + tail)) {
      paths.push_back(std::move(path));
    }
    from = comma + 1;
  }
  return paths;
}

std::optional<std::string> placeholder_folder(const std::string& word) {
  std::size_t first = word.find_first_of("<*");
  first = std::min({first, word.find(kEllipsis), word.find("...")});
  if (first == std::string::npos) return std::nullopt;
  const std::size_t slash = word.rfind('/', first);
  return slash == std::string::npos ? std::string() : word.substr(0, slash + 1);
}

}  // namespace usv::docs
