// Tests tools/docs_check/src/cli_help.cpp and cli_docs.cpp: every subcommand and flag the `usv`
// help texts list must be in the sections of docs/cli.md that name the subcommand.
#include "tools/docs_check/fixture_tree.hpp"
#include "usvdocs/cli_help.hpp"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::docs {
namespace {

using test::formatted;

// Help texts in CLI11's form, as `usv <command> --help` prints them.
const std::map<std::string, std::string> kHelp = {
    {"", R"(usv: a fake
Usage: usv [OPTIONS] SUBCOMMAND

Options:
  -h,--help                   Print this help message and exit

Subcommands:
  bench                       throughput benchmarks
  waves                       wave levels I-III: spectrum parameters and derived statistics at the
                              hull
)"},
    {"bench", R"(throughput benchmarks
Usage: usv bench [OPTIONS] SUBCOMMAND

Options:
  -h,--help                   Print this help message and exit

Subcommands:
  env                         env-steps per second
)"},
    {"bench env", R"(env-steps per second
Usage: usv bench env [OPTIONS] [FILE]

Positionals:
  FILE TEXT                   a scenario file

Options:
  -h,--help                   Print this help message and exit
  --worlds INT:INT in [1 - 100000]=4096
                              lockstep worlds
  -t,--threads INT=2          threads
  --json                      print one JSON object
)"},
    {"waves", R"(wave levels
Usage: usv waves [OPTIONS]

Options:
  -h,--help                   Print this help message and exit
  --json                      print one JSON object
)"},
};

HelpReader fake_help() {
  return [](const std::vector<std::string>& command) {
    std::string key;
    for (const std::string& word : command) key += (key.empty() ? "" : " ") + word;
    const auto help = kHelp.find(key);
    if (help == kHelp.end()) throw std::runtime_error("no help for " + key);
    return help->second;
  };
}

// docs/cli.md documenting every command and flag of kHelp.
const std::string kCliMd = R"(# The `usv` program

| command | what it does |
| --- | --- |
| `usv bench env [--worlds N] [--threads T] [--json]` | env-steps per second |

## Waves

`usv
waves --json` prints the levels.
)";

TEST(DocsCli, ParsesCli11Help) {
  const CommandHelp help = parse_help(kHelp.at("bench env"));
  EXPECT_EQ(help.flags, (std::vector<std::string>{"--help", "--worlds", "--threads", "--json"}));
  EXPECT_TRUE(help.subcommands.empty());
  EXPECT_EQ(parse_help(kHelp.at("")).subcommands, (std::vector<std::string>{"bench", "waves"}));
}

TEST(DocsCli, DocumentedCommandsAndFlagsPass) {
  const Report report = check_cli("docs/cli.md", kCliMd, fake_help());
  EXPECT_TRUE(report.problems.empty()) << formatted(report)[0];
  EXPECT_EQ(report.commands, 3);
  EXPECT_EQ(report.flags, 4);
}

TEST(DocsCli, AnUndocumentedFlagIsReported) {
  std::string cli_md = kCliMd;
  cli_md.replace(cli_md.find(" [--threads T]"), 14, "");
  EXPECT_EQ(formatted(check_cli("docs/cli.md", cli_md, fake_help())),
            (std::vector<std::string>{"docs/cli.md: undocumented flag: usv bench env --threads"}));
}

TEST(DocsCli, AFlagCountsOnlyInASectionNamingItsCommand) {
  // `--json` of `usv waves` in the first section, which names only `usv bench env`, does not
  // document it
  std::string cli_md = kCliMd;
  cli_md.replace(cli_md.find("waves --json"), 12, "waves");
  EXPECT_EQ(formatted(check_cli("docs/cli.md", cli_md, fake_help())),
            (std::vector<std::string>{"docs/cli.md: undocumented flag: usv waves --json"}));
}

TEST(DocsCli, AnUndocumentedCommandIsReported) {
  std::string cli_md = kCliMd;
  cli_md.replace(cli_md.find("`usv\nwaves --json`"), 18, "`--json`");
  EXPECT_EQ(formatted(check_cli("docs/cli.md", cli_md, fake_help())),
            (std::vector<std::string>{"docs/cli.md: undocumented command: usv waves"}));
}

}  // namespace
}  // namespace usv::docs
