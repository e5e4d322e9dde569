// Tests engine/src/state/state.cpp: allocation from the field table, keyed wave sampling, hashes.
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv {
namespace {

TEST(State, EveryFieldIsSizedByItsWidth) {
  const State s = make_state(37, 1);
  EXPECT_EQ(s.hull_x.size(), 37u);
  EXPECT_EQ(s.wave_omega.size(), 37u * kMaxWaveComponents);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(s.wave_omega.data()) % 64, 0u);
}

TEST(State, ResetSetsStartAndSettledActuators) {
  const Model m = test::usv100_model();
  WorldStart start;
  start.x = 1, start.y = 2, start.psi = 0.5f, start.u = 0.7f, start.push = 0.4f;
  State s = test::started_state(m, 3, 9, start);
  EXPECT_EQ(s.world_episode[1], 1u);
  EXPECT_EQ(s.hull_x[1], 1.0f);
  EXPECT_EQ(s.hull_psi[2], 0.5f);
  EXPECT_FLOAT_EQ(s.jet_thrust_port[0], 0.4f * m.jet_max_thrust);
  EXPECT_FLOAT_EQ(s.jet_thrust_starboard[0], 0.4f * m.jet_max_thrust);
  EXPECT_EQ(s.jet_nozzle_angle[0], 0.0f);
}

TEST(State, WavesAreKeyedBySeedWorldAndEpisode) {
  const Model m = test::usv100_model(2);
  State a = test::started_state(m, 4, 11);
  State b = test::started_state(m, 4, 11);
  State c = test::started_state(m, 4, 12);
  EXPECT_EQ(hash_state(a), hash_state(b));
  EXPECT_NE(hash_state(a), hash_state(c));
  EXPECT_NE(a.wave_phase[0], a.wave_phase[kMaxWaveComponents]);  // worlds differ
  const Real first_episode = a.wave_phase[0];
  reset_world(m, a, 0, {});
  EXPECT_NE(a.wave_phase[0], first_episode);  // a new episode draws a new sea
  EXPECT_EQ(hash_world(a, 1), hash_world(b, 1));
}

TEST(State, SampledSeaHasTheSpectrumsVariance) {
  // Variance of the sampled elevation, sum a^2 / 2 averaged over many worlds, equals the
  // spectrum's variance inside the band.
  const Model m = test::usv100_model(2);
  const int worlds = 2000;
  State s = test::started_state(m, worlds, 5);
  double variance = 0;
  for (int w = 0; w < worlds; ++w) {
    for (int i = 0; i < m.num_wave_components; ++i) {
      const double omega = s.wave_omega[w * kMaxWaveComponents + i];
      const double a = std::sqrt(2 * wave_spectral_density(m.water.waves, omega) * m.wave_domega);
      variance += 0.5 * a * a;
      EXPECT_NEAR(s.wave_number[w * kMaxWaveComponents + i], omega * omega / kGravity,
                  1e-6 * omega * omega / kGravity);
    }
  }
  variance /= worlds;
  const double hs = m.water.waves.significant_height;
  const double expected = hs * hs / 16 * wave_band_energy_fraction(m.water.waves);
  EXPECT_NEAR(variance, expected, 0.05 * expected);
  // with fewer components than lanes, the padding carries no wave
  WaterSpec few;
  few.waves = wave_level(2);
  few.waves.components = 5;
  const Model m5 = compile_model(test::usv100(), few);
  State s5 = test::started_state(m5, 1, 5);
  EXPECT_GT(s5.wave_force[4], 0.0f);
  EXPECT_EQ(s5.wave_force[5], 0.0f);
  EXPECT_EQ(s5.wave_omega[kMaxWaveComponents - 1], 0.0f);
}

TEST(State, StokesDriftFollowsTheMeanWaveDirection) {
  const Model m = test::usv100_model(3);  // waves travel toward +x
  State s = test::started_state(m, 200, 3);
  double drift_x = 0, drift_y = 0;
  for (int w = 0; w < 200; ++w) drift_x += s.wave_stokes_x[w], drift_y += s.wave_stokes_y[w];
  EXPECT_GT(drift_x / 200, 0.005);
  EXPECT_LT(std::fabs(drift_y / 200), 0.3 * drift_x / 200);
}

}  // namespace
}  // namespace usv
