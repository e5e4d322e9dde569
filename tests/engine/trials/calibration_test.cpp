// Tests engine/src/trials/calibration.cpp: calibrating from the priors meets the paper's bounds
// and reports the parameters' uncertainty, the shipped USV100 file is calibrate's output, and the
// identification recovers a known vessel from its own trial data.
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv {
namespace {

TEST(Calibration, FromThePriorsMeetsTheValidationBounds) {
  const CalibrationResult r = calibrate_vessel(VesselSpec{}, WaterSpec{}, paper_trial_data());
  const Model m = compile_model(r.vessel, WaterSpec{});
  const TrialData paper = paper_trial_data();
  double braking_sum = 0, turning_sum = 0;
  for (const BrakingReference& b : paper.braking) {
    const double error = std::fabs(run_braking(m, b.speed).glide / b.actual - 1);
    EXPECT_LT(error, 0.06) << b.speed;
    braking_sum += error;
  }
  for (std::size_t t = 0; t < paper.turning.size(); ++t) {
    const TurningResult turn = run_turning(m, r.approach_speeds[t], paper.turning[t].yaw_rate);
    EXPECT_NEAR(turn.yaw_rate, paper.turning[t].yaw_rate, 0.01 * paper.turning[t].yaw_rate);
    for (int k = 0; k < 4; ++k) {
      const double error = std::fabs(turn.metric[k] / paper.turning[t].actual[k] - 1);
      EXPECT_LT(error, 0.08) << t << " " << kTurningMetrics[k];
      turning_sum += error;
    }
  }
  EXPECT_LT(braking_sum / 4, 0.0556);
  EXPECT_LT(turning_sum / 12, 0.0477);
  EXPECT_LT(r.cost, 0.02);
  // identifiability: every free parameter is reported; a prior can only narrow a parameter, and
  // it makes the Hessian better conditioned
  ASSERT_EQ(r.parameters.size(), 13u);
  for (const ParameterEstimate& e : r.parameters) {
    EXPECT_GT(e.posterior_sigma, 0.0) << e.name;
    EXPECT_LE(e.posterior_sigma, e.data_sigma * (1 + 1e-9)) << e.name;
  }
  EXPECT_LT(r.condition_posterior, r.condition_data);
  EXPECT_GT(r.vessel.jets.spin_down_time_constant, 0.0);  // the default law has the term
}

TEST(Calibration, ShippedFileIsCalibratesOutput) {
#if defined(USV_DOUBLE)
  // The trials do not pin the parameters uniquely (docs/maneuvering.md): a double build follows
  // another descent path to another minimum of similar cost. The file was made by a float build.
  GTEST_SKIP() << "the shipped file comes from the float build";
#endif
  const CalibrationResult r = calibrate_vessel(VesselSpec{}, WaterSpec{}, paper_trial_data());
  const VesselSpec shipped =
      load_vessel_file(std::string(USV_SCENARIO_DIR) + "/vessels/usv100.toml");
  const auto close = [](double ours, double shipped_value, const char* name) {
    EXPECT_NEAR(ours, shipped_value, 0.02 * std::fabs(shipped_value) + 1e-3) << name;
  };
  close(r.vessel.damping.surge_linear, shipped.damping.surge_linear, "surge_linear");
  close(r.vessel.damping.surge_quadratic, shipped.damping.surge_quadratic, "surge_quadratic");
  close(r.vessel.damping.sway_linear, shipped.damping.sway_linear, "sway_linear");
  close(r.vessel.damping.yaw_linear, shipped.damping.yaw_linear, "yaw_linear");
  close(r.vessel.jets.max_thrust, shipped.jets.max_thrust, "max_thrust");
  close(r.vessel.jets.max_nozzle_angle, shipped.jets.max_nozzle_angle, "max_nozzle_angle");
  close(r.vessel.jets.spin_down_time_constant, shipped.jets.spin_down_time_constant,
        "spin_down_time_constant");
  close(r.vessel.damping.surge_tail_speed, shipped.damping.surge_tail_speed, "surge_tail_speed");
  ASSERT_EQ(r.approach_speeds.size(), 3u);
  for (int t = 0; t < 3; ++t)
    close(r.approach_speeds[t], shipped.trial_approach_speeds[t], "speed");
  EXPECT_LT(r.cost, 0.02);
}

TEST(Calibration, RecoversAKnownVesselFromItsOwnTrials) {
  // Trial data made by a vessel with other damping and thrust, then identified from the priors.
  VesselSpec truth = test::usv100();
  truth.damping.surge_linear *= 1.25;
  truth.damping.sway_linear *= 0.8;
  truth.jets.max_thrust *= 1.2;
  const Model model = compile_model(truth, WaterSpec{});
  TrialData data = paper_trial_data();
  data.source = "synthetic";
  for (BrakingReference& b : data.braking) b.actual = run_braking(model, b.speed).glide;
  for (std::size_t t = 0; t < data.turning.size(); ++t) {
    const TurningResult r =
        run_turning(model, truth.trial_approach_speeds[t], data.turning[t].yaw_rate);
    data.turning[t].yaw_rate = r.yaw_rate;
    for (int k = 0; k < 4; ++k) data.turning[t].actual[k] = r.metric[k];
  }
  data.top_speed = model.top_speed;
  const CalibrationResult r = calibrate_vessel(VesselSpec{}, WaterSpec{}, data);
  const Model fitted = compile_model(r.vessel, WaterSpec{});
  for (const BrakingReference& b : data.braking) {
    EXPECT_NEAR(run_braking(fitted, b.speed).glide, b.actual, 0.02 * b.actual);
  }
  EXPECT_NEAR(fitted.top_speed, data.top_speed, 0.01 * data.top_speed);
  EXPECT_LT(r.cost, 5e-3);
}

}  // namespace
}  // namespace usv
