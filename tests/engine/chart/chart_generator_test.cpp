// engine/src/chart/harbour_chart.cpp, random_chart.cpp, uncharted_draw.cpp: the shipped harbour,
// random maps of a size and density, and the per-mission uncharted draws.
#include "usv/chart_generator.hpp"

#include "chart/placement.hpp"

#include "usv/chart.hpp"
#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace usv {
namespace {

const std::string kHarbour = std::string(USV_SCENARIO_DIR) + "/maps/harbour.toml";

int count(const ChartCounts& n, ChartKind kind, bool charted) {
  return (charted ? n.charted : n.uncharted)[static_cast<int>(kind)];
}

TEST(ChartGenerator, ShippedHarbourLoadsWithTheRequiredCounts) {
  const ChartSpec c = load_chart_file(kHarbour);
  EXPECT_GE(c.width, 1000);
  EXPECT_GE(c.height, 1000);
  const ChartCounts n = count_obstacles(c.obstacles);
  EXPECT_GE(n.total_charted(), 500);
  EXPECT_GE(n.total_uncharted(), 100);
  for (ChartKind kind :
       {ChartKind::kCoastline, ChartKind::kIsland, ChartKind::kBreakwater, ChartKind::kPier,
        ChartKind::kPontoon, ChartKind::kReef, ChartKind::kMooring, ChartKind::kMarker}) {
    EXPECT_GT(count(n, kind, true), 0) << chart_kind_name(kind);
  }
  for (ChartKind kind : {ChartKind::kDrum, ChartKind::kBuoy, ChartKind::kBoat}) {
    EXPECT_GT(count(n, kind, false), 0) << chart_kind_name(kind);
  }
  EXPECT_FALSE(c.missions.empty());
  EXPECT_TRUE(c.uncharted_random.has_value());
}

// The words of a chart's text, numbers apart from the rest.
std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (const char c : text + "\n") {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == '[' || c == ']' ||
        c == '=') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  return words;
}

bool as_number(const std::string& word, double& value) {
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  return end == word.c_str() + word.size();
}

TEST(ChartGenerator, ShippedHarbourIsTheGeneratorsOutput) {
  // regenerate with: build/usv chart generate --harbour --out scenarios/maps/harbour.toml
  // The generator rounds vertices to centimetres after sin and cos, whose last bits may differ
  // between compilers and libm versions: a number may round to the neighbouring centimetre.
  const std::vector<std::string> written = words_of(write_chart(generate_harbour_chart()));
  std::ifstream in(kHarbour);
  const std::vector<std::string> shipped =
      words_of(std::string(std::istreambuf_iterator<char>(in), {}));
  ASSERT_EQ(shipped.size(), written.size()) << "scenarios/maps/harbour.toml is out of date";
  int differing = 0;
  for (std::size_t i = 0; i < shipped.size(); ++i) {
    double a = 0, b = 0;
    if (as_number(shipped[i], a) && as_number(written[i], b)) {
      differing += std::fabs(a - b) > 0.0101;
    } else {
      differing += shipped[i] != written[i];
    }
  }
  EXPECT_EQ(differing, 0) << "scenarios/maps/harbour.toml is out of date";
}

TEST(ChartGenerator, RandomChartHasItsDensityAndReadsBack) {
  RandomChartSettings s;
  s.size = 1000;
  s.density = 400;
  s.seed = 3;
  const ChartSpec c = generate_random_chart(s);
  const ChartCounts n = count_obstacles(c.obstacles);
  const int total = n.total_charted() + n.total_uncharted();
  EXPECT_GT(total, 0.9 * 400);  // a few placements may fail; most must not
  EXPECT_LE(total, 401);
  EXPECT_NEAR(n.total_uncharted(), 0.15 * 400, 1.5);
  EXPECT_GT(count(n, ChartKind::kIsland, true), 0);
  // the file reader's own checks: every obstacle inside, every polygon simple
  const ChartSpec back = parse_chart(write_chart(c), "random.toml");
  EXPECT_EQ(back.obstacles.size(), c.obstacles.size());
  // a pure function of the seed
  EXPECT_EQ(write_chart(generate_random_chart(s)), write_chart(c));
  s.seed = 4;
  EXPECT_NE(write_chart(generate_random_chart(s)), write_chart(c));
}

TEST(ChartGenerator, RefusesBadSettings) {
  RandomChartSettings s;
  s.size = 500;
  EXPECT_THROW(generate_random_chart(s), InputError);
  s.size = 1000;
  s.uncharted_share = 1.5;
  EXPECT_THROW(generate_random_chart(s), InputError);
}

TEST(ChartUncharted, DrawsArePureFunctionsOfSeedAndMission) {
  const ChartSpec c = load_chart_file(kHarbour);
  const UnchartedRandomSpec& u = *c.uncharted_random;
  const auto a = draw_uncharted(c, 7, 3), b = draw_uncharted(c, 7, 3);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].x, b[k].x);
    EXPECT_EQ(a[k].y, b[k].y);
  }
  const auto other = draw_uncharted(c, 7, 4);
  ASSERT_FALSE(other.empty());
  EXPECT_NE(other[0].x, a[0].x);
  const ChartCounts n = count_obstacles(a);
  EXPECT_GE(n.uncharted[static_cast<int>(ChartKind::kDrum)], u.drums.count_min);
  EXPECT_LE(n.uncharted[static_cast<int>(ChartKind::kDrum)], u.drums.count_max);
  EXPECT_EQ(n.total_charted(), 0);
  // every draw keeps its clearance from the file's obstacles: none lands on land or a pier
  for (const ChartObstacle& o : a) {
    for (const ChartObstacle& f : c.obstacles) {
      EXPECT_GE(chart_footprint_gap(f, o.x, o.y), u.clearance) << chart_kind_name(f.kind);
    }
  }
}

// A crowded draw (drums and boats at 10 m clearance on the harbour's water, so that many tries
// fail) keeps every obstacle clear of every earlier one, as a scan of all of them checks: the
// draw's cells must not miss a neighbour.
TEST(ChartUncharted, CrowdedDrawsKeepClearOfEveryEarlierDraw) {
  ChartSpec c = load_chart_file(kHarbour);
  UnchartedRandomSpec& u = *c.uncharted_random;
  u.clearance = 10;
  u.drums.count_min = u.drums.count_max = 3000;
  u.boats.count_min = u.boats.count_max = 200;
  const std::vector<ChartObstacle> drawn = draw_uncharted(c, 5, 1);
  EXPECT_LT(drawn.size(), 3200u);  // some were left out: the water is full
  EXPECT_GT(drawn.size(), 1000u);
  std::vector<ChartObstacle> earlier;
  int boats = 0;
  for (const ChartObstacle& o : drawn) {
    ASSERT_TRUE(detail::keeps_clear(o, earlier, u.clearance)) << earlier.size();
    earlier.push_back(o);
    boats += o.kind == ChartKind::kBoat;
  }
  EXPECT_GT(boats, 0);
}

}  // namespace
}  // namespace usv
