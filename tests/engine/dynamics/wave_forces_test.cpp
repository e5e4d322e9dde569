// Tests engine/src/dynamics/wave_forces.cpp against closed forms, and controllability in waves.
#include "dynamics/wave_forces.hpp"

#include "dynamics/lane_block.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace usv {
namespace {

// A box hull (no bow taper) in a single regular wave of amplitude a, frequency omega,
// travelling toward `direction`.
struct RegularWave {
  Model model;
  State state;
  RegularWave(double a, double omega, double direction) {
    VesselSpec v = test::usv100();
    v.hull.bow_taper_length = 0;
    WaterSpec water;
    water.waves = wave_level(2);
    water.waves.components = 1;
    model = compile_model(v, water);
    state = test::started_state(model, 1, 1);
    const double k = omega * omega / kGravity;
    state.wave_omega[0] = static_cast<Real>(omega);
    state.wave_number[0] = static_cast<Real>(k);
    state.wave_dir_cos[0] = static_cast<Real>(std::cos(direction));
    state.wave_dir_sin[0] = static_cast<Real>(std::sin(direction));
    state.wave_phase[0] = 0;
    state.wave_force[0] =
        static_cast<Real>(model.density * kGravity * a * (1 - std::exp(-k * model.draft)) / k);
    state.wave_orbital[0] = static_cast<Real>(omega * a * std::exp(-0.5 * k * model.draft));
  }
  // largest |force| and |orbital velocity| over one period, hull at the origin heading +x
  void amplitudes(double& x, double& y, double& n, double& orbital) {
    x = y = n = orbital = 0;
    const double period = 2 * kPi / state.wave_omega[0];
    for (int i = 0; i < 2000; ++i) {
      state.world_time[0] = static_cast<Real>(period * i / 2000);
      detail::LaneBlock block;
      detail::load_block(model, state, 0, 1, block);
      const detail::WaveLoad load =
          detail::wave_load(model, block, Lanes{} + Real(1), Lanes{} + Real(0));
      x = std::max(x, std::fabs(double(load.x[0])));
      y = std::max(y, std::fabs(double(load.y[0])));
      n = std::max(n, std::fabs(double(load.n[0])));
      orbital = std::max(orbital, std::hypot(double(load.orbital_u[0]), double(load.orbital_v[0])));
    }
  }
};

double sinc(double z) { return z == 0 ? 1 : std::sin(z) / z; }

TEST(WaveForces, HeadSeaSurgeForceMatchesTheBoxHullClosedForm) {
  const double a = 0.05, omega = 4.0;
  RegularWave wave(a, omega, kPi);  // travelling toward -x: head sea
  double x, y, n, orbital;
  wave.amplitudes(x, y, n, orbital);
  const Model& m = wave.model;
  const double k = omega * omega / kGravity, L = m.vessel.hull.length, B = m.vessel.hull.beam;
  // X = rho g a B (1 - e^-kT) L sinc(kL/2), times the long-wave diffraction factor
  const double expected = m.density * kGravity * a * B * (1 - std::exp(-k * m.draft)) * L *
                          sinc(k * L / 2) * m.surge_diffraction;
  EXPECT_NEAR(x, expected, 0.005 * expected);
  EXPECT_LT(y, 1e-4 * expected);
  EXPECT_LT(n, 1e-4 * expected);
  EXPECT_NEAR(orbital, omega * a * std::exp(-0.5 * k * m.draft), 1e-4);
}

TEST(WaveForces, LongWaveLimitIsRhoVolumeTimesOrbitalAcceleration) {
  const double a = 0.05, omega = 1.0;  // lambda = 62 m >> L
  RegularWave wave(a, omega, 0.0);
  double x, y, n, orbital;
  wave.amplitudes(x, y, n, orbital);
  const Model& m = wave.model;
  const double volume = m.vessel.hull.mass / m.density;
  const double expected = m.density * volume * omega * omega * a * m.surge_diffraction;
  EXPECT_NEAR(x, expected, 0.01 * expected);
}

TEST(WaveForces, BeamSeaSwayForceMatchesTheSectionSinc) {
  const double a = 0.04, omega = 6.0;
  RegularWave wave(a, omega, kPi / 2);
  double x, y, n, orbital;
  wave.amplitudes(x, y, n, orbital);
  const Model& m = wave.model;
  const double k = omega * omega / kGravity, L = m.vessel.hull.length, B = m.vessel.hull.beam;
  const double expected = m.density * kGravity * a * B * (1 - std::exp(-k * m.draft)) *
                          sinc(k * B / 2) * L * m.sway_diffraction;
  EXPECT_NEAR(y, expected, 0.005 * expected);
  EXPECT_LT(x, 1e-4 * expected);
}

TEST(WaveForces, QuarteringSeaMakesAYawMoment) {
  RegularWave wave(0.04, 6.0, kPi / 4);
  double x, y, n, orbital;
  wave.amplitudes(x, y, n, orbital);
  EXPECT_GT(n, 0.05);  // short waves (lambda ~ 1.7 L) do not cancel along the hull
}

// A proportional heading controller steering toward a point 25 m ahead: at every wave level the
// boat must hold its course and arrive.
TEST(WaveForces, BoatStaysControllableAtEveryLevel) {
  for (int level = 1; level <= 3; ++level) {
    const Model m = test::usv100_model(level);
    const int worlds = 16;
    State s = test::started_state(m, worlds, 100 + level);
    std::vector<Real> actions(2 * worlds);
    std::vector<int> arrival(worlds, -1);
    std::vector<double> error_sq(worlds, 0);
    const double goal_x = 25, goal_y = 0;
    for (int step = 0; step < 400; ++step) {
      for (int w = 0; w < worlds; ++w) {
        const double bearing = std::atan2(goal_y - s.hull_y[w], goal_x - s.hull_x[w]);
        const double error = math::wrap_angle<Real>(static_cast<Real>(bearing - s.hull_psi[w]));
        if (arrival[w] < 0) error_sq[w] += error * error;
        actions[2 * w] = 0.8f;
        actions[2 * w + 1] = static_cast<Real>(std::clamp(3.0 * error, -1.0, 1.0));
        if (arrival[w] < 0 && std::hypot(goal_x - s.hull_x[w], goal_y - s.hull_y[w]) < 1.0) {
          arrival[w] = step;
        }
      }
      step_dynamics(m, s, actions.data(), 2);
    }
    std::vector<double> rms(worlds);
    for (int w = 0; w < worlds; ++w) {
      EXPECT_GE(arrival[w], 0) << "level " << level << " world " << w << " never arrived";
      EXPECT_LT(arrival[w], 300) << "level " << level << " world " << w;
      rms[w] = std::sqrt(error_sq[w] / std::max(arrival[w], 1));
    }
    // typical heading error ~8 degrees (observed 0.13-0.17 rad), a rare steep wave group may
    // knock one boat off by more
    std::sort(rms.begin(), rms.end());
    EXPECT_LT(rms[worlds / 2], 0.25) << "level " << level << " median heading rms";
    EXPECT_LT(rms.back(), 0.7) << "level " << level << " worst heading rms";
  }
}

}  // namespace
}  // namespace usv
