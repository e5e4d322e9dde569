#include <cstdio>
#include <chrono>
#include "usv/usv.hpp"
int main() {
  usv::VesselSpec v; v.damping.surge_quadratic = 0.3; v.jets.max_nozzle_angle = 0.4;
  auto data = usv::paper_trial_data();
  auto t0 = std::chrono::steady_clock::now();
  auto res = usv::calibrate_vessel(v, usv::WaterSpec{}, data);
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s  (%.1f s)\n%s\n", res.report.c_str(), sec, usv::format_vessel(res.vessel).c_str());
  usv::Model m = usv::compile_model(res.vessel, usv::WaterSpec{});
  std::printf("top %.3f\n", usv::top_speed(m));
  for (auto& b : data.braking) { double g = usv::run_braking(m, b.speed).glide; std::printf("brake %.1f %.3f vs %.3f  %.2f%%\n", b.speed, g, b.actual, 100*(g/b.actual-1)); }
  for (size_t i = 0; i < data.turning.size(); ++i) { auto& tr = data.turning[i];
    auto t = usv::run_turning(m, res.approach_speeds[i], tr.yaw_rate);
    std::printf("turn U0 %.3f push %.3f turn %.3f r %.3f U %.3f |", t.approach_speed, t.push, t.turn, t.yaw_rate, t.speed);
    for (int k = 0; k < 4; ++k) std::printf(" %.3f/%.2f (%.1f%%)", t.metric[k], tr.actual[k], 100*(t.metric[k]/tr.actual[k]-1));
    std::printf("\n"); }
}
