#pragma once
/// @file problem.hpp
/// What the documentation checker reports: one problem per broken reference, each with the file
/// and line that makes it, and the counts of what was checked.

#include <string>
#include <vector>

namespace usv::docs {

/// The kind of a broken reference, one per rule of docs/reliability.md#documentation.
enum class Kind {
  kLink,     ///< a relative link whose file does not exist
  kAnchor,   ///< a `#anchor` that matches no heading of its file
  kPath,     ///< a repository path named in a document or a comment that does not exist
  kCommand,  ///< a `usv` subcommand that docs/cli.md never names
  kFlag,     ///< a flag of a subcommand missing from the sections of docs/cli.md that name it
};

/// One broken reference: the repository-relative file that makes it, its 1-based line (0 when the
/// problem belongs to the file as a whole) and what is wrong.
struct Problem {
  std::string file;
  int line = 0;
  Kind kind = Kind::kLink;
  std::string detail;
};

/// `file:line: <kind>: <detail>` (no line when it is 0), the form a compiler prints, so an
/// editor can jump to it.
std::string format(const Problem& problem);

/// The problems found and how many references of each kind were checked.
struct Report {
  std::vector<Problem> problems;
  int links = 0;
  int anchors = 0;
  int paths = 0;
  int commands = 0;
  int flags = 0;

  /// Appends the problems and adds the counts of `other`.
  void merge(const Report& other);
  /// How many of the problems are of `kind`.
  int count(Kind kind) const;
};

}  // namespace usv::docs
