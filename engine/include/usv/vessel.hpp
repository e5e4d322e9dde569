#pragma once
/// @file vessel.hpp
/// The vessel parameter file: hull geometry, inertia, damping, water-jets and windage.
/// Format and provenance: docs/vessel-format.md; the shipped USV100 file is written by
/// `usv calibrate` (docs/maneuvering.md).

#include <string>
#include <vector>

namespace usv {

/// Hull geometry and rigid-body inertia. Body frame: origin at midship, x forward, y to port,
/// z up (right-handed; docs/physics.md#frames).
struct HullSpec {
  double length = 1.00;            // [m] overall length L
  double beam = 0.45;              // [m] maximum beam B
  double height = 0.28;            // [m] hull height (sets the collision box in later layers)
  double bow_taper_length = 0.30;  // [m] length over which the beam narrows to bow_beam
  double bow_beam = 0.15;          // [m] waterline beam at the stem
  int strips = 10;                 // [-] strips of the strip-theory hull, midpoint rule
  double mass = 15.0;              // [kg] m
  double inertia_z = 0.94;         // [kg m^2] I_z = m (0.25 L)^2 (the Otter's R66, MSS otter.m)
  double added_mass_surge = 2.5;   // [kg] m_u = -X_udot (Soeding)
  double added_mass_sway = 5.8;    // [kg] m_v = -Y_vdot (strip theory, rho pi T^2 L / 2)
  double added_inertia_z = 0.48;   // [kg m^2] J_z = -N_rdot (m_v L^2 / 12)
};

/// Hydrodynamic damping. The linear part is lumped, as the MMG derivatives of Eq. (3)'s hull
/// forces; the nonlinear cross-flow drag is summed strip by strip along the hull.
struct DampingSpec {
  double surge_linear = 4.0;       // [N s/m] d1 in X = -(d1 phi(u) + d2 u|u|)
  double surge_quadratic = 0.5;    // [N s^2/m^2] d2
  double surge_tail_speed = 0.15;  // [m/s] u*: below it the linear term fades as u|u|/u*
  double sway_linear = 60.0;       // [N s/m] Y_v in Y = -(Y_v v + Y_r r)
  double sway_yaw = 0.0;           // [N s] Y_r
  double yaw_sway = -5.0;          // [N s] N_v in N = -(N_v v + N_r r); < 0: lateral
                                   // resistance centre ahead of midship
  double yaw_linear = 1.4;         // [N m s] N_r
  double crossflow_drag = 0.56;    // [-] cross-flow drag coefficient C_D (Hoerner, B/2T~3.7)
};

/// Twin stern water-jets with steerable nozzles (Sec. 2.2.1: "twin-jet pump drive located at
/// the stern").
struct JetSpec {
  double x = -0.50;                // [m] longitudinal position of both nozzles
  double y = 0.12;                 // [m] lateral offset of each jet (port +y, starboard -y)
  double max_thrust = 5.0;         // [N] thrust of one jet at push = 1
  double max_nozzle_angle = 0.50;  // [rad] nozzle deflection at |turn| = 1
  double differential_gain = 0.5;  // [-] thrust split: T = push (1 +/- gain turn)
  double time_constant = 0.023;    // [s] first-order inertial link (Sec. 4.4.1: 23 ms)
  /// [s] lag of a falling thrust (the impeller spinning down after a cut): T decays as
  /// exp(-t / tau_down) toward a lower command. 0: off, falling thrust uses time_constant.
  double spin_down_time_constant = 0.0;
};

/// Above-water area for wind loads, in the form of VRX's USVWind plugin
/// (docs/physics.md#current-and-wind; the USV100 areas:
/// docs/maneuvering.md#fixed-parameters-geometry-mass-and-added-masses).
struct WindageSpec {
  double frontal_area = 0.10;     // [m^2]
  double lateral_area = 0.22;     // [m^2]
  double drag_coefficient = 1.0;  // [-]
};

/// Everything a vessel parameter file holds.
struct VesselSpec {
  std::string name = "USV100";
  HullSpec hull;
  DampingSpec damping;
  JetSpec jets;
  WindageSpec windage;
  std::string provenance;  // free text: how the numbers were obtained
  /// [m/s] approach speeds of the reference turning trials, identified by `usv calibrate`
  /// (the paper does not state them); optional [trials] table of the file.
  std::vector<double> trial_approach_speeds;
  /// [m/s] surge speed below which a braking trial counts as stopped, when the calibration
  /// identified it (the trial's stop criterion); 0: TrialProtocol::stop_speed.
  double trial_stop_speed = 0.0;
};

/// Loads and validates a vessel parameter file (TOML). Every key is required; an unknown key,
/// a wrong type or an out-of-range value throws InputError naming file, line and key.
VesselSpec load_vessel_file(const std::string& path);

/// Parses vessel TOML text; `source_name` is used in error messages.
VesselSpec parse_vessel(const std::string& text, const std::string& source_name);

/// Checks physical ranges of a spec built in code; throws InputError naming the field.
void validate_vessel(const VesselSpec& spec, const std::string& source_name);

/// Serialises a spec to TOML text that load_vessel_file reads back to the same values.
std::string format_vessel(const VesselSpec& spec);

/// Writes format_vessel(spec) atomically (temporary file in the same folder, then rename).
void write_vessel_file(const VesselSpec& spec, const std::string& path);

}  // namespace usv
