// One physics step of a block of worlds, and the batched action step (dynamics/block_loop.hpp).
#include "dynamics/actuators.hpp"
#include "dynamics/block_loop.hpp"
#include "dynamics/hull_forces.hpp"
#include "dynamics/lane_block.hpp"
#include "dynamics/wave_forces.hpp"

#include "usv/dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace usv {
namespace detail {

void substep_block(const Model& m, LaneBlock& b) {
  // first-order lag of the jets toward the held command (exact over dt); a falling thrust
  // follows the impeller's spin-down lag (the same blend when that term is off)
  const JetCommand<Lanes> target = jet_command<Lanes>(m, b.push, b.turn);
  const Lanes blend_port = target.thrust_port < b.thrust_port ? b.fall_blend : b.rise_blend;
  const Lanes blend_starboard =
      target.thrust_starboard < b.thrust_starboard ? b.fall_blend : b.rise_blend;
  b.thrust_port += blend_port * (target.thrust_port - b.thrust_port);
  b.thrust_starboard += blend_starboard * (target.thrust_starboard - b.thrust_starboard);
  b.nozzle += b.rise_blend * (target.nozzle_angle * b.nozzle_scale - b.nozzle);

  Lanes sin_psi, cos_psi;
  math::sincos(b.psi, sin_psi, cos_psi);
  // current + Stokes drift in the body frame
  const Lanes current_x = b.current_x + b.stokes_x;
  const Lanes current_y = b.current_y + b.stokes_y;
  const Lanes current_u = current_x * cos_psi + current_y * sin_psi;
  const Lanes current_v = -current_x * sin_psi + current_y * cos_psi;

  // The hull damps against the water's velocity, including the waves' orbital velocity at its
  // centre, as the drag term of Morison's equation acts on the relative velocity (Morison et al.
  // 1950; docs/physics.md#hull-forces-simplified-strip-theory).
  const WaveLoad waves = wave_load(m, b, cos_psi, sin_psi);
  const Lanes u_rel = b.u - current_u;
  const Lanes v_rel = b.v - current_v;
  Lanes hull_y, hull_n;
  sway_yaw_damping<Lanes>(m, v_rel - waves.orbital_v, b.r, hull_y, hull_n);
  hull_y *= b.damping_scale;
  hull_n *= b.damping_scale;
  const Lanes hull_x = surge_damping<Lanes>(m, u_rel - waves.orbital_u) * b.damping_scale;

  // jets: total thrust along the nozzle direction, differential thrust as a couple
  Lanes sin_nozzle, cos_nozzle;
  math::sincos(b.nozzle, sin_nozzle, cos_nozzle);
  const Lanes thrust = (b.thrust_port + b.thrust_starboard) * b.thrust_scale;
  const Lanes jet_y = thrust * sin_nozzle;
  const Lanes jet_x = thrust * cos_nozzle;
  const Lanes jet_n = m.jet_x * jet_y + m.jet_y * cos_nozzle *
                                            ((b.thrust_starboard - b.thrust_port) * b.thrust_scale);

  // wind on the topsides (VRX USVWind form), air velocity relative to the moving hull
  const Lanes air_x = b.wind_x - (b.u * cos_psi - b.v * sin_psi);
  const Lanes air_y = b.wind_y - (b.u * sin_psi + b.v * cos_psi);
  const Lanes air_u = air_x * cos_psi + air_y * sin_psi;
  const Lanes air_v = -air_x * sin_psi + air_y * cos_psi;

  const Lanes fx = hull_x + waves.x + jet_x + m.wind_coef_x * air_u * math::abs(air_u);
  const Lanes fy = hull_y + waves.y + jet_y + m.wind_coef_y * air_v * math::abs(air_v);
  const Lanes fn = hull_n + waves.n + jet_n - Real(2) * m.wind_coef_n * air_u * air_v;

  // Eq. (3) in velocities relative to the current, with the Munk moment (Fossen's C_A);
  // a constant world current rotates in the body frame: d(nu_c)/dt = (r v_c, -r u_c, 0).
  // a heavier or lighter vessel scales its rigid-body and added inertia alike
  const Lanes mass_surge = m.mass_surge * b.mass_scale, mass_sway = m.mass_sway * b.mass_scale;
  const Lanes du = (fx + mass_sway * v_rel * b.r) / mass_surge + b.r * current_v;
  const Lanes dv = (fy - mass_surge * u_rel * b.r) / mass_sway - b.r * current_u;
  const Lanes dr =
      (fn - m.munk_coefficient * b.mass_scale * u_rel * v_rel) / (m.inertia_yaw * b.mass_scale);

  // semi-implicit Euler: velocities first, then the pose with the new velocities
  const Real dt = m.dt;
  b.u += du * dt;
  b.v += dv * dt;
  b.r += dr * dt;
  b.psi = math::wrap_angle<Lanes>(b.psi + b.r * dt);
  math::sincos(b.psi, sin_psi, cos_psi);
  b.x += (b.u * cos_psi - b.v * sin_psi) * dt;
  b.y += (b.u * sin_psi + b.v * cos_psi) * dt;
  b.time += dt;
}

}  // namespace detail

bool apply_action(State& s, int w, Real push, Real turn) {
  if (!std::isfinite(push) || !std::isfinite(turn)) {
    s.world_invalid_actions[w] += 1;
    return false;
  }
  s.command_push[w] = math::clamp<Real>(push, 0, 1);
  s.command_turn[w] = math::clamp<Real>(turn, -1, 1);
  return true;
}

Real surge_resistance(const Model& m, Real u) { return -surge_damping<Real>(m, u); }

void step_dynamics(const Model& m, State& s, const Real* actions, int num_threads) {
  detail::step_lane_blocks(m, s, actions, num_threads, [](const detail::LaneBlock&) {});
}

}  // namespace usv
