// The switching hybrid's rule (usvrl/nav/switching.hpp).
#include "usvrl/nav/switching.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl::nav {

double nearest_return(const float* features, int rings, int sectors, const float* ring_reach) {
  double nearest = INFINITY;
  for (int ring = 0; ring < rings; ++ring) {
    // a millimetre short of the reach: the pooled water return equals it up to rounding
    const double water = ring_reach[ring] - 1e-3;
    for (int s = 0; s < sectors; ++s) {
      const double range = features[ring * sectors + s];
      if (range < water) nearest = std::min(nearest, range);
    }
  }
  return nearest;
}

}  // namespace usv::rl::nav
