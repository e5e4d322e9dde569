// Tests tools/docs_check/src/markdown.cpp and slug.cpp: GitHub's heading anchors, code spans and
// fenced blocks, and the links a Markdown file holds.
#include "usvdocs/markdown.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace usv::docs {
namespace {

std::vector<std::string> links_of(const Markdown& md) {
  std::vector<std::string> out;
  for (const Span& link : md.links) out.push_back(std::to_string(link.line) + " " + link.text);
  return out;
}

TEST(DocsMarkdown, SlugsFollowGitHub) {
  // lowercase, punctuation dropped but `-` and `_`, each space a `-`
  EXPECT_EQ(github_slug("Crash safety"), "crash-safety");
  EXPECT_EQ(github_slug("Reward (Eqs. 13-18)"), "reward-eqs-13-18");
  EXPECT_EQ(github_slug("The env's contract: one EnvSpec"), "the-envs-contract-one-envspec");
  EXPECT_EQ(github_slug("a  b"), "a--b");
  EXPECT_EQ(github_slug("snake_case and kebab-case"), "snake_case-and-kebab-case");
  // the en dash and × are punctuation and symbol, ⁶ a digit, é a letter
  EXPECT_EQ(github_slug("Froude\u2013Krylov force"), "froudekrylov-force");
  EXPECT_EQ(github_slug("30 m \u00d7 30 m, 10\u2076 \u00c9t\u00e9"),
            "30-m--30-m-10\u2076-\u00e9t\u00e9");
}

TEST(DocsMarkdown, HeadingsRenderTheirInlineMarkup) {
  EXPECT_EQ(rendered_heading("The `usv` program"), "The usv program");
  EXPECT_EQ(rendered_heading("`[uncharted_random]` (optional)"), "[uncharted_random] (optional)");
  EXPECT_EQ(rendered_heading("Charts (issue 14, [chart-format.md](chart-format.md))"),
            "Charts (issue 14, chart-format.md)");
  EXPECT_EQ(rendered_heading("_Why_ snake_case **bold**"), "Why snake_case bold");
}

TEST(DocsMarkdown, RepeatedHeadingsGetNumberedAnchors) {
  const Markdown md = parse_markdown(
      "# Title\n## Runs\ntext\n## Runs\n### Runs\n## Runs-1\n<a id=\"calibration\"></a>\n");
  EXPECT_EQ(md.anchors, (std::vector<std::string>{"title", "runs", "runs-1", "runs-2", "runs-1-1",
                                                  "calibration"}));
}

TEST(DocsMarkdown, FencedBlocksHoldNoHeadingsOrLinks) {
  const Markdown md = parse_markdown(
      "# Top\n```\n# not a heading\n[not](a-link.md)\n```\n~~~~\n```\n## still code\n~~~~\n"
      "Setext heading\n---\n");
  EXPECT_EQ(md.anchors, (std::vector<std::string>{"top", "setext-heading"}));
  EXPECT_TRUE(md.links.empty());
  ASSERT_EQ(md.code.size(), 4u);
  EXPECT_EQ(md.code[0].line, 3);
  EXPECT_EQ(md.code[0].text, "# not a heading");
  EXPECT_EQ(md.code[3].text, "## still code");
}

TEST(DocsMarkdown, CodeSpansMayCrossALineButHoldNoLinks) {
  const Markdown md = parse_markdown(
      "See `usv\nsweep` and ``a ` b`` here.\n`[x](in-code.md)` and a stray ` backtick.\n\n"
      "[a](one.md) ![b](pic.png \"title\") [c](<two words.md>) [d](x.md#part)\n"
      "[label]: three.md\n<img src=\"four.svg\">\n");
  ASSERT_EQ(md.code.size(), 3u);
  EXPECT_EQ(md.code[0].text, "usv sweep");
  EXPECT_EQ(md.code[0].line, 1);
  EXPECT_EQ(md.code[1].text, "a ` b");
  EXPECT_EQ(md.code[2].text, "[x](in-code.md)");
  EXPECT_EQ(md.code[2].line, 3);
  EXPECT_EQ(links_of(md), (std::vector<std::string>{"5 one.md", "5 pic.png", "5 two words.md",
                                                    "5 x.md#part", "6 three.md", "7 four.svg"}));
}

TEST(DocsMarkdown, SectionsRunFromHeadingToHeading) {
  const Markdown md = parse_markdown("intro\n# One\na\n## Two\nb\n```\n# code\n```\n");
  ASSERT_EQ(md.sections.size(), 3u);
  EXPECT_EQ(md.sections[0].text, "intro\n");
  EXPECT_EQ(md.sections[1].line, 2);
  EXPECT_EQ(md.sections[1].text, "# One\na\n");
  EXPECT_EQ(md.sections[2].text, "## Two\nb\n```\n# code\n```\n");
}

}  // namespace
}  // namespace usv::docs
