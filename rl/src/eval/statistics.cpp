// Confidence intervals (statistics.hpp).
#include "usvrl/eval/statistics.hpp"

#include <cmath>
#include <limits>

namespace usv::rl {
namespace {

constexpr double kZ = 1.959963984540054;  // the standard normal's 97.5 % quantile

}  // namespace

Interval wilson_interval(int count, int n) {
  if (n <= 0) return {std::nan(""), std::nan("")};
  const double p = static_cast<double>(count) / n, z2 = kZ * kZ;
  const double denominator = 1 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = kZ * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / denominator;
  return {std::fmax(0.0, centre - half), std::fmin(1.0, centre + half)};
}

double student_t_975(int dof) {
  // exact to three decimals for 1-30 (any table); beyond, the Cornish-Fisher expansion in 1/dof
  static constexpr double kTable[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                        2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                        2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                        2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return std::numeric_limits<double>::quiet_NaN();
  if (dof <= 30) return kTable[dof - 1];
  const double z = kZ, v = dof;
  return z + (z * z * z + z) / (4 * v) +
         (5 * std::pow(z, 5) + 16 * z * z * z + 3 * z) / (96 * v * v);
}

MeanInterval mean_interval(const std::vector<double>& values) {
  MeanInterval m;
  m.n = static_cast<int>(values.size());
  if (m.n == 0) {
    m.mean = m.ci.low = m.ci.high = std::nan("");
    return m;
  }
  double sum = 0;
  for (const double v : values) sum += v;
  m.mean = sum / m.n;
  if (m.n < 2) {
    m.ci = {std::nan(""), std::nan("")};
    return m;
  }
  double squares = 0;
  for (const double v : values) squares += (v - m.mean) * (v - m.mean);
  const double half = student_t_975(m.n - 1) * std::sqrt(squares / (m.n - 1) / m.n);
  m.ci = {m.mean - half, m.mean + half};
  return m;
}

}  // namespace usv::rl
