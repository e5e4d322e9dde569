// Free parameters, ranges and literature priors of the identification, and its residuals
// (docs/maneuvering.md#calibration-usv-calibrate; the priors and their sources:
// docs/maneuvering.md#priors).
#include "trials/calibration_problem.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cmath>

namespace usv {

const char* braking_law_name(BrakingLaw law) {
  switch (law) {
    case BrakingLaw::LinearQuadraticTail:
      return "lin-quad-tail";
    case BrakingLaw::LinearTail:
      return "linear-tail";
    case BrakingLaw::LinearTailSpinDown:
      return "linear-tail-spin-down";
    case BrakingLaw::LinearQuadraticStop:
      return "lin-quad-stop";
  }
  return "?";
}

BrakingLaw parse_braking_law(const std::string& name) {
  for (const BrakingLaw law : kBrakingLaws) {
    if (name == braking_law_name(law)) return law;
  }
  throw InputError("--law: '" + name +
                   "' unknown (lin-quad-tail, linear-tail, linear-tail-spin-down, lin-quad-stop)");
}

namespace detail {
namespace {

double logistic(double z) { return 1.0 / (1.0 + std::exp(-z)); }

FreeParameter make_free(const char* name, double lo, double hi, bool relative,
                        double* (*field)(VesselSpec&)) {
  FreeParameter f;
  f.name = name, f.lo = lo, f.hi = hi, f.relative = relative, f.field = field;
  return f;
}

FreeParameter with_prior(FreeParameter f, double prior, double sigma) {
  f.has_prior = true, f.prior = prior, f.prior_sigma = sigma;
  return f;
}

// Ranges: physically plausible for a 1 m, 15 kg monohull (wider ones fit the trials a little
// better with unphysical values, C_D = 5 or 60 degree nozzles: the ranges are part of the model).
// Priors: centre and uncertainty factor f (sigma = ln f) or absolute sigma; sources in
// docs/maneuvering.md#priors.
std::vector<FreeParameter> law_parameters(BrakingLaw law, int num_turning) {
  using V = VesselSpec;
  std::vector<FreeParameter> p;
  p.push_back(make_free("surge_linear_Ns_per_m", 0.5, 20.0, true,
                        [](V& v) { return &v.damping.surge_linear; }));
  if (law == BrakingLaw::LinearQuadraticTail || law == BrakingLaw::LinearQuadraticStop) {
    p.push_back(make_free("surge_quadratic_Ns2_per_m2", 0.0, 10.0, false,
                          [](V& v) { return &v.damping.surge_quadratic; }));
  }
  if (law != BrakingLaw::LinearQuadraticStop) {
    p.push_back(with_prior(make_free("surge_tail_speed_mps", 0.02, 0.5, true,
                                     [](V& v) { return &v.damping.surge_tail_speed; }),
                           0.18, std::log(2.0)));
  }
  p.push_back(with_prior(make_free("sway_linear_Ns_per_m", 5.0, 300.0, true,
                                   [](V& v) { return &v.damping.sway_linear; }),
                         20.8, std::log(4.0)));
  p.push_back(with_prior(
      make_free("sway_yaw_Ns", -30.0, 30.0, false, [](V& v) { return &v.damping.sway_yaw; }), 0.0,
      10.0));
  p.push_back(with_prior(
      make_free("yaw_sway_Ns", -30.0, 30.0, false, [](V& v) { return &v.damping.yaw_sway; }), 0.0,
      10.0));
  p.push_back(with_prior(
      make_free("yaw_linear_Nms", 0.05, 10.0, true, [](V& v) { return &v.damping.yaw_linear; }),
      1.42, std::log(3.0)));
  p.push_back(with_prior(make_free("crossflow_drag_coefficient", 0.3, 2.0, true,
                                   [](V& v) { return &v.damping.crossflow_drag; }),
                         0.56, std::log(2.0)));
  p.push_back(make_free("max_thrust_N", 0.5, 50.0, true, [](V& v) { return &v.jets.max_thrust; }));
  FreeParameter nozzle = with_prior(make_free("max_nozzle_angle_deg", 5.0 * kDegree, 35.0 * kDegree,
                                              true, [](V& v) { return &v.jets.max_nozzle_angle; }),
                                    25.0 * kDegree, std::log(1.5));
  nozzle.to_file = 1.0 / kDegree;
  p.push_back(nozzle);
  p.push_back(make_free("differential_gain", 0.0, 1.0, false,
                        [](V& v) { return &v.jets.differential_gain; }));
  if (law == BrakingLaw::LinearTailSpinDown) {
    p.push_back(with_prior(make_free("spin_down_time_constant_s", 0.023, 3.0, true,
                                     [](V& v) { return &v.jets.spin_down_time_constant; }),
                           0.3, std::log(3.0)));
  }
  if (law == BrakingLaw::LinearQuadraticStop) {
    p.push_back(with_prior(make_free("braking_stop_speed_mps", 0.002, 0.3, true,
                                     [](V& v) { return &v.trial_stop_speed; }),
                           0.02, std::log(3.0)));
  }
  // The turning trials' approach push, affine in the scenario's yaw rate (one coefficient for
  // a single trial): a held-out turn is predicted from its yaw rate alone.
  for (int k = 0; k < std::min(num_turning, 2); ++k) {
    FreeParameter f = make_free(k == 0 ? "push_intercept" : "push_per_yaw_rate",
                                k == 0 ? -2.0 : -5.0, k == 0 ? 2.0 : 5.0, false, nullptr);
    f.push_law = k;
    p.push_back(f);
  }
  return p;
}

}  // namespace

CalibrationProblem::CalibrationProblem(const VesselSpec& initial, const WaterSpec& water,
                                       const TrialData& data, const CalibrationOptions& options,
                                       const TrialProtocol& protocol)
    : initial_(initial), water_(water), data_(data), options_(options), protocol_(protocol) {
  parameters_ = law_parameters(options.law, static_cast<int>(data.turning.size()));
  if (options.priors) {
    for (const FreeParameter& f : parameters_) num_priors_ += f.has_prior ? 1 : 0;
  }
  // The law's pinned terms.
  DampingSpec& d = initial_.damping;
  if (options.law == BrakingLaw::LinearTail || options.law == BrakingLaw::LinearTailSpinDown) {
    d.surge_quadratic = 0.0;
  }
  if (options.law == BrakingLaw::LinearQuadraticStop) d.surge_tail_speed = 0.0;
  if (options.law != BrakingLaw::LinearTailSpinDown) initial_.jets.spin_down_time_constant = 0;
  if (options.law != BrakingLaw::LinearQuadraticStop) initial_.trial_stop_speed = 0.0;
}

Eigen::VectorXd CalibrationProblem::encode(const Eigen::VectorXd& theta) const {
  Eigen::VectorXd p(size());
  for (int i = 0; i < size(); ++i) {
    const FreeParameter& f = parameters_[i];
    const double x = std::clamp((theta[i] - f.lo) / (f.hi - f.lo), 1e-6, 1.0 - 1e-6);
    p[i] = std::log(x / (1.0 - x));
  }
  return p;
}

Eigen::VectorXd CalibrationProblem::decode(const Eigen::VectorXd& p) const {
  Eigen::VectorXd theta(size());
  for (int i = 0; i < size(); ++i) {
    const FreeParameter& f = parameters_[i];
    theta[i] = f.lo + (f.hi - f.lo) * logistic(p[i]);
  }
  return theta;
}

Eigen::VectorXd CalibrationProblem::values_of(const VesselSpec& start) const {
  Eigen::VectorXd theta(size());
  VesselSpec v = start;
  for (int i = 0; i < size(); ++i) {
    if (parameters_[i].field) theta[i] = *parameters_[i].field(v);
  }
  // Approach pushes of the start's turning speeds, or of the steady speeds 2U/r implies; the
  // push law through them by least squares.
  const Model model = compile_model(vessel(theta), water_);
  const int n = static_cast<int>(data_.turning.size());
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd b(n);
  for (int t = 0; t < n; ++t) {
    const TurningReference& ref = data_.turning[t];
    const double speed = t < static_cast<int>(start.trial_approach_speeds.size())
                             ? start.trial_approach_speeds[t]
                             : 0.5 * ref.yaw_rate * ref.actual[3];
    a(t, 0) = 1.0, a(t, 1) = std::fabs(ref.yaw_rate);
    b[t] = std::min(1.0, push_for_speed(model, speed));
  }
  Eigen::Vector2d law(n > 0 ? b.mean() : 0.5, 0.0);
  if (n >= 2) law = a.colPivHouseholderQr().solve(b);
  for (int i = 0; i < size(); ++i) {
    if (parameters_[i].push_law >= 0) theta[i] = law[parameters_[i].push_law];
  }
  return theta;
}

VesselSpec CalibrationProblem::vessel(const Eigen::VectorXd& theta) const {
  VesselSpec v = initial_;
  for (int i = 0; i < size(); ++i) {
    if (parameters_[i].field) *parameters_[i].field(v) = theta[i];
  }
  return v;
}

double CalibrationProblem::push(const Eigen::VectorXd& theta, double yaw_rate) const {
  double a = 0, b = 0;
  for (int i = 0; i < size(); ++i) {
    if (parameters_[i].push_law == 0) a = theta[i];
    if (parameters_[i].push_law == 1) b = theta[i];
  }
  return std::clamp(a + b * std::fabs(yaw_rate), 0.0, 1.0);
}

void CalibrationProblem::residuals(const Eigen::VectorXd& theta, Eigen::VectorXd& out) const {
  const Model model = compile_model(vessel(theta), water_);
  int row = 0;
  for (const BrakingReference& b : data_.braking) {
    out[row++] = run_braking(model, b.speed, protocol_).glide / b.actual - 1.0;
  }
  for (const TurningReference& ref : data_.turning) {
    const TurningResult r =
        run_turning_at_push(model, push(theta, ref.yaw_rate), ref.yaw_rate, protocol_);
    for (int m = 0; m < 4; ++m) {
      // an unfinished circle counts as a 100 % miss, keeping the cost finite
      out[row++] = std::isfinite(r.metric[m]) ? r.metric[m] / ref.actual[m] - 1.0 : 1.0;
    }
    out[row++] = r.yaw_rate / ref.yaw_rate - 1.0;
  }
  out[row++] = model.top_speed / data_.top_speed - 1.0;
  if (!options_.priors) return;
  for (int i = 0; i < size(); ++i) {
    const FreeParameter& f = parameters_[i];
    if (!f.has_prior) continue;
    const double z = f.relative ? std::log(std::max(theta[i], 1e-12) / f.prior) / f.prior_sigma
                                : (theta[i] - f.prior) / f.prior_sigma;
    out[row++] = kTrialScatter * z;
  }
}

}  // namespace detail
}  // namespace usv
