#pragma once
// Strip-theory Froude-Krylov wave excitation, after Salvesen, Tuck and Faltinsen (1970) in the time
// domain (docs/physics.md#froudekrylov-force-per-strip).

#include "dynamics/lane_block.hpp"

namespace usv::detail {

/// Wave load on every lane of a block and the orbital velocity of the water at the hull
/// centres, body frame.
struct WaveLoad {
  Lanes x, y, n;               // [N], [N], [N m]
  Lanes orbital_u, orbital_v;  // [m/s] at mid-draft
};

/// Sums the Froude-Krylov force of every spectral component over every strip, each evaluated
/// at the strip's instantaneous world position p + R(psi) (x_j, 0).
WaveLoad wave_load(const Model& model, const LaneBlock& block, Lanes cos_psi, Lanes sin_psi);

}  // namespace usv::detail
