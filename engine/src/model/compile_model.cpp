// Spec -> Model: validation, unit conversion and the constants a step needs.
#include "dynamics/actuators.hpp"

#include "usv/error.hpp"
#include "usv/model.hpp"
#include "usv/trials.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace usv {
namespace {

void require(bool ok, const std::string& field, const std::string& rule) {
  if (!ok) throw InputError("model: " + field + ": " + rule);
}

// Sectional beam: constant aft, narrowing linearly over the bow taper to the stem beam.
double section_beam(const HullSpec& hull, double x) {
  const double taper_start = 0.5 * hull.length - hull.bow_taper_length;
  if (hull.bow_taper_length <= 0.0 || x <= taper_start) return hull.beam;
  const double s = (x - taper_start) / hull.bow_taper_length;
  return hull.beam + s * (hull.bow_beam - hull.beam);
}

void compile_hull(const VesselSpec& vessel, double density, Model& m) {
  const HullSpec& h = vessel.hull;
  m.num_strips = h.strips;
  const double dx = h.length / h.strips;
  m.strip_length = static_cast<Real>(dx);
  double waterplane = 0.0;
  for (int j = 0; j < kMaxStrips; ++j) {
    const bool used = j < h.strips;
    const double x = -0.5 * h.length + (j + 0.5) * dx;
    const double b = used ? section_beam(h, x) : 0.0;
    m.strip_x[j] = used ? static_cast<Real>(x) : Real(0);
    m.strip_beam[j] = static_cast<Real>(b);
    m.strip_beam_sq_quarter[j] = static_cast<Real>(0.25 * b * b);
    waterplane += b * dx;
  }
  // Flat-bottomed sections of one draft carry the weight: T = m / (rho A_wp).
  const double draft = h.mass / (density * waterplane);
  const double volume = h.mass / density;
  m.draft = static_cast<Real>(draft);
  m.density = static_cast<Real>(density);
  m.mass_surge = static_cast<Real>(h.mass + h.added_mass_surge);
  m.mass_sway = static_cast<Real>(h.mass + h.added_mass_sway);
  m.inertia_yaw = static_cast<Real>(h.inertia_z + h.added_inertia_z);
  m.munk_coefficient = static_cast<Real>(h.added_mass_sway - h.added_mass_surge);
  // Long-wave (G.I. Taylor) diffraction adds the added mass to the Froude-Krylov force.
  m.surge_diffraction = static_cast<Real>(1.0 + h.added_mass_surge / (density * volume));
  m.sway_diffraction = static_cast<Real>(1.0 + h.added_mass_sway / (density * volume));

  const DampingSpec& d = vessel.damping;
  m.sway_linear = static_cast<Real>(d.sway_linear);
  m.sway_yaw = static_cast<Real>(d.sway_yaw);
  m.yaw_sway = static_cast<Real>(d.yaw_sway);
  m.crossflow_per_strip = static_cast<Real>(0.5 * density * draft * d.crossflow_drag * dx);
  m.surge_linear = static_cast<Real>(d.surge_linear);
  m.surge_quadratic = static_cast<Real>(d.surge_quadratic);
  m.surge_tail_speed = static_cast<Real>(d.surge_tail_speed);
  m.yaw_linear = static_cast<Real>(d.yaw_linear);
}

void compile_jets(const VesselSpec& vessel, const StepSpec& step, Model& m) {
  const JetSpec& j = vessel.jets;
  m.jet_x = static_cast<Real>(j.x);
  m.jet_y = static_cast<Real>(j.y);
  m.jet_max_thrust = static_cast<Real>(j.max_thrust);
  m.jet_max_nozzle_angle = static_cast<Real>(j.max_nozzle_angle);
  m.jet_differential_gain = static_cast<Real>(j.differential_gain);
  // T_dot = (T_cmd - T) / tau; the impeller spins down more slowly than the 23 ms command lag
  // (off: the same lag).
  m.jet_time_constant = static_cast<Real>(j.time_constant);
  m.jet_spin_down_time_constant = static_cast<Real>(j.spin_down_time_constant);
  m.actuator_blend = lag_blend(step.physics_dt, j.time_constant);
  m.thrust_fall_blend = j.spin_down_time_constant > 0.0
                            ? lag_blend(step.physics_dt, j.spin_down_time_constant)
                            : m.actuator_blend;
}

void compile_environment(const VesselSpec& vessel, const WaterSpec& water, Model& m) {
  m.current_x = static_cast<Real>(water.current_speed * std::cos(water.current_direction));
  m.current_y = static_cast<Real>(water.current_speed * std::sin(water.current_direction));
  m.wind_x = static_cast<Real>(water.wind_speed * std::cos(water.wind_direction));
  m.wind_y = static_cast<Real>(water.wind_speed * std::sin(water.wind_direction));
  const WindageSpec& w = vessel.windage;
  m.wind_coef_x = static_cast<Real>(0.5 * kAirDensity * w.drag_coefficient * w.frontal_area);
  m.wind_coef_y = static_cast<Real>(0.5 * kAirDensity * w.drag_coefficient * w.lateral_area);
  // VRX USVWind yaw term N = -2 c_n u_a v_a; c_n puts the centre of pressure about L/20 off
  // midship at 45 degrees, typical of a low hull with its superstructure aft.
  m.wind_coef_n = static_cast<Real>(0.05 * m.wind_coef_y * vessel.hull.length);
  m.stokes_drift = water.stokes_drift;
}

void compile_waves(const WaveSpec& waves, const VesselSpec& vessel, Model& m) {
  m.num_wave_components = 0;
  m.wave_omega_lo = 0.0;
  m.wave_domega = 0.0;
  if (waves.spectrum == WaveSpectrum::kNone || waves.significant_height == 0.0) return;
  require(waves.significant_height > 0.0 && waves.significant_height < 20.0,
          "waves.significant_height", "must be in (0, 20) m");
  require(waves.peak_period > 0.1 && waves.peak_period < 30.0, "waves.peak_period",
          "must be in (0.1, 30) s");
  require(waves.components >= 1 && waves.components <= kMaxWaveComponents, "waves.components",
          "must be in [1, " + std::to_string(kMaxWaveComponents) + "]");
  require(waves.min_frequency_ratio > 0.0 && waves.min_frequency_ratio < waves.max_frequency_ratio,
          "waves.min_frequency_ratio", "must be positive and below max_frequency_ratio");
  require(waves.spreading >= 0.0 && waves.spreading <= 50.0, "waves.spreading",
          "must be in [0, 50]");
  require(waves.jonswap_gamma >= 1.0 && waves.jonswap_gamma <= 10.0, "waves.jonswap_gamma",
          "must be in [1, 10]");
  const double omega_p = 2.0 * kPi / waves.peak_period;
  const double lo = waves.min_frequency_ratio * omega_p;
  // The sectional sinc(k_y B / 2) is evaluated by a series that is accurate up to pi: waves
  // shorter than the beam average out across it and are not represented.
  const double omega_beam = std::sqrt(kGravity * 2.0 * kPi / vessel.hull.beam);
  const double hi = std::min(waves.max_frequency_ratio * omega_p, omega_beam);
  require(hi > lo, "waves.peak_period", "the whole spectrum lies above the hull's beam cut-off");
  m.num_wave_components = waves.components;
  m.wave_omega_lo = lo;
  m.wave_domega = (hi - lo) / waves.components;
}

// Bisection on push_for_speed(u) = 1 (it rises monotonically with u).
double solve_top_speed(const Model& m) {
  double lo = 0.0, hi = 50.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (push_for_speed(m, mid) < 1.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

Model compile_model(const VesselSpec& vessel, const WaterSpec& water, const StepSpec& step) {
  validate_vessel(vessel, "vessel '" + vessel.name + "'");
  require(water.density > 500.0 && water.density < 1500.0, "water.density",
          "must be in (500, 1500) kg/m^3");
  require(std::isfinite(water.current_speed) && water.current_speed >= 0.0 &&
              water.current_speed < 10.0,
          "water.current_speed", "must be in [0, 10) m/s");
  require(std::isfinite(water.wind_speed) && water.wind_speed >= 0.0 && water.wind_speed < 60.0,
          "water.wind_speed", "must be in [0, 60) m/s");
  require(step.physics_dt > 0.0 && step.physics_dt <= 0.1, "step.physics_dt",
          "must be in (0, 0.1] s");
  require(step.substeps >= 1 && step.substeps <= 1000, "step.substeps", "must be in [1, 1000]");
  require(step.command_delay_substeps >= 0 && step.command_delay_substeps < step.substeps,
          "timing.command_delay_s", "must be shorter than the action period");

  Model m{};
  m.vessel = vessel;
  m.water = water;
  m.step = step;
  m.dt = static_cast<Real>(step.physics_dt);
  m.substeps = step.substeps;
  compile_hull(vessel, water.density, m);
  compile_jets(vessel, step, m);
  compile_environment(vessel, water, m);
  compile_waves(water.waves, vessel, m);
  m.top_speed = solve_top_speed(m);
  return m;
}

}  // namespace usv
