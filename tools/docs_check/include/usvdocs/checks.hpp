#pragma once
/// @file checks.hpp
/// The documentation checks (docs/reliability.md#documentation): links and anchors of every
/// Markdown file, the repository paths the docs and the source comments name, and the `usv`
/// subcommands and flags docs/cli.md must describe.

#include "usvdocs/markdown.hpp"
#include "usvdocs/problem.hpp"
#include "usvdocs/repository.hpp"

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace usv::docs {

/// A tree with its Markdown files (`*.md`) parsed once.
class DocsTree {
 public:
  explicit DocsTree(Repository repository);

  const Repository& repository() const { return repository_; }
  const std::map<std::string, Markdown>& markdown() const { return markdown_; }
  /// Whether the Markdown file `file` has the anchor `anchor`.
  bool has_anchor(const std::string& file, const std::string& anchor) const;

 private:
  Repository repository_;
  std::map<std::string, Markdown> markdown_;
};

/// Every link of every Markdown file that is not a URL (no `scheme:`): its file must be in the
/// tree (relative to the linking file, or to the root when it starts with `/`) and its
/// `#anchor`, on a Markdown file, one of that file's anchors. A bare `#anchor` is the linking
/// file's own.
Report check_links(const DocsTree& tree);

/// Every repository path named in the code of the Markdown files (code spans and fenced blocks)
/// and in the comments of the source files (source_comments.hpp): a word (path_tokens.hpp) that
/// starts with a top-level folder of the tree, or, in a Markdown file, with `./`, `../` or a
/// folder beside the file, must be a file or folder of the tree; a `{a,b}` group stands for each
/// of its paths, a placeholder (`<name>`, `*`, `…`) for a name in the folder before it, which
/// must exist; a `#anchor` on a Markdown path is checked as a link's.
Report check_paths(const DocsTree& tree);

/// The `--help` text of `usv` followed by the words of a subcommand ({} for `usv` itself).
using HelpReader = std::function<std::string(const std::vector<std::string>& command)>;

/// A HelpReader that runs `<usv_binary> <command...> --help`.
HelpReader run_help(const std::string& usv_binary);

/// Every subcommand the help texts list, from `usv --help` down, must be named in `cli_md` (the
/// text of `cli_md_file`) as `usv <command words>`, and each of its flags (but `--help`) must
/// appear in a section (ATX heading to heading) of it that names the subcommand.
Report check_cli(const std::string& cli_md_file, std::string_view cli_md, const HelpReader& help);

}  // namespace usv::docs
