#pragma once
// The obstacle memory channel (docs/environment.md#obstacle-memory): a boat's lidar returns kept
// in the world frame on a grid that follows the boat, each cell stamped with the step it last
// returned at, read every step as the nearest fresh return per body-frame sector over the full
// circle, behind the boat too. It lives outside the network, so any actor can read it and a
// deployed boat can keep it from its own scans and odometry.

#include "sensors/lidar.hpp"

#include "usv/scenario.hpp"
#include "usv/state.hpp"

#include <cstdint>

namespace usv::detail {

/// Compiled memory: the grid of `side` x `side` cells of `cell` [m] centred on the boat's cell
/// (`half` cells to each side), addressed modulo `side` so that following the boat only clears
/// the rows and columns it leaves behind.
struct MemoryModel {
  int sectors = 0;    // [-] over 360 deg, sector 0 at the stern, counter-clockwise (to port)
  int half = 0;       // [-] cells from the centre cell to the grid's edge
  int side = 0;       // [-] 2 half + 1
  int age_steps = 0;  // [-] a stamp this many steps old is still read; 0: this step's only
  Real cell = 0;      // [m]
  Real range = 0;     // [m] read as "nothing remembered" and farther returns are not read
};

/// The grid of memory `spec` for actions `action_period` [s] apart; sectors 0 for none.
MemoryModel compile_memory(const MemorySpec& spec, double action_period);

/// One world's memory: `side` x `side` stamps (row-major, row = y cell modulo side), 0 for a
/// cell that never returned, else 1 + the episode step it last returned at; the grid's centre
/// cell in absolute cell indices.
struct MemoryView {
  std::uint16_t* stamp;  // (side x side)
  std::int32_t* centre;  // (2) [-] absolute cell of the boat when last followed: i, j
};

/// Forgets everything and centres the grid on (x, y) [m]: a new episode.
void memory_clear(const MemoryModel& m, MemoryView v, Real x, Real y);

/// Re-centres the grid on the boat at (x, y) [m], clearing the cells that now stand for water
/// that has come into the grid's reach.
void memory_follow(const MemoryModel& m, MemoryView v, Real x, Real y);

/// Stamps `step` on the cells of every return of `ranges` (the scan's ranges or noisy, [rings x
/// beams] [m]) from a lidar at (x, y) with heading psi, reading only the scan's windows.
void memory_insert(const MemoryModel& m, const LidarModel& lidar, const LidarScan& scan,
                   const Real* ranges, Real x, Real y, Real psi, int step, MemoryView v);

/// The nearest remembered return [m] of each sector, at most `range`, from a boat at (x, y)
/// with heading psi at `step`: cells stamped within the last age_steps steps, measured to their
/// centres.
void memory_pool(const MemoryModel& m, MemoryView v, Real x, Real y, Real psi, int step,
                 Real* sectors);

}  // namespace usv::detail
