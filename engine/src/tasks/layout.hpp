#pragma once
// Generated worlds (docs/scenario-format.md#generator-optional): at each episode a world draws its
// water and its layout from the counter-based RNG keyed by (seed, world, episode), and redraws a
// layout whose goal cannot be reached (layout_feasibility.hpp), a bounded number of times.

#include "geometry/shapes.hpp"
#include "tasks/layout_feasibility.hpp"
#include "tasks/resets.hpp"

#include "usv/generator.hpp"
#include "usv/scenario.hpp"

#include <cstdint>

namespace usv::detail {

/// A generator compiled once with the scenario it belongs to.
struct GeneratorModel {
  GeneratorSpec spec;
  WaterSpec water;                       // the scenario's, for every quantity the generator keeps
  Real noise_sigma = 0;                  // [m] the scenario's lidar noise
  double windage = 0;                    // [-] drums' drift per unit wind (DrumSpec)
  int num_fixed = 0;                     // the file's obstacles, slots [0, num_fixed)
  int capacity = 0;                      // slots per world: file's + generator's maxima
  double max_width = 0, max_height = 0;  // [m] largest arena
  double inflate = 0;                    // [m] the grid's clearance: passage_clearance
  double max_path = 0;  // [m] cruise speed x action period x step limit + goal radius
};

/// `action_period` [s] sizes the reachable path; the scenario must carry a generator.
GeneratorModel compile_generator(const ScenarioSpec& scenario, double action_period);

/// The water of one episode of a world.
struct WorldWater {
  int wave_level = -1;                          // preset 0..3, or -1: the scenario's own sea
  double wave_direction = 0;                    // [rad] mean direction the waves travel toward
  Real current_x = 0, current_y = 0;            // [m/s] world frame
  Real wind_x = 0, wind_y = 0;                  // [m/s]
  Real drum_windage_x = 0, drum_windage_y = 0;  // [m/s] windage x wind
  Real noise_sigma = 0;                         // [m] lidar noise
};
WorldWater draw_water(const GeneratorModel& g, std::uint64_t seed, std::uint32_t world,
                      std::uint32_t episode);

/// Slot arrays of one world, `capacity` entries each.
struct LayoutSlots {
  ObstacleShape* shapes;
  Real* x;
  Real* y;
  Real* yaw;
};

struct DrawnLayout {
  Real arena_width = 0, arena_height = 0;  // [m]
  int count = 0;                           // active slots, [0, count)
  int drums = 0;                           // generated drums, slots [num_fixed, num_fixed + drums)
  int attempts = 0;                        // layouts drawn; the first one accepted when 1
  EpisodeStart start{};  // start.fallback: no draw was solvable, the file's layout instead
};

/// Draws the layout, start and goal of `episode` of `world` into `slots`: up to
/// spec.attempts layouts (attempt a keyed by step a), the first whose start and goal meet the
/// episode rules and whose goal is reachable; else the file's own layout, arena and fallback
/// pair (`base`). `grid` is the caller's scratch; nothing is allocated.
DrawnLayout draw_layout(const GeneratorModel& g, const ResetContext& base, std::uint64_t seed,
                        std::uint32_t world, std::uint32_t episode, const LayoutSlots& slots,
                        FeasibilityGrid& grid);

/// The lidar's and the collision's view of a cylinder or reef of the given size (the same as
/// collision/shapes.hpp reads back from a file obstacle's FCL shape).
ObstacleShape generated_shape(ObstacleKind kind, double radius, double length, double width,
                              double height);

}  // namespace usv::detail
