// The obstacle memory channel (obstacle_memory.hpp).
#include "sensors/obstacle_memory.hpp"

#include "usv/fast_math.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace usv::detail {
namespace {

// ceil(range / cell) cells to each side, range / cell at most kMaxMemoryReach (the reader's rule)
constexpr int kMaxSide = 2 * kMaxMemoryReach + 1;

std::int32_t cell_of(Real coordinate, Real cell) {
  return static_cast<std::int32_t>(std::floor(coordinate / cell));
}

// The slot of absolute cell index `i` along one axis.
int slot_of(std::int32_t i, int side) {
  const int s = static_cast<int>(i % side);
  return s < 0 ? s + side : s;
}

// The absolute cells that entered a window of centre `to` coming from `from` along one axis:
// [first, last], empty when first > last.
void entered(std::int32_t from, std::int32_t to, int half, std::int32_t& first,
             std::int32_t& last) {
  if (to > from) {
    first = std::max(from + half + 1, to - half), last = to + half;
  } else {
    first = to - half, last = std::min(from - half - 1, to + half);
  }
}

}  // namespace

MemoryModel compile_memory(const MemorySpec& spec, double action_period) {
  MemoryModel m;
  if (spec.sectors <= 0) return m;
  m.sectors = spec.sectors;
  m.cell = static_cast<Real>(spec.cell);
  m.range = static_cast<Real>(spec.range);
  m.half = static_cast<int>(std::ceil(spec.range / spec.cell));
  m.side = 2 * m.half + 1;
  // a stamp of the last `age` seconds, the current step's included
  m.age_steps = static_cast<int>(std::floor(spec.age / action_period + 1e-9));
  return m;
}

void memory_clear(const MemoryModel& m, MemoryView v, Real x, Real y) {
  std::fill_n(v.stamp, static_cast<std::size_t>(m.side) * m.side, std::uint16_t{0});
  v.centre[0] = cell_of(x, m.cell);
  v.centre[1] = cell_of(y, m.cell);
}

void memory_follow(const MemoryModel& m, MemoryView v, Real x, Real y) {
  const std::int32_t ci = cell_of(x, m.cell), cj = cell_of(y, m.cell);
  const std::int32_t di = ci - v.centre[0], dj = cj - v.centre[1];
  if (di == 0 && dj == 0) return;
  if (std::abs(di) >= m.side || std::abs(dj) >= m.side) {
    memory_clear(m, v, x, y);
    return;
  }
  std::int32_t first = 0, last = -1;
  if (di != 0) {
    entered(v.centre[0], ci, m.half, first, last);
    for (std::int32_t i = first; i <= last; ++i) {
      const int column = slot_of(i, m.side);
      for (int row = 0; row < m.side; ++row) v.stamp[row * m.side + column] = 0;
    }
  }
  if (dj != 0) {
    entered(v.centre[1], cj, m.half, first, last);
    for (std::int32_t j = first; j <= last; ++j) {
      std::fill_n(v.stamp + static_cast<std::size_t>(slot_of(j, m.side)) * m.side, m.side,
                  std::uint16_t{0});
    }
  }
  v.centre[0] = ci, v.centre[1] = cj;
}

void memory_insert(const MemoryModel& m, const LidarModel& lidar, const LidarScan& scan,
                   const Real* ranges, Real x, Real y, Real psi, int step, MemoryView v) {
  const Real c = std::cos(psi), s = std::sin(psi);
  const auto stamp = static_cast<std::uint16_t>(step + 1);
  for (std::size_t w = 0; w < scan.window_first.size(); ++w) {
    for (int k = 0; k < lidar.num_rings; ++k) {
      for (int b = scan.window_first[w]; b <= scan.window_last[w]; ++b) {
        const Real r = ranges[k * lidar.beams + b];
        if (!(r < lidar.max_range)) continue;
        const Real ux = c * lidar.beam_cos[b] - s * lidar.beam_sin[b];
        const Real uy = s * lidar.beam_cos[b] + c * lidar.beam_sin[b];
        const std::int32_t i = cell_of(x + r * ux, m.cell), j = cell_of(y + r * uy, m.cell);
        if (std::abs(i - v.centre[0]) > m.half || std::abs(j - v.centre[1]) > m.half) continue;
        v.stamp[slot_of(j, m.side) * m.side + slot_of(i, m.side)] = stamp;
      }
    }
  }
}

void memory_pool(const MemoryModel& m, MemoryView v, Real x, Real y, Real psi, int step,
                 Real* sectors) {
  std::fill_n(sectors, m.sectors, m.range);
  // the offset from the boat to the centre of the cells of each slot column and row
  std::array<Real, kMaxSide> dx{}, dy{};
  for (int axis = 0; axis < 2; ++axis) {
    const std::int32_t low = v.centre[axis] - m.half;
    const Real at = axis == 0 ? x : y;
    Real* out = axis == 0 ? dx.data() : dy.data();
    for (int k = 0; k < m.side; ++k) {
      const std::int32_t absolute = low + slot_of(k - low, m.side);
      out[k] = (static_cast<Real>(absolute) + Real(0.5)) * m.cell - at;
    }
  }
  const int oldest = step - m.age_steps;  // a stamp of this step or later is fresh
  const Real range_sq = m.range * m.range;
  const Real per_radian = static_cast<Real>(m.sectors) / static_cast<Real>(2 * kPi);
  const auto read = [&](int row, int column) {
    const std::uint16_t stamp = v.stamp[static_cast<std::size_t>(row) * m.side + column];
    if (stamp == 0 || stamp - 1 < oldest) return;
    const Real d_sq = dx[column] * dx[column] + dy[row] * dy[row];
    if (d_sq >= range_sq) return;
    const Real bearing = math::wrap_angle<Real>(math::atan2(dy[row], dx[column]) - psi);
    const int sector =
        std::min(m.sectors - 1, static_cast<int>((bearing + Real(kPi)) * per_radian));
    sectors[sector] = std::min(sectors[sector], std::sqrt(d_sq));
  };
  // most of the grid is open water: four empty cells are skipped with one 64-bit test
  for (int row = 0; row < m.side; ++row) {
    const std::uint16_t* stamps = v.stamp + static_cast<std::size_t>(row) * m.side;
    int column = 0;
    for (; column + 4 <= m.side; column += 4) {
      std::uint64_t four = 0;
      std::memcpy(&four, stamps + column, sizeof four);
      if (four == 0) continue;
      for (int c = column; c < column + 4; ++c) read(row, c);
    }
    for (; column < m.side; ++column) read(row, column);
  }
}

}  // namespace usv::detail
