// libusvpolicy's C interface (usv_policy.h): loading, queries and acting. Acting runs the
// kernel that rl's Policy::act runs (policy_kernel.hpp) on scratch the handle allocated at load.
#include "usv_policy.h"

#include "handle.hpp"

#include "usv/env_spec.hpp"
#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>

using usv::deploy::Image;

namespace {

void write_error(char* error, std::size_t size, const char* message) {
  if (error != nullptr && size > 0) std::snprintf(error, size, "%s", message);
}

usv_policy* make_handle(const unsigned char* bytes, std::size_t size, const std::string& name,
                        char* error, std::size_t error_size) {
  try {
    // owned until every buffer is allocated: a failure anywhere frees it
    auto p = std::make_unique<usv_policy>();
    p->image = usv::deploy::load_image(bytes, size, name);
    const usv::kernel::Network& net = p->image.net;
    p->scratch_a.assign(static_cast<std::size_t>(net.widest()) * usv::kernel::kBlock, 0.0f);
    p->scratch_b.assign(p->scratch_a.size(), 0.0f);
    p->raw.assign(static_cast<std::size_t>(net.action_dim) * usv::kernel::kBlock, 0.0f);
    const usv::deploy::Contract& c = p->image.contract;
    p->features.assign(static_cast<std::size_t>(c.rings) * c.sectors, 0.0f);
    if (c.targets > 0) {
      p->ships.assign(kMaxTargets, usv::colregs::Ship{});
      p->order.assign(kMaxTargets, 0);
      p->distance.assign(kMaxTargets, 0);
    }
    write_error(error, error_size, "");
    return p.release();
  } catch (const std::bad_alloc&) {
    write_error(error, error_size, (name + ": out of memory").c_str());
  } catch (const std::exception& e) {
    write_error(error, error_size, e.what());
  }
  return nullptr;
}

// The actor's outputs of `count` <= kBlock observations into p->raw. One observation at a time
// (forward_one, vectorised over outputs): bitwise forward_block's result, and measured 4.5 times
// faster per observation than forward_block here (docs/benchmarks.md#deployment).
void forward(usv_policy* p, const float* observations, int count) {
  const usv::kernel::Network& net = p->image.net;
  for (int s = 0; s < count; ++s) {
    usv::kernel::forward_one(net, observations + static_cast<std::size_t>(s) * net.obs_dim,
                             p->raw.data() + s * net.action_dim, p->scratch_a.data(),
                             p->scratch_b.data());
  }
}

// The actions of `count` <= kBlock observations, mapped to the env's (push, turn).
void act_block(usv_policy* p, const float* observations, int count, float* actions) {
  const Image& im = p->image;
  forward(p, observations, count);
  const int m = im.net.action_dim;
  for (int s = 0; s < count; ++s) {
    for (int k = 0; k < m; ++k) {
      actions[s * m + k] = im.action_scale[k] * p->raw[s * m + k] + im.action_offset[k];
    }
  }
}

}  // namespace

int usv_policy::fail(const char* message) {
  std::snprintf(error, sizeof error, "%s", message);
  return -1;
}

extern "C" {

usv_policy* usv_policy_load(const char* path, char* error, size_t error_size) {
  if (path == nullptr) {
    write_error(error, error_size, "usv_policy_load: path is NULL");
    return nullptr;
  }
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      write_error(error, error_size,
                  (std::string(path) + ": cannot open file for reading").c_str());
      return nullptr;
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    return make_handle(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), path,
                       error, error_size);
  } catch (const std::exception& e) {
    write_error(error, error_size, (std::string(path) + ": " + e.what()).c_str());
    return nullptr;
  }
}

usv_policy* usv_policy_load_memory(const void* bytes, size_t size, const char* name, char* error,
                                   size_t error_size) {
  const std::string source = name != nullptr ? name : "<memory>";
  if (bytes == nullptr && size > 0) {
    write_error(error, error_size, (source + ": bytes is NULL").c_str());
    return nullptr;
  }
  return make_handle(static_cast<const unsigned char*>(bytes), size, source, error, error_size);
}

