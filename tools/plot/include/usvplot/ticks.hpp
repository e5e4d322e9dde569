#pragma once
/// @file ticks.hpp
/// Tick values a reader can add up: multiples of 1, 2 or 5 times a power of ten.

#include <string>
#include <vector>

namespace usv::plot {

/// The smallest step of the form {1, 2, 5} x 10^k that puts at most `max_ticks` multiples of
/// itself in [lo, hi] (at least 2 of them when max_ticks >= 6: the next finer step would not
/// fit). Requires lo < hi (both finite) and max_ticks >= 2.
double nice_step(double lo, double hi, int max_ticks);

/// The multiples of nice_step(lo, hi, max_ticks) inside [lo, hi], in increasing order. Values
/// within 1e-9 steps of zero are exactly zero (no "-0" labels).
std::vector<double> nice_ticks(double lo, double hi, int max_ticks);

/// Labels for evenly spaced ticks `values` (step `step`): as many decimals as the step needs, and
/// a k or M suffix for large values ("50k", "1.5M"), as reward curves over environment steps
/// are usually labelled.
std::vector<std::string> format_ticks(const std::vector<double>& values, double step);

}  // namespace usv::plot
