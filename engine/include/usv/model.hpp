#pragma once
/// @file model.hpp
/// The immutable model: vessel, water and time step compiled into flat, derived constants.
/// Nothing in a step reads a spec; every engine function takes `const Model&`.

#include "usv/real.hpp"
#include "usv/vessel.hpp"
#include "usv/water.hpp"

namespace usv {

inline constexpr int kMaxStrips = 32;          // strips of the strip-theory hull
inline constexpr int kMaxWaveComponents = 16;  // lanes of the wave kernel (padded with zeros)

/// Time stepping (Sec. 4.1: 0.02 s physics step; Sec. 3.2: one action per 0.1 s).
struct StepSpec {
  double physics_dt = 0.02;  // [s]
  int substeps = 5;          // physics steps per action
  // physics steps at the start of each action period that the previous command still holds:
  // the control computer's inference delay (usv/scenario.hpp TimingSpec::command_delay)
  int command_delay_substeps = 0;
};

/// Compiled model. All arrays are sized up front; fields are read-only during a step.
struct Model {
  VesselSpec vessel;  // the spec it was compiled from (cold: names, provenance)
  WaterSpec water;
  StepSpec step;

  // rigid body with added mass, Eq. (3)
  Real mass_surge;        // [kg] m + m_u
  Real mass_sway;         // [kg] m + m_v
  Real inertia_yaw;       // [kg m^2] I_z + J_z
  Real munk_coefficient;  // [kg] m_v - m_u, Munk moment N = -(m_v - m_u) u_r v_r
  Real density;           // [kg/m^3]
  Real draft;             // [m] T = m / (rho * waterplane area), flat-bottomed sections

  // strip-theory hull (midpoint rule)
  int num_strips;
  Real strip_length;                       // [m] dx
  Real strip_x[kMaxStrips];                // [m] body-frame x of strip centres
  Real strip_beam[kMaxStrips];             // [m] sectional beam B_j
  Real strip_beam_sq_quarter[kMaxStrips];  // [m^2] B_j^2 / 4, argument of the sinc factor
  Real sway_linear, sway_yaw;              // [N s/m], [N s] Y_v, Y_r
  Real crossflow_per_strip;                // [kg/m] 0.5 rho T C_D dx
  Real sway_diffraction;                   // [-] 1 + m_v / (rho V): long-wave diffraction in sway
  Real surge_diffraction;                  // [-] 1 + m_u / (rho V)

  // lumped damping
  Real surge_linear;      // [N s/m]
  Real surge_quadratic;   // [N s^2/m^2]
  Real surge_tail_speed;  // [m/s]
  Real yaw_linear;        // [N m s] N_r
  Real yaw_sway;          // [N s] N_v

  // water-jets
  Real jet_x, jet_y;           // [m]
  Real jet_max_thrust;         // [N] per jet
  Real jet_max_nozzle_angle;   // [rad]
  Real jet_differential_gain;  // [-]
  Real actuator_blend;         // [-] 1 - exp(-dt / tau): exact first-order lag per substep
  Real thrust_fall_blend;      // [-] the same for a falling thrust (spin-down); = actuator_blend
                               //     when spin_down_time_constant is 0
  Real jet_time_constant;      // [s] tau of the command lag (0: none)
  Real jet_spin_down_time_constant;  // [s] tau of a falling thrust (0: the command lag's)

  // environment (world frame)
  Real current_x, current_y;      // [m/s]
  Real wind_x, wind_y;            // [m/s]
  Real wind_coef_x, wind_coef_y;  // [N s^2/m^2] 0.5 rho_air C_D A
  Real wind_coef_n;               // [N s^2/m] yaw coefficient, VRX form
  bool stokes_drift;

  // wave band: component i has frequency uniform in [omega_lo + i domega, + domega)
  int num_wave_components;  // 0 when calm
  double wave_omega_lo;     // [rad/s]
  double wave_domega;       // [rad/s]

  Real dt;  // [s] physics step
  int substeps;

  /// [m/s] straight-line speed at full push in calm water, still air: where push_for_speed
  /// (trials.hpp) reaches 1. The surge observation's full scale and the planners' cruise speed.
  double top_speed;
};

/// Builds a Model; throws InputError if a value is out of range or the combination is invalid.
Model compile_model(const VesselSpec& vessel, const WaterSpec& water, const StepSpec& step = {});

/// One-sided spectral density S(omega) [m^2 s] of the model's sea state.
double wave_spectral_density(const WaveSpec& waves, double omega);

/// Fraction of the spectrum's variance inside the model's frequency band (the rest is not
/// represented; docs/physics.md#wave-levels reports it per level).
double wave_band_energy_fraction(const WaveSpec& waves);

}  // namespace usv
