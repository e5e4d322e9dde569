// docs_check: the documentation of the repository against the tree and the `usv` program
// (docs/reliability.md#documentation). CTest runs it on the checkout (tests/CMakeLists.txt).
#include "usvdocs/checks.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <tuple>

int main(int argc, char** argv) {
  CLI::App app{"docs_check: links, anchors, repository paths and usv flags of the docs"};
  std::string root;
  std::string usv;
  app.add_option("--root", root, "the repository's checkout (its tracked files are checked)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--usv", usv,
                 "the built usv program, whose subcommands and flags docs/cli.md "
                 "must describe (left out: not checked)")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  try {
    const usv::docs::DocsTree tree(usv::docs::Repository::tracked(root));
    usv::docs::Report report = usv::docs::check_links(tree);
    report.merge(usv::docs::check_paths(tree));
    if (!usv.empty()) {
      const std::string cli_md = "docs/cli.md";
      report.merge(
          usv::docs::check_cli(cli_md, tree.repository().read(cli_md), usv::docs::run_help(usv)));
    }
    std::sort(report.problems.begin(), report.problems.end(), [](const auto& a, const auto& b) {
      return std::tie(a.file, a.line, a.detail) < std::tie(b.file, b.line, b.detail);
    });
    for (const auto& problem : report.problems) std::printf("%s\n", format(problem).c_str());
    std::printf(
        "docs_check: %d links, %d anchors, %d paths, %d commands, %d flags checked; %zu "
        "problems\n",
        report.links, report.anchors, report.paths, report.commands, report.flags,
        report.problems.size());
    return report.problems.empty() ? 0 : 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "docs_check: error: %s\n", error.what());
    return 2;
  }
}
