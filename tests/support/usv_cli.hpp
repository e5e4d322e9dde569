#pragma once
// Runs the built `usv` program, for the command-line tests. CTest sets USV_BINARY_DIR.

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace usv::test {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout, and stderr unless left out
};

/// Runs a shell command, stdout and stderr.
inline CommandResult run(const std::string& shell_command) {
  const std::string command = shell_command + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  return CommandResult{WEXITSTATUS(status), output};
}

inline CommandResult usv(const std::string& arguments, bool with_stderr = true) {
  const std::string command = std::string(std::getenv("USV_BINARY_DIR")) + "/usv " + arguments +
                              (with_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  return CommandResult{WEXITSTATUS(status), output};
}

/// The whole content of a file (empty when it cannot be read): comparing outputs byte for byte.
inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace usv::test
