// The reward-curve picture of one training run (usvplot/curves.hpp: save_reward_curve).
#include "usvplot/curves.hpp"

namespace usv::plot {
namespace {

// Per-update values are noisy at 3,000 samples per update; five updates is the smoothing the
// paper's curves appear to use and what `usv plot curves` defaults to.
constexpr int kSmooth = 5;

LineChart panel(const std::string& metrics_csv, const std::string& column, const std::string& title,
                const std::string& y_label) {
  const Curve raw = load_curve(metrics_csv, column, 1);
  LineChart chart;
  chart.title = title;
  chart.x_label = "environment steps";
  chart.y_label = y_label;
  Series faint;
  faint.label = "per update";
  faint.x = raw.x;
  faint.y = raw.y;
  faint.color = with_alpha(cycle_color(0), 0.3);
  faint.line_width = 1;
  Series mean;
  mean.label = "mean of " + std::to_string(kSmooth) + " updates";
  mean.x = raw.x;
  mean.y = moving_average(raw.y, kSmooth);
  mean.color = cycle_color(0);
  chart.series = {faint, mean};
  return chart;
}

}  // namespace

void save_reward_curve(const std::string& metrics_csv, const std::string& out_path) {
  Figure figure;
  figure.panel_width = 460;
  figure.panel_height = 340;
  LineChart success = panel(metrics_csv, "success_rate", "Success rate", "success rate");
  // A rate of exactly 0 or 1 should not hide under the frame.
  success.y_limits = Limits{-0.02, 1.02};
  figure.panels = {panel(metrics_csv, "mean_return", "Mean episode return", "mean return"),
                   success};
  save_figure(figure, out_path);
}

}  // namespace usv::plot
