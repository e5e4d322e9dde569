#pragma once
// Scratch paths of the tests, all under the system temporary folder and all from here: CTest
// runs the tests of a suite in parallel processes, and two suites (or two build trees) may run
// at once, so no test may name a fixed temporary path (ScratchPaths.NoTestNamesAFixedOne checks
// that none does). A name holds the process id and a count of this process's calls.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace usv::test {

/// "<temporary folder>/usv_<stem>_<pid>_<n>": a path no other call, test or live process gets
/// (nothing is created there; a killed run's leftover under a reused pid is the callers' to
/// clear, as the two below do).
inline std::filesystem::path unique_scratch_path(const std::string& stem) {
  static std::atomic<unsigned> calls{0};
  return std::filesystem::temp_directory_path() /
         ("usv_" + stem + "_" + std::to_string(::getpid()) + "_" + std::to_string(calls++));
}

/// A fresh folder at unique_scratch_path(stem), removed when the process exits (each CTest test
/// is a process of its own): for helpers that hand out paths. A test's own folder is a
/// ScratchDir, removed with the object.
inline std::filesystem::path scratch_folder(const std::string& stem) {
  struct Made {
    std::mutex lock;
    std::vector<std::filesystem::path> folders;
    ~Made() {
      std::error_code ignored;
      for (const auto& f : folders) std::filesystem::remove_all(f, ignored);
    }
  };
  static Made made;
  const std::filesystem::path path = unique_scratch_path(stem);
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  const std::lock_guard<std::mutex> hold(made.lock);
  made.folders.push_back(path);
  return path;
}

/// A fresh folder per object, named after the running test, removed with the object.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = unique_scratch_path(info != nullptr
                                    ? std::string(info->test_suite_name()) + "_" + info->name()
                                    : std::string("scratch"));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }
  /// Names of the entries in the folder, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_)) {
      names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace usv::test
