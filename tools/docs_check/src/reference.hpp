#pragma once
// One reference to a place of the tree, a link's or a named path's: the anchor rule both share
// (docs/reliability.md#documentation).

#include "usvdocs/checks.hpp"

#include <string>
#include <string_view>

namespace usv::docs::detail {

/// `%XX` escapes decoded, as a browser does before matching a file or a fragment.
std::string percent_decoded(std::string_view text);

/// Whether `path` names a Markdown file, whose anchors are the headings GitHub renders.
bool is_markdown(const std::string& path);

/// Checks `anchor` against the Markdown file `target` (nothing for other files, whose anchors
/// GitHub makes from line numbers), counting it and adding a broken anchor made at
/// `file`:`line`, written as `written`.
void check_anchor(const DocsTree& tree, const std::string& target, const std::string& anchor,
                  const std::string& written, const std::string& file, int line, Report& report);

}  // namespace usv::docs::detail
