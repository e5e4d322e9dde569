#pragma once
/// @file markdown.hpp
/// What the documentation checker reads from a Markdown file (GitHub-flavoured, as GitHub renders
/// the repository): heading anchors, link destinations, code, and the sections between headings.

#include <string>
#include <string_view>
#include <vector>

namespace usv::docs {

/// A piece of a document and the 1-based line it starts on.
struct Span {
  int line = 0;
  std::string text;
};

struct Markdown {
  /// The anchors GitHub gives the file: each heading's slug (github_slug) in order, a repeated
  /// slug suffixed -1, -2, ..., then the ids of `<a id="...">` and `<a name="...">` tags.
  std::vector<std::string> anchors;
  /// The destinations of inline links and images (`[text](dest)`, `![alt](dest)`), reference
  /// definitions (`[label]: dest`) and `href="dest"` / `src="dest"` attributes, as written.
  std::vector<Span> links;
  /// Inline code spans (line endings as spaces) and each line of the fenced code blocks.
  std::vector<Span> code;
  /// The raw text from each ATX heading (`#` to `######`) up to the next one (the first span
  /// starts at the top of the file when text comes before the first heading).
  std::vector<Span> sections;
};

/// Parses `text`. Fenced code blocks hold no headings and no links; code spans hold no links.
/// Indented code blocks are read as prose (the docs indent only list continuations).
Markdown parse_markdown(std::string_view text);

/// The anchor GitHub derives from a heading's rendered text (github-slugger): lowercased, every
/// character dropped that is not a letter, digit, mark, connector (`_`), `-` or space, then each
/// space turned into `-`. Outside ASCII, letters and digits are kept and the punctuation and
/// symbol blocks dropped (Latin-1 signs, General Punctuation, currency, arrows, mathematical and
/// technical symbols, shapes, dingbats, emoji).
std::string github_slug(std::string_view rendered_text);

/// The text GitHub renders for a heading's inline Markdown: code spans kept verbatim without
/// their backticks, links and images reduced to their text, HTML tags, backslashes before
/// punctuation, `*` and emphasis `_` (not within a word) removed.
std::string rendered_heading(std::string_view markdown);

}  // namespace usv::docs
