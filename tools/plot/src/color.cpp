// The colour cycle and the viridis map (usvplot/color.hpp).
#include "usvplot/color.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace usv::plot {
namespace {

Color hex(std::uint32_t rgb) {
  return Color{((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0,
               1.0};
}

// matplotlib's tab10, its default property cycle.
constexpr std::array<std::uint32_t, 10> kTab10 = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd,
                                                  0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};

// viridis at t = 0, 0.1, ..., 1; linear interpolation between these stops is within a few
// levels of the 256-entry table, and keeps the map perceptually ordered.
constexpr std::array<std::uint32_t, 11> kViridis = {0x440154, 0x482475, 0x414487, 0x355f8d,
                                                    0x2a788e, 0x21918c, 0x22a884, 0x44bf70,
                                                    0x7ad151, 0xbddf26, 0xfde725};

}  // namespace

Color cycle_color(std::size_t index) { return hex(kTab10[index % kTab10.size()]); }

Color viridis(double t) {
  if (!(t > 0)) t = 0;  // also NaN
  t = std::min(t, 1.0);
  const double position = t * (kViridis.size() - 1);
  const std::size_t i =
      std::min<std::size_t>(static_cast<std::size_t>(position), kViridis.size() - 2);
  const double f = position - static_cast<double>(i);
  const Color a = hex(kViridis[i]);
  const Color b = hex(kViridis[i + 1]);
  return Color{a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), 1.0};
}

}  // namespace usv::plot
