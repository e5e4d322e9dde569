// Nice tick values and their labels (usvplot/ticks.hpp).
#include "usvplot/ticks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace usv::plot {
namespace {

// Ticks are k * step for integer k in [first, last]; ends count when within 1e-9 steps, so a
// limit that is itself a multiple is not lost to rounding.
long long first_multiple(double lo, double step) {
  return std::llround(std::ceil(lo / step - 1e-9));
}
long long last_multiple(double hi, double step) {
  return std::llround(std::floor(hi / step + 1e-9));
}

// Decimals that print every multiple of `step` exactly (step is 1, 2 or 5 times 10^k).
int decimals_for(double step) {
  const double digits = -std::floor(std::log10(step) + 1e-9);
  return static_cast<int>(std::clamp(digits, 0.0, 12.0));
}

std::string format_fixed(double value, int decimals, const char* suffix) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f%s", decimals, std::abs(value), suffix);
  // A typographic minus (U+2212), as matplotlib: a hyphen is too short beside digits.
  return (value < 0 ? std::string("\u2212") : std::string()) + buffer;
}

}  // namespace

double nice_step(double lo, double hi, int max_ticks) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi) || max_ticks < 2) {
    throw std::invalid_argument("nice_step: needs finite lo < hi and max_ticks >= 2");
  }
  // Start one decade below the rough step so the first candidate is never too coarse.
  double decade = std::pow(10.0, std::floor(std::log10((hi - lo) / max_ticks)) - 1);
  for (;;) {
    for (const double mantissa : {1.0, 2.0, 5.0}) {
      const double step = mantissa * decade;
      if (last_multiple(hi, step) - first_multiple(lo, step) + 1 <= max_ticks) return step;
    }
    decade *= 10;
  }
}

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  const double step = nice_step(lo, hi, max_ticks);
  std::vector<double> ticks;
  for (long long k = first_multiple(lo, step); k <= last_multiple(hi, step); ++k) {
    ticks.push_back(k == 0 ? 0.0 : static_cast<double>(k) * step);
  }
  return ticks;
}

std::vector<std::string> format_ticks(const std::vector<double>& values, double step) {
  double largest = 0;
  for (const double v : values) largest = std::max(largest, std::abs(v));
  // Thousands and millions read better than six-digit step counts or 1e5 offsets.
  double scale = 1;
  const char* suffix = "";
  if (largest >= 1e6 && step >= 1e5) {
    scale = 1e6;
    suffix = "M";
  } else if (largest >= 1e4 && step >= 100) {
    scale = 1e3;
    suffix = "k";
  }
  const int decimals = decimals_for(step / scale);
  std::vector<std::string> labels;
  for (const double v : values) {
    const double scaled = v / scale;
    // "-0.0" would be printed for tiny negative rounding residues; ticks at zero are exact.
    const bool zero = std::abs(scaled) < 0.5 * std::pow(10.0, -decimals);
    if (zero) {
      // A bare "0" beside "0.5M"; "0.0" beside "0.5" (matplotlib's plain labels).
      labels.push_back(format_fixed(0.0, scale == 1 ? decimals : 0, ""));
    } else {
      labels.push_back(format_fixed(scaled, decimals, suffix));
    }
  }
  return labels;
}

}  // namespace usv::plot
