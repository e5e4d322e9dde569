#pragma once
// A long command's progress (usv report, usv sil): a line with the stage, its count and an ETA
// on a terminal (stderr), nothing in CI or into a file.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>
#include <utility>

namespace usv::cli {

class Progress {
 public:
  explicit Progress(std::string command = "usv report")
      : shown_(isatty(fileno(stderr)) != 0 && std::getenv("CI") == nullptr),
        command_(std::move(command)) {}
  void stage(const std::string& what, std::size_t done, std::size_t total) {
    if (!shown_) return;
    const double spent = std::chrono::duration<double>(clock::now() - stage_start_).count();
    const double eta = done > 0 ? spent / done * (total - done) : 0;
    std::fprintf(stderr, "\r%s: %s %zu/%zu, %3.0f min elapsed, ETA %3.0f min   ", command_.c_str(),
                 what.c_str(), done, total, elapsed() / 60, eta / 60);
    if (done == total) std::fprintf(stderr, "\n");
  }
  void begin_stage() { stage_start_ = clock::now(); }

 private:
  using clock = std::chrono::steady_clock;
  double elapsed() const { return std::chrono::duration<double>(clock::now() - start_).count(); }
  bool shown_;
  std::string command_;
  clock::time_point start_ = clock::now(), stage_start_ = clock::now();
};

}  // namespace usv::cli
