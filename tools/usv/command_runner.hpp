#pragma once
// Runs `usv` subcommands as child processes of the running binary, for `usv report`: each step
// of the reproduction is the documented command a user would type, and the report lists them.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace usv::cli {

class CommandRunner {
 public:
  /// `usv` is the path of this program (/proc/self/exe).
  CommandRunner();
  /// Runs `usv <arguments>` and returns its standard output; throws InputError with the command
  /// and the tail of its output when it exits non-zero. Standard error passes through.
  std::string run(const std::string& arguments);
  /// Runs every command, at most `jobs` at a time, and returns their outputs in order; the first
  /// failure (in order) is thrown once all have finished. `on_done(finished, total)`, when
  /// given, is called (from one thread at a time) after each command ends.
  std::vector<std::string> run_all(
      const std::vector<std::string>& arguments, int jobs,
      const std::function<void(std::size_t, std::size_t)>& on_done = {});
  /// Every command run so far, as `usv ...`, in order.
  const std::vector<std::string>& log() const { return log_; }

 private:
  std::string binary_;
  std::vector<std::string> log_;
  std::string execute(const std::string& arguments) const;
};

}  // namespace usv::cli
