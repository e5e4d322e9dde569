// Tests tools/docs_check/src/links.cpp: relative links must reach a file of the tree and their
// anchors a heading of the target; URLs are not followed.
#include "tools/docs_check/fixture_tree.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace usv::docs {
namespace {

using test::FixtureTree;
using test::formatted;

// A tree whose every link resolves, which each test below breaks in one place.
std::map<std::string, std::string> linked_tree() {
  return {
      {"README.md",
       "# Project\nSee [the CLI](docs/cli.md), [its flags](docs/cli.md#the-usv-program),\n"
       "[twice](docs/cli.md#runs-1), [a folder](engine/), [the site](https://example.org/x.md)\n"
       "and [below](#project).\n"},
      {"docs/cli.md", "# The `usv` program\n## Runs\n## Runs\n[up](../README.md#project)\n"},
      {"engine/a.cpp", "int a;\n"},
  };
}

TEST(DocsLinks, AGoodTreeHasNoProblem) {
  const FixtureTree fixture(linked_tree());
  const Report report = check_links(fixture.tree());
  EXPECT_TRUE(report.problems.empty()) << formatted(report)[0];
  EXPECT_EQ(report.links, 5);  // the URL and the bare anchor name no file
  EXPECT_EQ(report.anchors, 4);
}

TEST(DocsLinks, ALinkToAMissingFileIsReported) {
  auto files = linked_tree();
  files["docs/guide.md"] = "# Guide\n\nRead [the format](format.md) first.\n";
  const FixtureTree fixture(files);
  EXPECT_EQ(formatted(check_links(fixture.tree())),
            (std::vector<std::string>{"docs/guide.md:3: broken link: format.md (no such file)"}));
}

TEST(DocsLinks, AnAnchorWithNoHeadingIsReported) {
  auto files = linked_tree();
  files["docs/guide.md"] = "# Guide\n[runs](cli.md#runs-2) and [here](#guide), [not here](#gide)\n";
  const FixtureTree fixture(files);
  EXPECT_EQ(formatted(check_links(fixture.tree())),
            (std::vector<std::string>{
                "docs/guide.md:2: broken anchor: cli.md#runs-2 (no heading of docs/cli.md has "
                "this anchor)",
                "docs/guide.md:2: broken anchor: #gide (no heading of docs/guide.md has this "
                "anchor)"}));
}

TEST(DocsLinks, ALinkOutOfTheRepositoryIsReported) {
  auto files = linked_tree();
  files["docs/guide.md"] = "[notes](../../notes.md)\n";
  const FixtureTree fixture(files);
  EXPECT_EQ(formatted(check_links(fixture.tree())),
            (std::vector<std::string>{
                "docs/guide.md:1: broken link: ../../notes.md (outside the repository)"}));
}

TEST(DocsLinks, LinksInCodeAreNotLinks) {
  auto files = linked_tree();
  files["docs/guide.md"] = "`[a](gone.md)`\n```\n[b](gone.md)\n```\n";
  const FixtureTree fixture(files);
  EXPECT_TRUE(check_links(fixture.tree()).problems.empty());
}

}  // namespace
}  // namespace usv::docs