void usv_policy_free(usv_policy* policy) { delete policy; }

const char* usv_policy_last_error(const usv_policy* p) { return p != nullptr ? p->error : ""; }
int usv_policy_obs_dim(const usv_policy* p) { return p->image.net.obs_dim; }
int usv_policy_action_dim(const usv_policy* p) { return p->image.net.action_dim; }
int64_t usv_policy_parameter_count(const usv_policy* p) { return p->image.parameters; }
const char* usv_policy_scenario(const usv_policy* p) { return p->image.scenario.c_str(); }
const char* usv_policy_observation_layout(const usv_policy* p) { return p->image.layout.c_str(); }
int usv_policy_has_observation_contract(const usv_policy* p) {
  return p->image.contract.present ? 1 : 0;
}
double usv_policy_action_period(const usv_policy* p) { return p->image.contract.action_period; }
int usv_policy_num_rings(const usv_policy* p) { return p->image.contract.rings; }
double usv_policy_ring_elevation(const usv_policy* p, int ring) {
  const usv::deploy::Contract& c = p->image.contract;
  if (ring < 0 || ring >= c.rings) return std::numeric_limits<double>::quiet_NaN();
  return c.elevation[ring];
}

int usv_policy_act(usv_policy* p, const float* observation, float* action) {
  return usv_policy_act_batch(p, observation, 1, action);
}

int usv_policy_act_batch(usv_policy* p, const float* observations, size_t count, float* actions) {
  if (p == nullptr) return -1;
  if ((observations == nullptr || actions == nullptr) && count > 0) {
    return p->fail("usv_policy_act: observations or actions is NULL");
  }
  const std::size_t d = static_cast<std::size_t>(p->image.net.obs_dim);
  const std::size_t m = static_cast<std::size_t>(p->image.net.action_dim);
  for (std::size_t first = 0; first < count; first += usv::kernel::kBlock) {
    const int n = static_cast<int>(std::min<std::size_t>(usv::kernel::kBlock, count - first));
    act_block(p, observations + first * d, n, actions + first * m);
  }
  p->error[0] = '\0';
  return 0;
}

int usv_policy_act_sampled(usv_policy* p, const float* observation, uint64_t seed, uint32_t episode,
                           uint32_t step, float* action) {
  return usv_policy_act_batch_sampled(p, observation, 1, seed, episode, step, action);
}

int usv_policy_act_batch_sampled(usv_policy* p, const float* observations, size_t count,
                                 uint64_t seed, uint32_t episode, uint32_t step, float* actions) {
  if (p == nullptr) return -1;
  if ((observations == nullptr || actions == nullptr) && count > 0) {
    return p->fail("usv_policy_act_sampled: observations or actions is NULL");
  }
  const Image& im = p->image;
  const std::size_t d = static_cast<std::size_t>(im.net.obs_dim);
  const int m = im.net.action_dim;
  static_assert(usv::kActionDim == 2);
  for (std::size_t first = 0; first < count; first += usv::kernel::kBlock) {
    const int n = static_cast<int>(std::min<std::size_t>(usv::kernel::kBlock, count - first));
    forward(p, observations + first * d, n);
    for (int s = 0; s < n; ++s) {
      // the trainer's exploration: mean + std * N(0, 1) per action (Trainer::collect,
      // rl/src/ppo/trainer_collect.cpp)
      usv::Rng rng(seed, static_cast<std::uint32_t>(first + s), episode, step,
                   usv::RngStream::kPolicy);
      float* out = actions + (first + s) * m;
      for (int k = 0; k < m; ++k) {
        const float a =
            p->raw[s * m + k] + std::exp(im.log_std[k]) * static_cast<float>(rng.normal());
        const float env = im.action_scale[k] * a + im.action_offset[k];
        out[k] = std::min(usv::kActionHigh[k], std::max(usv::kActionLow[k], env));
      }
    }
  }
  p->error[0] = '\0';
  return 0;
}

}  // extern "C"
