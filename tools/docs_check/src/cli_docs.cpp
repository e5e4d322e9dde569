// docs/cli.md against the `usv` program's subcommands and flags
// (docs/reliability.md#documentation).
#include "usvdocs/checks.hpp"
#include "usvdocs/cli_help.hpp"

#include <cctype>

namespace usv::docs {
namespace {

// Whitespace runs (line breaks of a paragraph or a code span included) as one space, so a
// command written across a line break is still found.
std::string collapsed(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
    if (!space) {
      out += c;
    } else if (!out.empty() && out.back() != ' ') {
      out += ' ';
    }
  }
  return out;
}

bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_';
}

// Whether `text` holds `word` with no name character on either side.
bool names(const std::string& text, const std::string& word) {
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const std::size_t end = at + word.size();
    if ((at == 0 || !name_char(text[at - 1])) && (end == text.size() || !name_char(text[end]))) {
      return true;
    }
  }
  return false;
}

struct CliCheck {
  const std::string& file;
  std::vector<std::string> sections;  // collapsed
  const HelpReader& help;
  Report report;

  void check(const std::vector<std::string>& command) {
    std::string name = "usv";
    for (const std::string& word : command) name += " " + word;
    std::vector<const std::string*> scope;
    for (const std::string& section : sections) {
      if (names(section, name)) scope.push_back(&section);
    }
    const CommandHelp entries = parse_help(help(command));
    if (!command.empty()) {
      ++report.commands;
      if (scope.empty()) report.problems.push_back({file, 0, Kind::kCommand, name});
    }
    // CLI11 gives every command --help, which cli.md's introduction states once; a command no
    // section names is one problem, its flags counted once it is named
    for (const std::string& flag : entries.flags) {
      if (flag == "--help" || flag == "-h" || flag == "--help-all" || scope.empty()) continue;
      ++report.flags;
      bool found = false;
      for (const std::string* section : scope) found = found || names(*section, flag);
      if (!found) report.problems.push_back({file, 0, Kind::kFlag, name + " " + flag});
    }
    for (const std::string& sub : entries.subcommands) {
      std::vector<std::string> deeper = command;
      deeper.push_back(sub);
      check(deeper);
    }
  }
};

}  // namespace

Report check_cli(const std::string& cli_md_file, std::string_view cli_md, const HelpReader& help) {
  CliCheck cli{cli_md_file, {}, help, {}};
  for (const Span& section : parse_markdown(cli_md).sections) {
    cli.sections.push_back(collapsed(section.text));
  }
  cli.check({});
  return cli.report;
}

}  // namespace usv::docs
