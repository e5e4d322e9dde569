#pragma once
// One world's generated layouts outside any env, for the layout generator's tests: its slots,
// reset rules and feasibility grid, drawn at seed 11.

#include "tasks/layout.hpp"

#include "usv/usv.hpp"

#include <cstdint>
#include <vector>

namespace usv::test {

struct Drawer {
  explicit Drawer(const ScenarioSpec& s)
      : generator(detail::compile_generator(s, 0.1)), rules(detail::compile_reset_rules(s)) {
    shapes.resize(generator.capacity);
    x.resize(generator.capacity), y.resize(generator.capacity), yaw.resize(generator.capacity);
    grid.reserve(generator.max_width, generator.max_height);
  }
  detail::DrawnLayout draw(std::uint32_t world, std::uint32_t episode) {
    const detail::ResetContext base{rules, nullptr, nullptr, nullptr, nullptr, 0, {}};
    return detail::draw_layout(generator, base, 11, world, episode,
                               {shapes.data(), x.data(), y.data(), yaw.data()}, grid);
  }
  detail::ObstacleView view(int count) const {
    return {shapes.data(), x.data(), y.data(), yaw.data(), count};
  }
  detail::GeneratorModel generator;
  detail::ResetRules rules;
  std::vector<detail::ObstacleShape> shapes;
  std::vector<Real> x, y, yaw;
  detail::FeasibilityGrid grid;
};

}  // namespace usv::test
