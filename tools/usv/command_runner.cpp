// usv report's child processes: popen of this very binary.
#include "command_runner.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

namespace usv::cli {

CommandRunner::CommandRunner() : binary_(std::filesystem::read_symlink("/proc/self/exe")) {}

std::string CommandRunner::run(const std::string& arguments) {
  log_.push_back("usv " + arguments);
  return execute(arguments);
}

std::vector<std::string> CommandRunner::run_all(
    const std::vector<std::string>& arguments, int jobs,
    const std::function<void(std::size_t, std::size_t)>& on_done) {
  for (const std::string& a : arguments) log_.push_back("usv " + a);
  std::vector<std::string> outputs(arguments.size());
  std::vector<std::exception_ptr> failures(arguments.size());
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex progress;
  std::vector<std::thread> workers;
  for (int j = 0; j < std::max(1, jobs); ++j) {
    workers.emplace_back([&] {
      for (std::size_t i = next++; i < arguments.size(); i = next++) {
        try {
          outputs[i] = execute(arguments[i]);
        } catch (...) {
          failures[i] = std::current_exception();
        }
        const std::lock_guard<std::mutex> lock(progress);
        ++finished;
        if (on_done) on_done(finished, arguments.size());
      }
    });
  }
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& f : failures) {
    if (f) std::rethrow_exception(f);
  }
  return outputs;
}

std::string CommandRunner::execute(const std::string& arguments) const {
  const std::string line = "'" + binary_ + "' " + arguments;
  FILE* pipe = popen(line.c_str(), "r");
  if (pipe == nullptr) throw InputError("report: cannot run `usv " + arguments + "`");
  std::string output;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = pclose(pipe);
  if (status != 0) {
    const std::string tail = output.size() > 2000 ? output.substr(output.size() - 2000) : output;
    throw InputError("report: `usv " + arguments + "` failed (status " + std::to_string(status) +
                     ")\n" + tail);
  }
  return output;
}

}  // namespace usv::cli
