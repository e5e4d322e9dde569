// Reading a Markdown file for its anchors, links, code and sections
// (docs/reliability.md#documentation).
#include "usvdocs/markdown.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <regex>

namespace usv::docs {
namespace {

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// A fence opens or closes a code block: three or more ` or ~ after any indentation (fences
// inside list items are indented with the item).
std::string_view fence_of(std::string_view line) {
  const std::string_view t = trim(line);
  if (t.size() < 3 || (t[0] != '`' && t[0] != '~')) return {};
  const std::size_t run = t.find_first_not_of(t[0]);
  const std::string_view fence = t.substr(0, run == std::string_view::npos ? t.size() : run);
  return fence.size() >= 3 ? fence : std::string_view{};
}

// The text of an ATX heading (`## text ##`, at most three spaces of indentation), if it is one.
std::optional<std::string_view> atx_heading(std::string_view line) {
  const std::size_t indent = line.find_first_not_of(' ');
  if (indent == std::string_view::npos || indent > 3 || line[indent] != '#') return std::nullopt;
  const std::size_t hashes = line.find_first_not_of('#', indent);
  const std::size_t level = (hashes == std::string_view::npos ? line.size() : hashes) - indent;
  if (level > 6 ||
      (hashes != std::string_view::npos && line[hashes] != ' ' && line[hashes] != '\t')) {
    return std::nullopt;
  }
  std::string_view text = trim(hashes == std::string_view::npos ? "" : line.substr(hashes));
  // a closing run of #s preceded by a space is not part of the text
  const std::size_t closing = text.find_last_not_of('#');
  if (closing == std::string_view::npos) return std::string_view{};
  if (closing + 1 < text.size() && (text[closing] == ' ' || text[closing] == '\t')) {
    text = trim(text.substr(0, closing));
  }
  return text;
}

// A setext underline (`===` or `---` alone) turns the paragraph line above it into a heading.
bool setext_underline(std::string_view line, std::string_view above) {
  const std::string_view t = trim(line);
  if (t.empty() || line.find_first_not_of(' ') > 3 || (t[0] != '=' && t[0] != '-')) return false;
  if (t.find_first_not_of(t[0]) != std::string_view::npos) return false;
  const std::string_view a = trim(above);
  return !a.empty() && !atx_heading(above) && a[0] != '-' && a[0] != '*' && a[0] != '>' &&
         a[0] != '|' && !std::isdigit(static_cast<unsigned char>(a[0]));
}

// github-slugger: a repeated slug gets the next free -N suffix of its base.
class Slugger {
 public:
  std::string add(const std::string& base) {
    std::string slug = base;
    while (occurrences_.count(slug) > 0) slug = base + "-" + std::to_string(++occurrences_[base]);
    occurrences_[slug] = 0;
    return slug;
  }

