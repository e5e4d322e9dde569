#pragma once
/// @file color.hpp
/// Colours of the plots: matplotlib's "tab10" cycle for series and the viridis map for heat maps,
/// so pictures read like the ones reviewers are used to.

#include <cstddef>

namespace usv::plot {

/// An sRGB colour with opacity, each component in [0, 1].
struct Color {
  double r = 0, g = 0, b = 0, a = 1;
};

/// The `index`-th colour of the series cycle (tab10, repeating after 10).
Color cycle_color(std::size_t index);

/// The viridis colour at `t` in [0, 1] (clamped).
Color viridis(double t);

/// `color` with opacity `alpha`.
inline Color with_alpha(Color color, double alpha) {
  color.a = alpha;
  return color;
}

}  // namespace usv::plot
