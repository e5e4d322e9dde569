// The `usv` program's help texts, read for its subcommands and flags
// (docs/reliability.md#documentation).
#include "usvdocs/cli_help.hpp"

#include "usvdocs/checks.hpp"

#include <array>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace usv::docs {
namespace {

// The flag an option entry (`-o,--out TEXT REQUIRED   description`) is documented by.
std::string flag_of(const std::string& entry) {
  const std::string names = entry.substr(0, entry.find(' '));
  std::string first;
  std::stringstream in(names);
  for (std::string name; std::getline(in, name, ',');) {
    if (name.rfind("--", 0) == 0) return name;
    if (first.empty()) first = name;
  }
  return first;
}

}  // namespace

CommandHelp parse_help(std::string_view help) {
  CommandHelp out;
  std::string group;  // empty before the first group header
  std::stringstream in{std::string(help)};
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] != ' ' && line.back() == ':') {
      group = line.substr(0, line.size() - 1);
      continue;
    }
    // an entry is indented by exactly two spaces; deeper lines continue a description
    if (group.empty() || line.size() < 3 || line.compare(0, 2, "  ") != 0 || line[2] == ' ') {
      continue;
    }
    const std::string entry = line.substr(2);
    if (entry[0] == '-') {
      out.flags.push_back(flag_of(entry));
    } else if (group != "Positionals" && group != "POSITIONALS") {
      out.subcommands.push_back(entry.substr(0, entry.find(' ')));
    }
  }
  return out;
}

HelpReader run_help(const std::string& usv_binary) {
  return [usv_binary](const std::vector<std::string>& command) {
    std::string line = "'" + usv_binary + "'";
    for (const std::string& word : command) line += " '" + word + "'";
    line += " --help 2>&1";
    FILE* pipe = popen(line.c_str(), "r");
    if (pipe == nullptr) throw std::runtime_error("cannot run: " + line);
    std::string output;
    std::array<char, 4096> buffer;
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
      output.append(buffer.data(), n);
    const int status = pclose(pipe);
    if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      throw std::runtime_error("failed: " + line + "\n" + output);
    }
    return output;
  };
}

}  // namespace usv::docs