 private:
  std::map<std::string, int> occurrences_;
};

// Headings, sections and fenced code of `lines`; `prose` gets every line outside a fenced block
// (fence lines and code lines as empty lines, so line numbers hold).
void read_blocks(const std::vector<std::string_view>& lines, Markdown& md, std::string& prose) {
  Slugger slugger;
  std::string_view open_fence;
  std::string section;
  int section_line = 1;
  const auto start_section = [&](int line) {
    if (!section.empty() || line > 1) md.sections.push_back({section_line, section});
    section.clear();
    section_line = line;
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    const int number = static_cast<int>(i) + 1;
    const std::string_view fence = fence_of(line);
    if (!open_fence.empty()) {
      const bool closes = fence.size() >= open_fence.size() && fence[0] == open_fence[0] &&
                          trim(line).size() == fence.size();
      if (closes) {
        open_fence = {};
      } else {
        md.code.push_back({number, std::string(line)});
      }
      prose += '\n';
    } else if (!fence.empty()) {
      open_fence = fence;
      prose += '\n';
    } else {
      if (const auto text = atx_heading(line)) {
        start_section(number);
        md.anchors.push_back(slugger.add(github_slug(rendered_heading(*text))));
      } else if (i > 0 && setext_underline(line, lines[i - 1]) && fence_of(lines[i - 1]).empty()) {
        md.anchors.push_back(slugger.add(github_slug(rendered_heading(trim(lines[i - 1])))));
      }
      prose.append(line);
      prose += '\n';
    }
    section.append(line);
    section += '\n';
  }
  md.sections.push_back({section_line, section});
}

}  // namespace

namespace {

int line_at(const std::vector<std::size_t>& line_starts, std::size_t pos) {
  return static_cast<int>(std::upper_bound(line_starts.begin(), line_starts.end(), pos) -
                          line_starts.begin());
}

// Takes the code spans out of `prose` into md.code, leaving spaces (and the line endings) where
// they were, so that what is left is the text links are read from. A span does not cross a
// blank line (it would cross paragraphs); an unmatched backtick run is text.
std::string take_code_spans(const std::string& prose, const std::vector<std::size_t>& starts,
                            Markdown& md) {
  std::string plain = prose;
  for (std::size_t i = 0; i < prose.size();) {
    if (prose[i] == '\\' && i + 1 < prose.size()) {
      i += 2;
      continue;
    }
    if (prose[i] != '`') {
      ++i;
      continue;
    }
    const std::size_t run_end = prose.find_first_not_of('`', i);
    const std::size_t run = (run_end == std::string::npos ? prose.size() : run_end) - i;
    std::size_t close = i + run;
    std::size_t paragraph_end = prose.find("\n\n", i);
    if (paragraph_end == std::string::npos) paragraph_end = prose.size();
    // the next run of exactly `run` backticks closes the span
    while ((close = prose.find('`', close)) != std::string::npos && close < paragraph_end) {
      const std::size_t end = prose.find_first_not_of('`', close);
      const std::size_t length = (end == std::string::npos ? prose.size() : end) - close;
      if (length == run) break;
      close += length;
    }
    if (close == std::string::npos || close >= paragraph_end) {
      i += run;
      continue;
    }
    std::string content = prose.substr(i + run, close - i - run);
    for (char& c : content) c = c == '\n' ? ' ' : c;
    if (content.size() >= 2 && content.front() == ' ' && content.back() == ' ' &&
        content.find_first_not_of(' ') != std::string::npos) {
      content = content.substr(1, content.size() - 2);
    }
    md.code.push_back({line_at(starts, i), content});
    for (std::size_t k = i; k < close + run; ++k) plain[k] = plain[k] == '\n' ? '\n' : ' ';
    i = close + run;
  }
  return plain;
}

// The destination after `](` at `pos`: up to whitespace or the `)` that balances the link.
std::string destination_at(const std::string& text, std::size_t pos) {
  while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\n')) ++pos;
  if (pos < text.size() && text[pos] == '<') {
    const std::size_t close = text.find('>', pos);
    return close == std::string::npos ? "" : text.substr(pos + 1, close - pos - 1);
  }
  int depth = 0;
  std::size_t end = pos;
  for (; end < text.size(); ++end) {
    const char c = text[end];
    if (c == ' ' || c == '\n' || c == '\t') break;
    if (c == '(') ++depth;
    if (c == ')' && depth-- == 0) break;
  }
  return text.substr(pos, end - pos);
}

void read_links(const std::string& plain, const std::vector<std::size_t>& starts, Markdown& md) {
  for (std::size_t at = plain.find("]("); at != std::string::npos; at = plain.find("](", at + 2)) {
    md.links.push_back({line_at(starts, at), destination_at(plain, at + 2)});
  }
  static const std::regex reference(R"((^|\n) {0,3}\[[^\]\n]+\]:[ \t]*<?([^ \t\n>]+))");
  static const std::regex attribute(R"re(\b(href|src)="([^"]*)")re");
  static const std::regex html_anchor(R"re(<a\s+(id|name)="([^"]*)")re");
  for (std::sregex_iterator m(plain.begin(), plain.end(), reference), end; m != end; ++m) {
    md.links.push_back({line_at(starts, m->position(2)), m->str(2)});
  }
  for (std::sregex_iterator m(plain.begin(), plain.end(), attribute), end; m != end; ++m) {
    md.links.push_back({line_at(starts, m->position(2)), m->str(2)});
  }
  for (std::sregex_iterator m(plain.begin(), plain.end(), html_anchor), end; m != end; ++m) {
    md.anchors.push_back(m->str(2));
  }
}

}  // namespace

Markdown parse_markdown(std::string_view text) {
  Markdown md;
  std::string prose;
  read_blocks(split_lines(text), md, prose);
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 0; i < prose.size(); ++i) {
    if (prose[i] == '\n') starts.push_back(i + 1);
  }
  const std::string plain = take_code_spans(prose, starts, md);
  read_links(plain, starts, md);
  return md;
}

}  // namespace usv::docs
