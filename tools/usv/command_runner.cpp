// usv report's child processes: popen of this very binary.
#include "command_runner.hpp"

#include "usvrl/dist/communicator.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>

namespace usv::cli {
namespace {

// Outputs between ranks: each string as its decimal length, a newline, then its bytes.
void put_text(std::string& out, const std::string& text) {
  out += std::to_string(text.size()) + "\n" + text;
}

std::string get_text(const std::string& in, std::size_t& at) {
  const std::size_t newline = in.find('\n', at);
  const std::size_t n = std::stoull(in.substr(at, newline - at));
  at = newline + 1 + n;
  return in.substr(newline + 1, n);
}

}  // namespace

CommandRunner::CommandRunner() : binary_(std::filesystem::read_symlink("/proc/self/exe")) {
  // a child started with these would take itself for a rank of the report's MPI job
  for (const char* name : rl::dist::launcher_variables()) {
    if (std::getenv(name) != nullptr) launcher_unset_ += std::string(" -u ") + name;
  }
  if (!launcher_unset_.empty()) launcher_unset_ = "env" + launcher_unset_ + " ";
}

std::string CommandRunner::run(const std::string& arguments) {
  log_.push_back("usv " + arguments);
  return execute(arguments);
}

std::vector<std::string> CommandRunner::run_all(
    const std::vector<std::string>& arguments, int jobs,
    const std::function<void(std::size_t, std::size_t)>& on_done) {
  for (const std::string& a : arguments) log_.push_back("usv " + a);
  std::vector<std::string> failures;
  std::vector<std::string> outputs = execute_all(arguments, jobs, on_done, failures);
  for (const std::string& f : failures) {
    if (!f.empty()) throw InputError(f);
  }
  return outputs;
}

std::vector<std::string> CommandRunner::run_over_ranks(
    const std::vector<std::string>& arguments, int jobs, const rl::dist::Communicator& comm,
    const std::function<void(std::size_t, std::size_t)>& on_done) {
  if (comm.size() == 1) return run_all(arguments, jobs, on_done);
  for (const std::string& a : arguments) log_.push_back("usv " + a);
  std::vector<std::string> mine;
  for (std::size_t i = comm.rank(); i < arguments.size(); i += comm.size()) {
    mine.push_back(arguments[i]);
  }
  std::vector<std::string> failures;
  const std::vector<std::string> outputs = execute_all(mine, jobs, on_done, failures);
  std::string sent;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    put_text(sent, failures[i]);
    put_text(sent, outputs[i]);
  }
  const std::vector<std::string> parts = comm.allgather_variable(sent);
  std::vector<std::string> all(arguments.size()), all_failures(arguments.size());
  for (int r = 0; r < comm.size(); ++r) {
    std::size_t at = 0;
    for (std::size_t i = r; i < arguments.size(); i += comm.size()) {
      all_failures[i] = get_text(parts[r], at);
      all[i] = get_text(parts[r], at);
    }
  }
  for (const std::string& f : all_failures) {
    if (!f.empty()) throw InputError(f);
  }
  return all;
}

std::vector<std::string> CommandRunner::execute_all(
    const std::vector<std::string>& arguments, int jobs,
    const std::function<void(std::size_t, std::size_t)>& on_done,
    std::vector<std::string>& failures) const {
  std::vector<std::string> outputs(arguments.size());
  failures.assign(arguments.size(), std::string());
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex progress;
  std::vector<std::thread> workers;
  for (int j = 0; j < std::max(1, jobs); ++j) {
    workers.emplace_back([&] {
      for (std::size_t i = next++; i < arguments.size(); i = next++) {
        try {
          outputs[i] = execute(arguments[i]);
        } catch (const std::exception& e) {
          failures[i] = e.what();
        }
        const std::lock_guard<std::mutex> lock(progress);
        ++finished;
        if (on_done) on_done(finished, arguments.size());
      }
    });
  }
  for (std::thread& w : workers) w.join();
  return outputs;
}

std::string CommandRunner::execute(const std::string& arguments) const {
  const std::string line = launcher_unset_ + "'" + binary_ + "' " + arguments;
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
