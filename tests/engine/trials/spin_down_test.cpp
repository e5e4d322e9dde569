// Tests the jets' spin-down term (engine/src/dynamics/step.cpp, JetSpec::spin_down_time_constant):
// a falling thrust decays with its own time constant, a rising one keeps the 23 ms lag, the
// glide grows by u0 tau as linear momentum theory says, and the term off leaves the trial
// results bitwise as they were before it existed.
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv {
namespace {

// Thrust of the port jet after `actions` action steps under (push, 0), from a start settled on
// `start_push`.
double thrust_after(const Model& m, double start_push, double push, int actions) {
  WorldStart start;
  start.u = 1.0f;
  start.push = static_cast<Real>(start_push);
  State s = test::started_state(m, 1, 7, start);
  const std::vector<Real> a = test::uniform_actions(1, static_cast<Real>(push), 0);
  for (int i = 0; i < actions; ++i) step_dynamics(m, s, a.data(), 1);
  return s.jet_thrust_port[0];
}

TEST(SpinDown, FallingThrustDecaysWithItsTimeConstant) {
  VesselSpec v = test::usv100();
  v.jets.spin_down_time_constant = 0.4;
  const Model m = compile_model(v, WaterSpec{});
  const double t0 = v.jets.max_thrust * 0.8;  // settled on push 0.8, differential gain idle
  for (const int actions : {1, 4, 10}) {
    const double t = actions * m.substeps * m.dt;
    EXPECT_NEAR(thrust_after(m, 0.8, 0.0, actions), t0 * std::exp(-t / 0.4), 1e-4 * t0) << t;
  }
  // a rising thrust still follows the 23 ms command lag
  const double rise = thrust_after(m, 0.0, 1.0, 1);
  EXPECT_NEAR(rise, v.jets.max_thrust * (1 - std::exp(-0.1 / 0.023)), 1e-4 * v.jets.max_thrust);
  // off: the fall follows the command lag too
  v.jets.spin_down_time_constant = 0;
  const Model off = compile_model(v, WaterSpec{});
  EXPECT_EQ(off.thrust_fall_blend, off.actuator_blend);
  EXPECT_NEAR(thrust_after(off, 0.8, 0.0, 1), t0 * std::exp(-0.1 / 0.023), 1e-4 * t0);
}

TEST(SpinDown, GlideGrowsBySpeedTimesTimeConstantUnderLinearDrag) {
  // M u' = -d1 u + T0 exp(-t / tau) with T0 = d1 u0: the glide to rest grows by exactly u0 tau.
  VesselSpec v = test::usv100();
  v.damping.surge_quadratic = 0;
  v.damping.surge_tail_speed = 0;
  v.windage.frontal_area = 0;
  v.jets.spin_down_time_constant = 0;
  TrialProtocol protocol;
  protocol.stop_speed = 1e-3;
  const double base = run_braking(compile_model(v, WaterSpec{}), 1.0, protocol).glide;
  v.jets.spin_down_time_constant = 0.5;
  const double spun = run_braking(compile_model(v, WaterSpec{}), 1.0, protocol).glide;
  EXPECT_NEAR(spun - base, 1.0 * (0.5 - 0.023), 0.01);
}

TEST(SpinDown, OffLeavesTheTrialsBitwiseUnchanged) {
  // Glide distances and a turn of the vessel file as the engine computed them before the
  // spin-down term existed (float build, commit 41d0d71, `usv maneuver ... --json`).
  const VesselSpec v = parse_vessel(
      "[vessel]\nname = 'golden'\n[hull]\nlength_m = 1\nbeam_m = 0.45\nheight_m = 0.28\n"
      "bow_taper_length_m = 0.3\nbow_beam_m = 0.15\nstrips = 10\nmass_kg = 15\n"
      "inertia_z_kgm2 = 0.94\nadded_mass_surge_kg = 2.5\nadded_mass_sway_kg = 5.8\n"
      "added_inertia_z_kgm2 = 0.48\n[damping]\nsurge_linear_Ns_per_m = 3.73473962\n"
      "surge_quadratic_Ns2_per_m2 = 1.39476128\nsurge_tail_speed_mps = 0.17894852\n"
      "sway_linear_Ns_per_m = 90.5929329\nsway_yaw_Ns = -18.7572179\nyaw_sway_Ns = -1.2663145\n"
      "crossflow_drag_coefficient = 1.99902314\nyaw_linear_Nms = 1.31919539\n[jets]\nx_m = -0.5\n"
      "y_m = 0.12\nmax_thrust_N = 4.43962394\nmax_nozzle_angle_deg = 19.3352629\n"
      "differential_gain = 0.151628791\ntime_constant_s = 0.023\n[windage]\n"
      "frontal_area_m2 = 0.1\nlateral_area_m2 = 0.22\ndrag_coefficient = 1\n",
      "golden.toml");
  const Model m = compile_model(v, WaterSpec{});
  const double golden[4] = {0x1.1de4d144db51ep+1, 0x1.b6d379275e578p+1, 0x1.20ec4f76ef6a9p+2,
                            0x1.60a21b6f821cp+2};
  const double speeds[4] = {0.3, 0.6, 0.9, 1.2};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(run_braking(m, speeds[i]).glide, golden[i]) << speeds[i];
  const TurningResult turn = run_turning(m, 1.01314781, 0.35);
  const double golden_turn[4] = {0x1.cb3d6b8bac2efp+1, 0x1.6fdbb6e1ef1e5p+2, 0x1.74248d44b9c68p+1,
                                 0x1.6a37a20cp+2};
  for (int k = 0; k < 4; ++k) EXPECT_EQ(turn.metric[k], golden_turn[k]) << kTurningMetrics[k];
}

}  // namespace
}  // namespace usv
