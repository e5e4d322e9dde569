#pragma once
// The identification problem that calibration, identifiability and cross-validation share: the
// free parameters of a braking law with their search ranges and literature priors, and the
// residuals of the trials (docs/maneuvering.md#calibration).

#include "usv/trials.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace usv::detail {

struct FreeParameter {
  std::string name;      // vessel-file key, or push_intercept / push_per_yaw_rate
  double lo = 0;         // search range, internal unit (SI, radians)
  double hi = 0;         //
  bool relative = true;  // positive quantity: steps and sigmas relative (log-normal)
  bool has_prior = false;
  double prior = 0;                         // internal unit
  double prior_sigma = 0;                   // ln of the uncertainty factor (relative) or absolute
  double to_file = 1;                       // internal -> file unit (degrees for the nozzle angle)
  double* (*field)(VesselSpec&) = nullptr;  // nullptr: a push-law coefficient
  int push_law = -1;                        // 0: intercept, 1: slope
  // Scale of the coordinate the Hessian is conditioned in: the prior sigma, else 1 (relative)
  // or a tenth of the range (absolute).
  double scale() const { return has_prior ? prior_sigma : relative ? 1.0 : 0.1 * (hi - lo); }
};

class CalibrationProblem {
 public:
  CalibrationProblem(const VesselSpec& initial, const WaterSpec& water, const TrialData& data,
                     const CalibrationOptions& options, const TrialProtocol& protocol);

  int size() const { return static_cast<int>(parameters_.size()); }
  int num_trial_residuals() const {
    return static_cast<int>(data_.braking.size() + 5 * data_.turning.size()) + 1;
  }
  int num_prior_residuals() const { return num_priors_; }
  int num_residuals() const { return num_trial_residuals() + num_priors_; }
  const std::vector<FreeParameter>& parameters() const { return parameters_; }
  const TrialData& data() const { return data_; }
  const WaterSpec& water() const { return water_; }
  const TrialProtocol& protocol() const { return protocol_; }

  /// Physical values (internal units) <-> the solver's unconstrained space (logistic map).
  Eigen::VectorXd encode(const Eigen::VectorXd& theta) const;
  Eigen::VectorXd decode(const Eigen::VectorXd& p) const;

  /// Values of `start`'s parameters, with the push law through the approach pushes that
  /// `start`'s turning approach speeds (or the diameters' 2U/r) imply.
  Eigen::VectorXd values_of(const VesselSpec& start) const;
  /// The initial vessel with `theta` and the law's pinned terms applied.
  VesselSpec vessel(const Eigen::VectorXd& theta) const;
  /// Turning approach push a + b |r| under `theta`'s push law, clipped to [0, 1].
  double push(const Eigen::VectorXd& theta, double yaw_rate) const;

  /// Trial rows (relative errors) then prior rows (kTrialScatter * z-score).
  void residuals(const Eigen::VectorXd& theta, Eigen::VectorXd& out) const;

 private:
  VesselSpec initial_;
  WaterSpec water_;
  TrialData data_;
  CalibrationOptions options_;
  TrialProtocol protocol_;
  std::vector<FreeParameter> parameters_;
  int num_priors_ = 0;
};

/// Uncertainty of the parameters at `theta` (Gauss-Newton Hessian by forward differences in
/// the log / absolute coordinates); fills result.parameters and the condition numbers.
void estimate_uncertainty(const CalibrationProblem& problem, const Eigen::VectorXd& theta,
                          CalibrationResult& result);

}  // namespace usv::detail
