// Leave-one-trial-out identification: each braking speed and each turning scenario is left out
// in turn, the vessel is identified on the rest, and the held-out values are predicted from
// their inputs alone (speed; yaw rate through the push law) (docs/maneuvering.md#cross-validation).
#include "usv/error.hpp"
#include "usv/trials.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace usv {

double HeldOutPrediction::error() const {
  return std::isfinite(predicted) ? predicted / actual - 1.0 : 1.0;
}

double HeldOutPrediction::in_sample_error() const {
  return std::isfinite(in_sample) ? in_sample / actual - 1.0 : 1.0;
}

namespace {

// The four metrics of a turn run from the push law at the scenario's yaw rate.
TurningResult predict_turn(const CalibrationResult& fit, const WaterSpec& water,
                           const TurningReference& ref, const TrialProtocol& protocol) {
  const Model model = compile_model(fit.vessel, water);
  return run_turning_at_push(model, turning_push(fit, ref.yaw_rate), ref.yaw_rate, protocol);
}

std::string speed_label(double speed) {
  std::ostringstream s;
  s << "braking " << speed << " m/s";
  return s.str();
}

}  // namespace

CrossValidationResult cross_validate(const VesselSpec& initial, const WaterSpec& water,
                                     const TrialData& data, const CalibrationOptions& options,
                                     const TrialProtocol& protocol,
                                     const std::function<void(int, int)>& progress) {
  if (data.braking.size() < 3 || data.turning.size() < 2) {
    // two braking speeds leave one per fold, too few for any law's two surge terms
    throw InputError(data.source +
                     ": cross-validation needs at least 3 braking speeds and 2 "
                     "turning scenarios, got " +
                     std::to_string(data.braking.size()) + " and " +
                     std::to_string(data.turning.size()));
  }
  CrossValidationResult cv;
  cv.law = options.law;
  const int total = 1 + static_cast<int>(data.braking.size() + data.turning.size());
  int done = 0;
  const auto step = [&] {
    if (progress) progress(++done, total);
  };
  cv.full = calibrate_vessel(initial, water, data, options, protocol);
  step();
  const Model full_model = compile_model(cv.full.vessel, water);

  for (std::size_t i = 0; i < data.braking.size(); ++i) {
    TrialData train = data;
    train.braking.erase(train.braking.begin() + static_cast<std::ptrdiff_t>(i));
    CrossValidationFold fold{speed_label(data.braking[i].speed),
                             calibrate_vessel(initial, water, train, options, protocol)};
    const BrakingReference& b = data.braking[i];
    HeldOutPrediction p;
    p.kind = "braking", p.speed = b.speed, p.metric = "glide", p.actual = b.actual;
    p.predicted = run_braking(compile_model(fold.fit.vessel, water), b.speed, protocol).glide;
    p.in_sample = run_braking(full_model, b.speed, protocol).glide;
    cv.predictions.push_back(p);
    cv.folds.push_back(std::move(fold));
    step();
  }
  for (std::size_t t = 0; t < data.turning.size(); ++t) {
    TrialData train = data;
    train.turning.erase(train.turning.begin() + static_cast<std::ptrdiff_t>(t));
    const TurningReference& ref = data.turning[t];
    CrossValidationFold fold{"turning " + std::to_string(ref.scenario),
                             calibrate_vessel(initial, water, train, options, protocol)};
    const TurningResult held = predict_turn(fold.fit, water, ref, protocol);
    const TurningResult in = predict_turn(cv.full, water, ref, protocol);
    for (int m = 0; m < 4; ++m) {
      HeldOutPrediction p;
      p.kind = "turning", p.scenario = ref.scenario, p.metric = kTurningMetrics[m];
      p.actual = ref.actual[m];
      p.predicted = held.metric[m];
      p.in_sample = in.metric[m];
      cv.predictions.push_back(p);
    }
    cv.folds.push_back(std::move(fold));
    step();
  }
  int braking = 0, turning = 0;
  for (const HeldOutPrediction& p : cv.predictions) {
    const double e = std::fabs(p.error());
    if (p.kind == "braking") {
      cv.braking_max = std::max(cv.braking_max, e), cv.braking_mean += e, ++braking;
    } else {
      cv.turning_max = std::max(cv.turning_max, e), cv.turning_mean += e, ++turning;
    }
  }
  if (braking > 0) cv.braking_mean /= braking;
  if (turning > 0) cv.turning_mean /= turning;
  return cv;
}

}  // namespace usv
