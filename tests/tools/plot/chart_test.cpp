// Tests tools/plot charts: what an SVG holds, PNG sizes, validation, and atomic saving.
#include "usvplot/chart.hpp"

#include "plot_test_support.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace usv::plot {
namespace {

using testing::black_texts;
using testing::count;
using testing::read_file;
using testing::ScratchDir;

Figure one(const Panel& panel) {
  Figure figure;
  figure.panels = {panel};
  return figure;
}

// Three series on fixed limits [0, 100] x [0, 1]: at the default panel size both axes get
// 6 ticks (steps 20 and 0.2; steps 10 and 0.1 would need 11 > 10 ticks).
LineChart three_series(bool labelled) {
  LineChart chart;
  if (labelled) {
    chart.title = "Phase 1";
    chart.x_label = "environment steps";
    chart.y_label = "success rate";
  }
  chart.x_limits = Limits{0.0, 100.0};
  chart.y_limits = Limits{0.0, 1.0};
  for (int s = 0; s < 3; ++s) {
    Series series;
    if (labelled) series.label = "method " + std::to_string(s);
    for (int i = 0; i <= 20; ++i) {
      series.x.push_back(5.0 * i);
      series.y.push_back(0.1 + 0.2 * s + 0.01 * i);
      if (s < 2) {  // two of the three have a band
        series.lower.push_back(series.y.back() - 0.05);
        series.upper.push_back(series.y.back() + 0.05);
      }
    }
    chart.series.push_back(series);
  }
  return chart;
}

TEST(LineChart, SvgHasOneLinePerSeriesABandPerBandedSeriesAndEveryLabel) {
  const ScratchDir dir;
  save_chart(three_series(true), dir.file("curves.svg"));
  const std::string svg = read_file(dir.file("curves.svg"));
  ASSERT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(testing::line_paths(svg, cycle_color(s)), 1) << "series " << s;
    EXPECT_EQ(testing::band_paths(svg, cycle_color(s)), s < 2 ? 1 : 0) << "series " << s;
  }
  // 6 + 6 tick labels, title, two axis labels, three legend labels.
  EXPECT_EQ(black_texts(svg), 6 + 6 + 3 + 3);
  // Without the title, axis labels and series labels only the tick labels remain (no legend).
  save_chart(three_series(false), dir.file("bare.svg"));
  const std::string bare = read_file(dir.file("bare.svg"));
  EXPECT_EQ(black_texts(bare), 6 + 6);
  EXPECT_EQ(count(bare, "fill-opacity:0.8;"), 0);  // the legend's box
  EXPECT_EQ(count(svg, "fill-opacity:0.8;"), 1);
}

TEST(LineChart, NonFiniteValuesLeaveGapsInOnePath) {
  LineChart chart;
  Series s;
  s.x = {0, 1, 2, 3, 4};
  s.y = {0, 1, NAN, 3, 4};
  chart.series = {s};
  const std::string svg = render_figure(one(chart), "svg");
  EXPECT_EQ(testing::line_paths(svg, cycle_color(0)), 1);
}

TEST(Figure, PngHasPanelsTimesScalePixels) {
  const ScratchDir dir;
  save_chart(three_series(true), dir.file("one.png"));
  EXPECT_EQ(testing::png_size(read_file(dir.file("one.png"))), std::make_pair(1040, 760));

  Figure figure;
  figure.panels = {three_series(true), three_series(false), three_series(true)};
  figure.columns = 2;
  figure.panel_width = 300;
  figure.panel_height = 200;
  figure.png_scale = 1;
  save_figure(figure, dir.file("grid.PNG"));  // the extension is matched without case
  EXPECT_EQ(testing::png_size(read_file(dir.file("grid.PNG"))), std::make_pair(600, 400));
}

TEST(Figure, EveryPanelKindRendersToBothFormats) {
  BarChart bars;
  bars.categories = {"success", "collision", "lost"};
  bars.series = {BarSeries{"ppo", {0.7, 0.2, 0.1}, {0.6, 0.1, 0.05}, {0.8, 0.3, 0.15}, {}},
                 BarSeries{"dwa", {0.5, 0.3, 0.2}, {}, {}, {}}};
  HeatMap heat;
  heat.row_labels = {"I", "II"};
  heat.column_labels = {"0", "0.05", "0.1"};
  heat.values = {{0.9, 0.8, 0.7}, {0.6, NAN, 0.4}};
  Scene scene;
  scene.circles = {Circle{10, 5, 2, "buoy", {}}, Circle{14, 2, 1, "buoy", {}}};
  scene.rects = {RotatedRect{0, 0, 1, 0.5, 0.3, "USV", {}}};
  scene.paths = {Polyline{"path", {0, 5, 10, 20}, {0, 1, 3, 4}, {}, 1.5, false}};
  scene.markers = {Marker{"goal", 20, 4, MarkerShape::kStar, {}, 10}};

  // Bars: all bars of a series are one fill, plus its legend swatch.
  const std::string bar_svg = render_figure(one(bars), "svg");
  for (int s = 0; s < 2; ++s) {
    EXPECT_EQ(count(bar_svg, "fill:" + testing::svg_rgb(cycle_color(s)) + ";fill-opacity:1;"), 2);
  }
  BarChart unnamed_bars = bars;
  for (BarSeries& s : unnamed_bars.series) s.label.clear();
  EXPECT_EQ(black_texts(bar_svg) - black_texts(render_figure(one(unnamed_bars), "svg")), 2);
  // Heat map: one label per finite cell, black on light cells and white on dark ones.
  auto texts = [](const std::string& svg) {
    return count(svg, "<g style=\"fill:rgb(100%,100%,100%);fill-opacity:1;\">") + black_texts(svg);
  };
  HeatMap unlabelled = heat;
  unlabelled.cell_labels = false;
  EXPECT_EQ(texts(render_figure(one(heat), "svg")) - texts(render_figure(one(unlabelled), "svg")),
            5);
  // Scene: labels that repeat share one legend entry (buoy, USV, path, goal).
  const std::string scene_svg = render_figure(one(scene), "svg");
  EXPECT_EQ(count(scene_svg, "fill:" + testing::svg_rgb(cycle_color(0)) + ";fill-opacity:0.8;"),
            2);  // the hull and its legend swatch
  Scene unnamed = scene;
  for (Circle& c : unnamed.circles) c.label.clear();
  unnamed.rects[0].label.clear();
  unnamed.paths[0].label.clear();
  unnamed.markers[0].label.clear();
  EXPECT_EQ(black_texts(scene_svg) - black_texts(render_figure(one(unnamed), "svg")), 4);

  Figure figure;
  figure.panels = {bars, heat, scene};
  EXPECT_EQ(testing::png_size(render_figure(figure, "png")), std::make_pair(3 * 1040, 760));
  EXPECT_NE(render_figure(figure, "svg").find("</svg>"), std::string::npos);
}

