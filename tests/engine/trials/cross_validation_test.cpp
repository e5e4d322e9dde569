// Tests engine/src/trials/cross_validation.cpp and the option checks of calibration: on trial
// data made by a known vessel inside the model class, leave-one-trial-out predicts every
// held-out value; the paper's braking speeds are predicted within the paper's 6 % bound; bad
// options and too little data are refused.
#include "support/scenes.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace usv {
namespace {

// Trial data of `truth`, with turning pushes a + b r (the push law the identification assumes).
TrialData synthetic_trials(const VesselSpec& truth, double a, double b) {
  const Model model = compile_model(truth, WaterSpec{});
  TrialData data = paper_trial_data();
  data.source = "synthetic";
  for (BrakingReference& r : data.braking) r.actual = run_braking(model, r.speed).glide;
  for (TurningReference& t : data.turning) {
    const TurningResult r = run_turning_at_push(model, a + b * t.yaw_rate, t.yaw_rate);
    t.yaw_rate = r.yaw_rate;
    for (int k = 0; k < 4; ++k) t.actual[k] = r.metric[k];
  }
  data.top_speed = model.top_speed;
  return data;
}

TEST(CrossValidation, HeldOutTrialsOfAKnownVesselArePredicted) {
  // A vessel inside the linear-tail law, independent of the shipped file (the USV100 of an
  // earlier calibration with d1 raised by 20 % and no quadratic term).
  VesselSpec truth = test::usv100();
  DampingSpec& d = truth.damping;
  d.surge_linear = 1.2 * 3.73473962, d.surge_quadratic = 0, d.surge_tail_speed = 0.17894852;
  d.sway_linear = 90.5929329, d.sway_yaw = -18.7572179, d.yaw_sway = -1.2663145;
  d.crossflow_drag = 1.99902314, d.yaw_linear = 1.31919539;
  truth.jets.max_thrust = 4.43962394;
  truth.jets.max_nozzle_angle = 19.3352629 * kPi / 180;
  truth.jets.differential_gain = 0.151628791;
  truth.jets.spin_down_time_constant = 0;
  truth.trial_stop_speed = 0;
  const TrialData data = synthetic_trials(truth, 0.3, 0.9);
  CalibrationOptions options;
  options.law = BrakingLaw::LinearTail;
  options.starts = 2;
  const CrossValidationResult cv = cross_validate(VesselSpec{}, WaterSpec{}, data, options);
  ASSERT_EQ(cv.folds.size(), data.braking.size() + data.turning.size());
  ASSERT_EQ(cv.predictions.size(), data.braking.size() + 4 * data.turning.size());
  // Braking is predicted almost exactly; a turn inside the yaw-rate range of the other two
  // within 5 %; the tightest turn, extrapolated from the two gentler ones, only within 25 %:
  // two turns do not pin the seven turning parameters (docs/maneuvering.md#cross-validation).
  for (const HeldOutPrediction& p : cv.predictions) {
    const double bound = p.kind == "braking" ? 0.01 : p.scenario == 3 ? 0.25 : 0.05;
    EXPECT_LT(std::fabs(p.error()), bound)
        << p.kind << " " << p.speed << " " << p.scenario << " " << p.metric;
    EXPECT_LT(std::fabs(p.in_sample_error()), 0.02) << p.metric;
  }
  // the fold without the slowest speed still finds the truth's linear damping
  EXPECT_NEAR(cv.folds[0].fit.vessel.damping.surge_linear, truth.damping.surge_linear,
              0.03 * truth.damping.surge_linear);
  double largest = 0;
  for (const HeldOutPrediction& p : cv.predictions) {
    if (p.kind == "braking") largest = std::max(largest, std::fabs(p.error()));
  }
  EXPECT_EQ(cv.braking_max, largest);
}

TEST(CrossValidation, PaperBrakingSpeedsLeftOutArePredictedWithinSixPercent) {
  const CrossValidationResult cv =
      cross_validate(VesselSpec{}, WaterSpec{}, paper_trial_data(), CalibrationOptions{});
  for (const HeldOutPrediction& p : cv.predictions) {
    if (p.kind == "braking") {
      EXPECT_LT(std::fabs(p.error()), 0.06) << p.speed << " m/s";
      EXPECT_LT(std::fabs(p.in_sample_error()), 0.06) << p.speed << " m/s";
    } else {
      EXPECT_TRUE(std::isfinite(p.predicted)) << p.scenario << " " << p.metric;
      EXPECT_LT(std::fabs(p.in_sample_error()), 0.08) << p.scenario << " " << p.metric;
    }
  }
}

TEST(CrossValidation, RefusesTooFewTrials) {
  TrialData data = paper_trial_data();
  data.braking.resize(2);
  try {
    cross_validate(VesselSpec{}, WaterSpec{}, data);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("at least 3 braking speeds"), std::string::npos)
        << error.what();
  }
  data = paper_trial_data();
  data.turning.resize(1);
  EXPECT_THROW(cross_validate(VesselSpec{}, WaterSpec{}, data), InputError);
}

TEST(CrossValidation, BrakingLawNamesRoundTripAndUnknownOnesAreRefused) {
  for (const BrakingLaw law : kBrakingLaws)
    EXPECT_EQ(parse_braking_law(braking_law_name(law)), law);
  try {
    parse_braking_law("quadratic");
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'quadratic' unknown"), std::string::npos) << message;
    EXPECT_NE(message.find("linear-tail-spin-down"), std::string::npos) << message;
  }
}

TEST(Calibration, EachLawPinsItsOwnTerms) {
  // A law without a term leaves it off in the identified vessel, whatever the start says.
  VesselSpec start = test::usv100();
  start.damping.surge_quadratic = 1.0;
  start.jets.spin_down_time_constant = 0.3;
  start.trial_stop_speed = 0.05;
  TrialData data = paper_trial_data();
  CalibrationOptions options;
  options.starts = 1;
  options.law = BrakingLaw::LinearTail;
  CalibrationResult r = calibrate_vessel(start, WaterSpec{}, data, options);
  EXPECT_EQ(r.vessel.damping.surge_quadratic, 0.0);
  EXPECT_EQ(r.vessel.jets.spin_down_time_constant, 0.0);
  EXPECT_EQ(r.vessel.trial_stop_speed, 0.0);
  options.law = BrakingLaw::LinearQuadraticStop;
  r = calibrate_vessel(start, WaterSpec{}, data, options);
  EXPECT_EQ(r.vessel.damping.surge_tail_speed, 0.0);
  EXPECT_GT(r.vessel.trial_stop_speed, 0.0);
  EXPECT_EQ(r.vessel.jets.spin_down_time_constant, 0.0);
}

}  // namespace
}  // namespace usv
