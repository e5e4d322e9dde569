#pragma once
/// @file cli_help.hpp
/// What a CLI11 `--help` text lists (CLI11 2.x's formatter: group headers `Name:`, then one
/// entry per line indented by two spaces, longer descriptions continued under a wider indent).

#include <string>
#include <string_view>
#include <vector>

namespace usv::docs {

struct CommandHelp {
  /// The flag of each option entry, in order: its first long name (`--out` of `-o,--out`), or
  /// its first name when it has no long one.
  std::vector<std::string> flags;
  /// The names of the subcommand entries (entries not starting with `-` outside the
  /// `Positionals:` group).
  std::vector<std::string> subcommands;
};

/// Reads the entries of a `--help` text; text before the first group header (the description,
/// the usage line) is not read.
CommandHelp parse_help(std::string_view help);

}  // namespace usv::docs
