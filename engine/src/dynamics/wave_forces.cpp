#include "dynamics/wave_forces.hpp"

namespace usv::detail {

WaveLoad wave_load(const Model& m, const LaneBlock& b, Lanes cos_psi, Lanes sin_psi) {
  const Lanes zero = Lanes{} + Real(0);
  WaveLoad out{zero, zero, zero, zero, zero};
  const Real dx = m.strip_length;
  const Real first_x = m.strip_x[0];
  Lanes orbital_x = zero, orbital_y = zero;
  Lanes fx = zero, fy = zero, fn = zero;
  for (int i = 0; i < m.num_wave_components; ++i) {
    // body-frame wavenumber: k_x along the hull, k_y across it
    const Lanes k = b.wave_number[i];
    const Lanes kx = k * (b.wave_dir_cos[i] * cos_psi + b.wave_dir_sin[i] * sin_psi);
    const Lanes ky = k * (b.wave_dir_sin[i] * cos_psi - b.wave_dir_cos[i] * sin_psi);
    const Lanes ky2 = ky * ky;
    const Lanes theta0 = b.wave_omega[i] * b.time -
                         k * (b.wave_dir_cos[i] * b.x + b.wave_dir_sin[i] * b.y) + b.wave_phase[i];
    Lanes s0, c0;
    math::sincos(theta0, s0, c0);
    orbital_x += b.wave_orbital[i] * c0 * b.wave_dir_cos[i];
    orbital_y += b.wave_orbital[i] * c0 * b.wave_dir_sin[i];

    // Strip j sits at p + R(psi)(x_j, 0), so its phase is theta_0 - k_x x_j. Stepping the phase
    // by one strip is a rotation by k_x dx: exact up to rounding, 4 products instead of a
    // sincos. The sectional sinc(k_y B_j / 2) is recomputed only where the beam changes.
    Lanes sin_t, cos_t, sin_d, cos_d;
    math::sincos(theta0 - kx * first_x, sin_t, cos_t);
    math::sincos(kx * dx, sin_d, cos_d);
    Lanes sum = zero, moment_sum = zero, weight = zero;
    Real beam = -1;
    for (int j = 0; j < m.num_strips; ++j) {
      if (m.strip_beam[j] != beam) {
        beam = m.strip_beam[j];
        weight = beam * math::sinc_from_square<Lanes>(ky2 * m.strip_beam_sq_quarter[j]);
      }
      const Lanes f = weight * sin_t;
      sum += f;
      moment_sum += f * m.strip_x[j];
      const Lanes sn = sin_t * cos_d - cos_t * sin_d;
      cos_t = cos_t * cos_d + sin_t * sin_d;
      sin_t = sn;
    }
    // f_j = -rho g a B_j (1 - e^-kT)/k sinc(k_y B_j/2) sin(theta_j) (k_x, k_y) dx
    const Lanes c = b.wave_force[i] * dx;
    fx -= c * sum * kx;
    fy -= c * sum * ky;
    fn -= c * moment_sum * ky;
  }
  out.x = fx * m.surge_diffraction;
  out.y = fy * m.sway_diffraction;
  out.n = fn * m.sway_diffraction;
  out.orbital_u = orbital_x * cos_psi + orbital_y * sin_psi;
  out.orbital_v = -orbital_x * sin_psi + orbital_y * cos_psi;
  return out;
}

}  // namespace usv::detail
