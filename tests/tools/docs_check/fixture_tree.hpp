#pragma once
// A small tree of files in a test's scratch folder, for the documentation checks: the inputs are
// inline, so no fixture of broken links lies in the repository for its own check to find.

#include "support/scratch_dir.hpp"
#include "usvdocs/checks.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace usv::test {

class FixtureTree {
 public:
  /// Writes each (path, text) into the scratch folder, making the folders between.
  explicit FixtureTree(const std::map<std::string, std::string>& files) {
    for (const auto& [path, text] : files) {
      const std::filesystem::path file = dir_.path() / path;
      std::filesystem::create_directories(file.parent_path());
      std::ofstream(file, std::ios::binary) << text;
    }
  }

  docs::DocsTree tree() const { return docs::DocsTree(docs::Repository::walk(dir_.path())); }

 private:
  ScratchDir dir_;
};

/// The problems of a report as docs_check prints them.
inline std::vector<std::string> formatted(const docs::Report& report) {
  std::vector<std::string> lines;
  for (const docs::Problem& problem : report.problems) lines.push_back(docs::format(problem));
  return lines;
}

}  // namespace usv::test