TEST(Scene, AxesKeepOneMetreTheSameLengthOnBoth) {
  // A long thin path, 100 m by 5 m: on the page it must keep its 20:1 slope.
  Scene scene;
  scene.paths = {Polyline{"", {0, 100}, {0, 5}, {}, 1.5, false}};
  const std::string svg = render_figure(one(scene), "svg");
  ASSERT_EQ(testing::line_paths(svg, cycle_color(0)), 1);
  const std::size_t style = svg.find("stroke-linecap:round;stroke-linejoin:round;stroke:" +
                                     testing::svg_rgb(cycle_color(0)));
  const std::size_t d = svg.find(" d=\"", style);
  double x0, y0, x1, y1;
  ASSERT_EQ(std::sscanf(svg.c_str() + d, " d=\"M %lf %lf L %lf %lf", &x0, &y0, &x1, &y1), 4);
  EXPECT_NEAR((x1 - x0) / (y0 - y1), 20.0, 0.01);  // page y grows downwards
}

TEST(Validation, InconsistentDataNamesTheChartSeriesAndField) {
  LineChart chart = three_series(true);
  chart.series[1].y.pop_back();
  try {
    render_figure(one(chart), "svg");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "line chart \"Phase 1\": series 1 (\"method 1\"): y has 20 values, x has 21");
  }
  BarChart bars;
  bars.title = "Outcomes";
  bars.categories = {"a", "b"};
  bars.series = {BarSeries{"ppo", {1}, {}, {}, {}}};
  EXPECT_THROW(render_figure(one(bars), "svg"), InputError);
  HeatMap heat;
  heat.row_labels = {"I"};
  heat.column_labels = {"x", "y"};
  heat.values = {{1, 2, 3}};
  EXPECT_THROW(render_figure(one(heat), "svg"), InputError);
  EXPECT_THROW(render_figure(Figure{}, "svg"), InputError);
  EXPECT_THROW(render_figure(one(three_series(true)), "pdf"), InputError);
}

TEST(Atomicity, ARefusedChartLeavesTheOldFileAlone) {
  const ScratchDir dir;
  testing::write_file(dir.file("curve.svg"), "old picture");
  LineChart chart = three_series(true);
  chart.series[0].lower.pop_back();
  EXPECT_THROW(save_chart(chart, dir.file("curve.svg")), InputError);
  EXPECT_EQ(read_file(dir.file("curve.svg")), "old picture");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"curve.svg"});
}

TEST(Atomicity, AnUnknownExtensionWritesNothing) {
  const ScratchDir dir;
  EXPECT_THROW(save_chart(three_series(true), dir.file("curve.pdf")), InputError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Atomicity, AMissingFolderIsAnInputErrorAndCreatesNothing) {
  const ScratchDir dir;
  EXPECT_THROW(save_chart(three_series(true), dir.file("no/such/folder/curve.svg")), InputError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Atomicity, AFailedRenameLeavesNoTemporary) {
  // The target is a folder: the temporary is written, the rename fails, and it must be gone.
  const ScratchDir dir;
  std::filesystem::create_directory(dir.file("taken.svg"));
  EXPECT_THROW(save_chart(three_series(true), dir.file("taken.svg")), InputError);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken.svg"});
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("taken.svg")));
}

TEST(Atomicity, AReadOnlyFolderIsAnInputErrorAndLeavesNothing) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const ScratchDir dir;
  std::filesystem::create_directory(dir.file("ro"));
  std::filesystem::permissions(
      dir.file("ro"), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  EXPECT_THROW(save_chart(three_series(true), dir.file("ro/curve.svg")), InputError);
  std::filesystem::permissions(dir.file("ro"), std::filesystem::perms::owner_all);
  EXPECT_TRUE(std::filesystem::is_empty(dir.file("ro")));
}

}  // namespace
}  // namespace usv::plot
