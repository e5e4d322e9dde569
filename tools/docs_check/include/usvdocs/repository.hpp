#pragma once
/// @file repository.hpp
/// The files a checked tree holds: the tracked files of a git checkout, or every file below a
/// folder (the tests' scratch trees). References resolve against this list, not against whatever
/// a working copy happens to hold, so a path to an untracked local file fails here as it would
/// in a fresh clone.

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace usv::docs {

class Repository {
 public:
  /// A tree of `files` (paths relative to `root`, `/`-separated) rooted at `root`.
  Repository(std::filesystem::path root, std::vector<std::string> files);

  /// The files `git ls-files` lists in the checkout at `root`. Throws std::runtime_error when
  /// git cannot list them (not a checkout, no git).
  static Repository tracked(const std::filesystem::path& root);
  /// Every regular file below `root`.
  static Repository walk(const std::filesystem::path& root);

  const std::filesystem::path& root() const { return root_; }
  /// The files, sorted.
  const std::set<std::string>& files() const { return files_; }

  /// Whether `path` (normalised, relative to the root, no trailing `/`) is a file of the tree or
  /// a folder holding one.
  bool exists(const std::string& path) const;
  /// Whether `path` is a folder holding a file of the tree.
  bool is_folder(const std::string& path) const;
  /// The bytes of a file of the tree, at most `max_bytes` of them (empty when it cannot be read).
  std::string read(const std::string& path, std::size_t max_bytes = std::string::npos) const;

 private:
  std::filesystem::path root_;
  std::set<std::string> files_;
};

/// `path` with `.` and empty components dropped and each `..` taking off the component before
/// it ("" for the root itself); nothing when a `..` would leave the root (a reference outside
/// the repository).
std::optional<std::string> normalize(const std::string& path);

/// The folder part of a repository-relative file path (`docs` for `docs/cli.md`, "" at the root).
std::string folder_of(const std::string& file);

}  // namespace usv::docs
