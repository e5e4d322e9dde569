// Fuzz harness: libusvpolicy's own loading (docs/deployment.md), usv_policy_load_memory, the C
// entry to the reader that runs on the boat (rl/deploy/src/policy_image.cpp), as given and
// resealed (fuzz_input.hpp). A refusal is NULL with a message naming the file; an accepted
// policy then answers every query, acts (single, batch and sampled, each as usv_policy.h
// promises) and, with a contract, observes a small point cloud and targets.
#include "fuzz_input.hpp"
#include "fuzz_policy.hpp"
#include "usv_policy.h"
#include "usvrl/policy/policy_file.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

// Seeds, written by the learner's writer (save_policy): a policy without a contract, with a lidar
// contract and with a target channel (version 3).
void write_seeds(const std::string& dir) {
  usv::rl::Policy p = usv::fuzz::small_policy(10);
  usv::rl::save_policy(p, dir + "/no-contract.usvpol");
  // version 2: a lidar contract, two rings of 3 sectors over a 180-degree fan of 6 beams
  usv::rl::ObservationContract& c = p.contract;
  c.present = true;
  c.ring_elevations = {0.0174, -0.122};
  c.sectors = 3;
  c.beams = 6;
  c.fan = 3.14159265358979;
  c.beam_spacing = c.fan / 6;
  c.max_range = 10;
  c.mount_height = 0.35;
  c.action_period = 0.1;
  c.ring_reach = {10.0f, 2.85f};
  usv::rl::save_policy(p, dir + "/lidar.usvpol");
  // version 3: one target after the lidar
  p.spec.sizes = {17, 3, 2};
  p.layers[0].weight.setConstant(3, 17, 0.25f);
  p.normalizer.mean.setConstant(17, 0.5f);
  p.normalizer.inv_std.setConstant(17, 2.0f);
  c.target_count = 1;
  c.target_range = 50;
  c.target_tcpa_horizon = 60;
  c.target_scale = usv::TargetScale{0.02f, 0.5f, 1.0f / 60};
  usv::rl::save_policy(p, dir + "/targets.usvpol");
}

bool same_bits(const std::vector<float>& a, const float* b, std::size_t n) {
  return std::memcmp(a.data(), b, n * sizeof(float)) == 0;
}

// Everything the boat does with an accepted file, each answer checked against usv_policy.h.
void use(usv_policy* p) {
  const int obs_dim = usv_policy_obs_dim(p), action_dim = usv_policy_action_dim(p);
  if (obs_dim < 1 || action_dim != 2 || usv_policy_parameter_count(p) < 1) std::abort();
  static_cast<void>(usv_policy_scenario(p));
  static_cast<void>(usv_policy_observation_layout(p));
  const std::size_t d = static_cast<std::size_t>(obs_dim);
  // single actions on a zero observation are finite; a batch across a block boundary (17
  // observations) gives each observation's single action bitwise
  constexpr std::size_t kCount = 17;
  std::vector<float> observations(kCount * d);
  for (std::size_t i = 0; i < observations.size(); ++i) {
    observations[i] = 0.125f * static_cast<float>(i % 7) - 0.25f;
  }
  std::fill_n(observations.begin(), d, 0.0f);
  std::vector<float> batch(kCount * 2), one(2);
  if (usv_policy_act_batch(p, observations.data(), kCount, batch.data()) != 0) std::abort();
  for (std::size_t s = 0; s < kCount; ++s) {
    if (usv_policy_act(p, observations.data() + s * d, one.data()) != 0) std::abort();
    if (!same_bits(one, batch.data() + 2 * s, 2)) std::abort();
  }
  if (!std::isfinite(batch[0]) || !std::isfinite(batch[1])) std::abort();
  // sampled actions lie within the env's bounds, push [0, 1] and turn [-1, 1]
  if (usv_policy_act_batch_sampled(p, observations.data(), kCount, 7, 1, 2, batch.data()) != 0) {
    std::abort();
  }
  for (std::size_t s = 0; s < kCount; ++s) {
    if (!(batch[2 * s] >= 0 && batch[2 * s] <= 1 && std::fabs(batch[2 * s + 1]) <= 1)) std::abort();
  }
  // observing: a version-1 file refuses with a reason; otherwise a few points of each ring,
  // found by their own elevation and by ring number, and three vessels when there is a channel
  const int rings = usv_policy_num_rings(p);
  if (!std::isnan(usv_policy_ring_elevation(p, rings))) std::abort();
  usv_policy_navigation nav{10, 20, 0.3, 1.5, 0.05, 40, 60};
  std::vector<float> observation(d);
  if (usv_policy_has_observation_contract(p) == 0) {
    usv_policy_point_cloud none{nullptr, 0, 12, 0, -1, nullptr, 0};
    if (usv_policy_observe(p, &none, &nav, observation.data()) != -1) std::abort();
    if (usv_policy_last_error(p)[0] == '\0') std::abort();
    return;
  }
  if (!(usv_policy_action_period(p) > 0) || rings < 1) std::abort();
  struct Point {
    float x, y, z;
    std::uint16_t ring, pad;
  };
  std::vector<Point> points;
  std::vector<float> elevations;
  for (int k = 0; k < rings; ++k) {
    const double e = usv_policy_ring_elevation(p, k);
    elevations.push_back(static_cast<float>(e));
    for (const double azimuth : {-2.5, -0.6, 0.0, 0.4, 1.2, 3.0}) {
      for (const double rho : {0.5, 2.0, 7.0, 40.0}) {
        points.push_back(Point{static_cast<float>(rho * std::cos(azimuth)),
                               static_cast<float>(rho * std::sin(azimuth)),
                               static_cast<float>(rho * std::tan(e)), static_cast<std::uint16_t>(k),
                               0});
      }
    }
  }
  for (const std::ptrdiff_t ring_offset : {std::ptrdiff_t{-1}, std::ptrdiff_t{12}}) {
    const usv_policy_point_cloud cloud{points.data(),
                                       points.size(),
                                       sizeof(Point),
                                       0,
                                       ring_offset,
                                       elevations.data(),
                                       static_cast<std::uint32_t>(elevations.size())};
    if (usv_policy_observe(p, &cloud, &nav, observation.data()) != 0) std::abort();
  }
  if (usv_policy_num_targets(p) > 0 && usv_policy_target_range(p) > 0) {
    const usv_policy_target targets[3] = {{30, 25, 1, 0}, {12, 18, -0.5, 0.5}, {500, 0, 0, 0}};
    if (usv_policy_observe_targets(p, &nav, 1.4, 0.4, targets, 3, observation.data()) != 0) {
      std::abort();
    }
  }
  if (usv_policy_act(p, observation.data(), one.data()) != 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool seeds_written = [] {
    const std::string dir = usv::fuzz::seed_folder();
    if (!dir.empty()) write_seeds(dir);
    return !dir.empty();
  }();
  static_cast<void>(seeds_written);
  const std::string text = usv::fuzz::bytes(data, size);
  for (const std::string& variant : {text, usv::fuzz::resealed(text)}) {
    char error[512];
    usv_policy* p =
        usv_policy_load_memory(variant.data(), variant.size(), "fuzz.usvpol", error, sizeof error);
    if (p == nullptr) {
      // the C library's refusal: NULL and a message naming the file and the field
      if (std::strncmp(error, "fuzz.usvpol: ", 13) != 0) std::abort();
      continue;
    }
    if (error[0] != '\0') std::abort();
    use(p);
    usv_policy_free(p);
  }
  return 0;
}
