#pragma once
// The Box2D benchmark pattern: warm up while sizing the repeat, then time several repeats.

#include <algorithm>
#include <chrono>
#include <vector>

namespace usv::bench {

/// Wall seconds from t0 to now.
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Repeats {
  long long steps = 0;          // steps per repeat
  std::vector<double> seconds;  // per repeat
};

/// `run(k)` advances k steps. With fixed_steps > 0 each repeat runs exactly that many after a
/// 5-step warm-up; otherwise the warm-up grows k until a run lasts 50 ms and sizes the repeats to
/// last at least min_seconds.
template <class Run>
Repeats timed_repeats(Run&& run, double min_seconds, long long fixed_steps, int repeats) {
  using Clock = std::chrono::steady_clock;
  const auto time = [&](long long steps) {
    const auto t0 = Clock::now();
    run(steps);
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  Repeats r;
  if (fixed_steps > 0) {
    run(5);
    r.steps = fixed_steps;
  } else {
    for (long long steps = 1;; steps *= 4) {
      const double seconds = time(steps);
      if (seconds >= 0.05) {
        r.steps = std::max<long long>(1, static_cast<long long>(steps * min_seconds / seconds));
        break;
      }
    }
  }
  for (int i = 0; i < repeats; ++i) r.seconds.push_back(time(r.steps));
  return r;
}

}  // namespace usv::bench
