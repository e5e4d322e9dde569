#pragma once
// Runs `usv` subcommands as child processes of the running binary, for `usv report`: each step
// of the reproduction is the documented command a user would type, and the report lists them.
// Under mpirun the report deals its commands out over the ranks (run_over_ranks); every child
// is one process of its own (the launcher's variables are removed from its environment).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace usv::rl::dist {
class Communicator;
}

namespace usv::cli {

class CommandRunner {
 public:
  /// `usv` is the path of this program (/proc/self/exe).
  CommandRunner();
  /// Runs `usv <arguments>` and returns its standard output; throws InputError with the command
  /// and the tail of its output when it exits non-zero. Standard error passes through.
  std::string run(const std::string& arguments);
  /// Runs every command, at most `jobs` at a time, and returns their outputs in order; the first
  /// failure (in order) is thrown, as InputError, once all have finished. `on_done(finished,
  /// total)`, when given, is called (from one thread at a time) after each command ends.
  std::vector<std::string> run_all(
      const std::vector<std::string>& arguments, int jobs,
      const std::function<void(std::size_t, std::size_t)>& on_done = {});
  /// run_all over the ranks of `comm`: rank r runs commands r, r + R, r + 2R, ... (`jobs` at a
  /// time), and every rank returns every output in order. A failure on any rank is thrown on
  /// every rank once all have finished; `on_done` counts this rank's own commands.
  std::vector<std::string> run_over_ranks(
      const std::vector<std::string>& arguments, int jobs, const rl::dist::Communicator& comm,
      const std::function<void(std::size_t, std::size_t)>& on_done = {});
  /// Every command run so far, as `usv ...`, in order.
  const std::vector<std::string>& log() const { return log_; }

 private:
  std::string binary_;
  std::string launcher_unset_;  // `env -u ...` of the MPI launcher's variables, when set
  std::vector<std::string> log_;
  std::string execute(const std::string& arguments) const;
  // Every command, `jobs` at a time; failures[i] is command i's error message or empty.
  std::vector<std::string> execute_all(const std::vector<std::string>& arguments, int jobs,
                                       const std::function<void(std::size_t, std::size_t)>& on_done,
                                       std::vector<std::string>& failures) const;
};

}  // namespace usv::cli
