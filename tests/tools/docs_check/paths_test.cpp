// Tests tools/docs_check/src/paths.cpp, path_tokens.cpp and source_comments.cpp: the repository
// paths the docs' code and the source comments name must be in the tree.
#include "tools/docs_check/fixture_tree.hpp"
#include "usvdocs/path_tokens.hpp"
#include "usvdocs/source_comments.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace usv::docs {
namespace {

using test::FixtureTree;
using test::formatted;

std::map<std::string, std::string> pathed_tree() {
  return {
      {"docs/guide.md",
       "# Guide\nThe step is `engine/src/step.cpp`, its tests in `tests/engine/` and\n"
       "`tests/engine/{step,reset}_test.cpp`; one file per `engine/src/<concept>/`;\n"
       "`build/usv --out runs/x` is not a path of the tree, `python-free-bench/` is.\n"
       "Here: `results/a.csv`, `../engine/src/step.cpp`, and `docs/guide.md#guide`.\n"
       "```\nengine/src/step.cpp --with tests/engine/step_test.cpp.\n```\n"},
      {"docs/results/a.csv", "x\n"},
      {"engine/src/step.cpp",
       "// The step (docs/guide.md#guide; tests/engine/step_test.cpp).\n"
       "const char* url = \"see engine/gone.cpp\";  // engine/src/\n"},
      {"tests/engine/step_test.cpp", "auto t = R\"(// engine/gone.cpp)\";\nint n = 1'000;\n"},
      {"tests/engine/reset_test.cpp", "/* engine/src/step.cpp,\n * engine/src/step.cpp. */\n"},
      {"tests/CMakeLists.txt", "# engine/src/step.cpp\nset(x \"# engine/gone.cpp\")\n"},
      {"python-free-bench/run", "#!/bin/sh\n# docs/guide.md\n"},
  };
}

TEST(DocsPaths, AGoodTreeHasNoProblem) {
  const FixtureTree fixture(pathed_tree());
  const Report report = check_paths(fixture.tree());
  EXPECT_TRUE(report.problems.empty()) << formatted(report)[0];
  EXPECT_EQ(report.paths, 18);
  EXPECT_EQ(report.anchors, 2);
}

TEST(DocsPaths, AMissingPathInTheDocsIsReported) {
  auto files = pathed_tree();
  files["docs/more.md"] =
      "\nThe reset is in `engine/src/reset.cpp` (`tests/engine/{reset,x}_test.cpp`).\n";
  const FixtureTree fixture(files);
  EXPECT_EQ(formatted(check_paths(fixture.tree())),
            (std::vector<std::string>{"docs/more.md:2: missing path: engine/src/reset.cpp",
                                      "docs/more.md:2: missing path: tests/engine/x_test.cpp (from "
                                      "tests/engine/{reset,x}_test.cpp)"}));
}

TEST(DocsPaths, APlaceholdersFolderMustExist) {
  auto files = pathed_tree();
  files["docs/more.md"] = "`engine/include/<name>.hpp` and `tests/fuzz/*.cpp`, `engine/gone/…`\n";
  const FixtureTree fixture(files);
  EXPECT_EQ(formatted(check_paths(fixture.tree())),
            (std::vector<std::string>{"docs/more.md:1: missing path: engine/include/<name>.hpp",
                                      "docs/more.md:1: missing path: tests/fuzz/*.cpp",
                                      "docs/more.md:1: missing path: engine/gone/\u2026"}));
}

TEST(DocsPaths, AMissingPathOrAnchorInASourceCommentIsReported) {
  auto files = pathed_tree();
  files["engine/src/reset.cpp"] =
      "// Resets (docs/guide.md#resets), after engine/src/step.cpp.\n"
      "int x;  /* see\n   tests/engine/gone_test.cpp */\n";
  files["scenarios/a.toml"] = "# the format: docs/format.md\nkey = \"# docs/not-a-comment.md\"\n";
  const FixtureTree fixture(files);
  EXPECT_EQ(formatted(check_paths(fixture.tree())),
            (std::vector<std::string>{
                "engine/src/reset.cpp:1: broken anchor: docs/guide.md#resets (no heading of "
                "docs/guide.md has this anchor)",
                "engine/src/reset.cpp:3: missing path: tests/engine/gone_test.cpp",
                "scenarios/a.toml:1: missing path: docs/format.md"}));
}

TEST(DocsPaths, WordsStartWhereNoPathCharacterPrecedes) {
  const std::vector<std::string> starts{"engine/", "../"};
  EXPECT_EQ(path_tokens("(engine/a.cpp). build/engine/b.cpp ../c.md, engine/d.hpp:12", starts),
            (std::vector<std::string>{"engine/a.cpp", "../c.md", "engine/d.hpp"}));
  EXPECT_EQ(path_tokens("engine/src/... and engine/<x>/{a,b}.cpp", starts),
            (std::vector<std::string>{"engine/src/...", "engine/<x>/{a,b}.cpp"}));
  EXPECT_EQ(expand_braces("t/{a,b}/{c,d}"),
            (std::vector<std::string>{"t/a/c", "t/a/d", "t/b/c", "t/b/d"}));
  EXPECT_EQ(placeholder_folder("tests/fuzz/corpus/<name>/"), "tests/fuzz/corpus/");
  EXPECT_FALSE(placeholder_folder("tests/fuzz/corpus/"));
}

TEST(DocsPaths, CommentsAreFoundAroundLiterals) {
  const std::string text =
      "#include \"a.hpp\"  // one\nauto s = \"// no\"; char c = '\"'; /* two\nthree */\n"
      "auto r = u8R\"x(// no )\" still)x\"; int n = 1'0; // four\n";
  std::vector<std::string> comments;
  for (const Span& c : comments_of(text, CommentStyle::kC)) {
    comments.push_back(std::to_string(c.line) + ":" + c.text);
  }
  EXPECT_EQ(comments, (std::vector<std::string>{"1: one", "2: two", "3:three ", "4: four"}));
  EXPECT_EQ(comment_style("tools/usv/cli.hpp", ""), CommentStyle::kC);
  EXPECT_EQ(comment_style("rl/deploy/usvpolicy.pc.in", ""), CommentStyle::kHash);
  EXPECT_EQ(comment_style(".ci/run", "#!/usr/bin/env bash\n"), CommentStyle::kHash);
  EXPECT_EQ(comment_style("tests/fuzz/corpus/policy/0a1b", "\x01\x02"), CommentStyle::kNone);
}

}  // namespace
}  // namespace usv::docs
