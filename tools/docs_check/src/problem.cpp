// Problems of the documentation check and the tree it reads (docs/reliability.md#documentation).
#include "usvdocs/problem.hpp"

#include "usvdocs/checks.hpp"

#include <algorithm>

namespace usv::docs {

std::string format(const Problem& problem) {
  static const char* const kKinds[] = {"broken link", "broken anchor", "missing path",
                                       "undocumented command", "undocumented flag"};
  // appended piece by piece: GCC 12 at -O3 gives a false -Wrestrict on "literal" + std::string&&
  std::string out = problem.file;
  if (problem.line > 0) {
    out += ':';
    out += std::to_string(problem.line);
  }
  out += ": ";
  out += kKinds[static_cast<int>(problem.kind)];
  out += ": ";
  out += problem.detail;
  return out;
}

void Report::merge(const Report& other) {
  problems.insert(problems.end(), other.problems.begin(), other.problems.end());
  links += other.links;
  anchors += other.anchors;
  paths += other.paths;
  commands += other.commands;
  flags += other.flags;
}

int Report::count(Kind kind) const {
  return static_cast<int>(std::count_if(problems.begin(), problems.end(),
                                        [&](const Problem& p) { return p.kind == kind; }));
}

DocsTree::DocsTree(Repository repository) : repository_(std::move(repository)) {
  for (const std::string& file : repository_.files()) {
    if (file.size() > 3 && file.compare(file.size() - 3, 3, ".md") == 0) {
      markdown_.emplace(file, parse_markdown(repository_.read(file)));
    }
  }
}

bool DocsTree::has_anchor(const std::string& file, const std::string& anchor) const {
  const auto md = markdown_.find(file);
  if (md == markdown_.end()) return false;
  return std::find(md->second.anchors.begin(), md->second.anchors.end(), anchor) !=
         md->second.anchors.end();
}

}  // namespace usv::docs
