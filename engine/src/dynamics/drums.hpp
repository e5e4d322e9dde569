#pragma once
// Drifting oil drums (docs/physics.md#drifting-drums): each drum's velocity relaxes toward
// the local water velocity (current, Stokes drift, wave orbital velocity at the drum) plus windage.
// Stepped per lane block, one drum of 16 worlds at a time, once per action period.

#include "dynamics/lane_block.hpp"

#include "usv/fast_math.hpp"

namespace usv::detail {

struct DrumDrift {
  Real blend;  // 1 - exp(-dt / tau) over one action period
  Real dt;     // [s] action period
};

/// Advances one drum in every lane of `block`; x, y, vx, vy are its lanes (exact relaxation of
/// the velocity, then the position with the new velocity); windage_x, windage_y [m/s] are each
/// world's windage velocity (windage ratio x wind).
inline void drift_drums(const Model& m, const LaneBlock& b, const DrumDrift& d,
                        const Lanes& windage_x, const Lanes& windage_y, Lanes& x, Lanes& y,
                        Lanes& vx, Lanes& vy) {
  const Lanes zero = Lanes{} + Real(0);
  Lanes orbital_x = zero, orbital_y = zero;
  for (int i = 0; i < m.num_wave_components; ++i) {
    const Lanes theta = b.wave_omega[i] * b.time -
                        b.wave_number[i] * (b.wave_dir_cos[i] * x + b.wave_dir_sin[i] * y) +
                        b.wave_phase[i];
    Lanes sn, cs;
    math::sincos<Lanes>(theta, sn, cs);
    orbital_x += b.wave_orbital[i] * cs * b.wave_dir_cos[i];
    orbital_y += b.wave_orbital[i] * cs * b.wave_dir_sin[i];
  }
  const Lanes target_x = b.current_x + windage_x + b.stokes_x + orbital_x;
  const Lanes target_y = b.current_y + windage_y + b.stokes_y + orbital_y;
  vx += d.blend * (target_x - vx);
  vy += d.blend * (target_y - vy);
  x += vx * d.dt;
  y += vy * d.dt;
}

}  // namespace usv::detail
