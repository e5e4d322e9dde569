// Tests engine/src/model/compile_model.cpp: derived constants and the rejection of bad specs.
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv {
namespace {

TEST(CompileModel, DraftCarriesTheWeight) {
  const Model m = test::usv100_model();
  double waterplane = 0;
  for (int j = 0; j < m.num_strips; ++j) waterplane += m.strip_beam[j] * m.strip_length;
  EXPECT_NEAR(m.density * waterplane * m.draft, m.vessel.hull.mass, 1e-4);
  EXPECT_EQ(m.num_strips, m.vessel.hull.strips);
  // midpoint strips cover the hull exactly
  EXPECT_NEAR(m.strip_x[0] - 0.5 * m.strip_length, -0.5 * m.vessel.hull.length, 1e-6);
  EXPECT_NEAR(m.strip_x[m.num_strips - 1] + 0.5 * m.strip_length, 0.5 * m.vessel.hull.length, 1e-6);
  // the bow tapers to the stem beam
  EXPECT_LT(m.strip_beam[m.num_strips - 1], m.strip_beam[0]);
}

TEST(CompileModel, AddedMassesEnterEquationThree) {
  const Model m = test::usv100_model();
  const HullSpec& h = m.vessel.hull;
  EXPECT_FLOAT_EQ(m.mass_surge, h.mass + h.added_mass_surge);
  EXPECT_FLOAT_EQ(m.mass_sway, h.mass + h.added_mass_sway);
  EXPECT_FLOAT_EQ(m.inertia_yaw, h.inertia_z + h.added_inertia_z);
  EXPECT_FLOAT_EQ(m.munk_coefficient, h.added_mass_sway - h.added_mass_surge);
}

TEST(CompileModel, ActuatorLagIsTheExactDiscreteFirstOrderLag) {
  const Model m = test::usv100_model();
  EXPECT_NEAR(m.actuator_blend, 1 - std::exp(-0.02 / 0.023), 1e-6);
}

TEST(CompileModel, WaveBandStaysBelowTheBeamCutoff) {
  const Model m = test::usv100_model(1);
  EXPECT_EQ(m.num_wave_components, 16);
  const double omega_hi = m.wave_omega_lo + m.num_wave_components * m.wave_domega;
  const double k_hi = omega_hi * omega_hi / kGravity;
  EXPECT_LE(k_hi * m.vessel.hull.beam / 2, kPi + 1e-9);
  EXPECT_EQ(test::usv100_model(0).num_wave_components, 0);
}

TEST(CompileModel, RejectsBadWaterAndSteps) {
  const VesselSpec v = test::usv100();
  WaterSpec water;
  water.density = 0;
  EXPECT_THROW(compile_model(v, water), InputError);
  water = WaterSpec{};
  water.waves = wave_level(2);
  water.waves.components = kMaxWaveComponents + 1;
  EXPECT_THROW(compile_model(v, water), InputError);
  StepSpec step;
  step.physics_dt = 0;
  EXPECT_THROW(compile_model(v, WaterSpec{}, step), InputError);
  VesselSpec heavy_bow = v;
  heavy_bow.hull.bow_beam = 2 * v.hull.beam;
  EXPECT_THROW(compile_model(heavy_bow, WaterSpec{}), InputError);
}

}  // namespace
}  // namespace usv
