#pragma once
/// @file statistics.hpp
/// 95 % confidence intervals for evaluation results: Wilson's score interval for a rate (it stays
/// inside [0, 1] and is sound at 0 or n successes, unlike the normal approximation), and Student's
/// t interval for a mean.

#include <vector>

namespace usv::rl {

struct Interval {
  double low = 0, high = 0;
};

/// Wilson score interval of `count` successes in `n` trials at 95 % (Wilson 1927).
Interval wilson_interval(int count, int n);

struct MeanInterval {
  int n = 0;
  double mean = 0;
  Interval ci;  // NaN bounds when n < 2
};

/// Mean of `values` with its 95 % Student-t interval.
MeanInterval mean_interval(const std::vector<double>& values);

/// The two-sided 95 % quantile of Student's t with `dof` degrees of freedom.
double student_t_975(int dof);

}  // namespace usv::rl
