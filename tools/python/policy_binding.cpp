// usv.Policy: a policy file's actor (docs/policy-format.md) acting on NumPy observations.
#include "arrays.hpp"
#include "bindings.hpp"
#include "usvrl/policy/policy_file.hpp"

#include "usv/error.hpp"
#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <pybind11/stl.h>

namespace usv::python {

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

class PyPolicy {
 public:
  PyPolicy(const std::string& path, const std::optional<std::string>& scenario, int threads,
           std::uint64_t seed)
      : policy_(rl::load_policy(path)), threads_(threads), seed_(seed) {
    if (threads < 1) throw py::value_error("usv.Policy: threads must be at least 1");
    // the spec of the env it acts in: the given scenario's, or the one it was trained on
    const std::string name = scenario.value_or(policy_.scenario);
    try {
      ScenarioSpec sensed = load_scenario(name, {});
      rl::adopt_policy_lidar(policy_, sensed);  // the env it acts in has the policy's lidar
      spec_ = describe(sensed);
    } catch (const InputError&) {
      if (scenario) throw;  // a scenario the caller named must load; the recorded one may not
    }
    if (spec_ && spec_->obs_dim != policy_.obs_dim()) {
      throw InputError(path + ": the policy observes " + std::to_string(policy_.obs_dim()) +
                       " values, scenario " + name + " " + std::to_string(spec_->obs_dim));
    }
  }

  /// Deterministic: Policy::act, bitwise `usv eval`'s action. Sampled: the Gaussian's
  /// a + exp(log_std) * N(0, 1), the noise keyed by (seed, row, 0, call, kPolicy) as the trainer
  /// keys its exploration, mapped like act() and clipped to the action bounds.
  py::array act(const py::object& observations, bool deterministic,
                std::optional<std::uint64_t> seed, const py::object& out) {
    const FloatArray obs = FloatArray::ensure(observations);
    const int d = policy_.obs_dim(), m = policy_.action_dim();
    if (!obs || obs.ndim() < 1 || obs.ndim() > 2 || obs.shape(obs.ndim() - 1) != d) {
      throw py::value_error("usv.Policy.act: observations must have shape (n, " +
                            std::to_string(d) + ") or (" + std::to_string(d) + ",)" +
                            (obs ? ", got " + shape_string(obs) : std::string()));
    }
    const int n = obs.ndim() == 2 ? static_cast<int>(obs.shape(0)) : 1;
    std::vector<py::ssize_t> shape = {n, m};
    if (obs.ndim() == 1) shape = {m};
    py::array_t<float> actions;
    if (out.is_none()) {
      actions = py::array_t<float>(shape);
    } else {
      actions = py::array_t<float>::ensure(out);
      if (!actions || !out.is(actions) || !(actions.flags() & py::array::c_style) ||
          !actions.writeable() || actions.size() != static_cast<py::ssize_t>(n) * m) {
        throw py::value_error(
            "usv.Policy.act: out must be a writable C-contiguous float32 "
            "array of " +
            std::to_string(n * m) + " values");
      }
    }
    if (seed) seed_ = *seed, calls_ = 0;
    // the noise key is taken while the GIL is held, so threads sharing a policy draw apart
    const std::uint64_t seed_now = seed_;
    const std::uint32_t call = deterministic ? calls_ : calls_++;
    float* a = actions.mutable_data();
    {
      py::gil_scoped_release release;
      if (deterministic) {
        policy_.act(obs.data(), n, a, threads_);
      } else {
        sample(obs.data(), n, seed_now, call, a);
      }
    }
    return actions;
  }

  const rl::Policy& policy() const { return policy_; }
  const std::optional<EnvSpec>& spec() const { return spec_; }

 private:
  void sample(const float* obs, int n, std::uint64_t seed, std::uint32_t call, float* a) const {
    policy_.mean_action(obs, n, a, threads_);
    const int m = policy_.action_dim();
    for (int s = 0; s < n; ++s) {
      Rng rng(seed, static_cast<std::uint32_t>(s), 0, call, RngStream::kPolicy);
      for (int k = 0; k < m; ++k) {
        float& v = a[static_cast<std::size_t>(s) * m + k];
        v += std::exp(policy_.log_std[k]) * static_cast<float>(rng.normal());
        v = policy_.action_scale[k] * v + policy_.action_offset[k];
        if (m == kActionDim) v = std::clamp(v, kActionLow[k], kActionHigh[k]);
      }
    }
  }

  rl::Policy policy_;
  std::optional<EnvSpec> spec_;
  int threads_ = 1;
  std::uint64_t seed_ = 0;
  std::uint32_t calls_ = 0;  // sampled calls since the seed was set: the noise's step key
};

py::array_t<float> to_array(const Eigen::VectorXf& v) {
  return py::array_t<float>(v.size(), v.data());
}

}  // namespace

void bind_policy(py::module_& m) {
  py::class_<PyPolicy>(m, "Policy",
                       "A policy file (.usvpol or .json, docs/policy-format.md): the trained "
                       "actor with its normaliser and action mapping")
      .def(py::init<const std::string&, const std::optional<std::string>&, int, std::uint64_t>(),
           py::arg("path"), py::kw_only(), py::arg("scenario") = py::none(), py::arg("threads") = 1,
           py::arg("seed") = 0,
           "scenario: the env it will act in (default: the one it was trained on), whose "
           "EnvSpec is env_spec; InputError for a bad file or another observation size")
      .def("act", &PyPolicy::act, py::arg("obs"), py::arg("deterministic") = true, py::kw_only(),
           py::arg("seed") = py::none(), py::arg("out") = py::none(),
           "obs (n, obs_dim) or (obs_dim,) as the env writes them -> env actions (push, turn). "
           "Deterministic: the Gaussian's mean, bitwise `usv eval`'s. Sampled: mean + "
           "exp(log_std) N(0, 1); seed restarts the noise sequence. out: a float32 array to "
           "write into instead of a new one")
      .def_property_readonly("obs_dim", [](const PyPolicy& p) { return p.policy().obs_dim(); })
      .def_property_readonly("action_dim",
                             [](const PyPolicy& p) { return p.policy().action_dim(); })
      .def_property_readonly("sizes", [](const PyPolicy& p) { return p.policy().spec.sizes; })
      .def_property_readonly("parameter_count",
                             [](const PyPolicy& p) { return p.policy().parameter_count(); })
      .def_property_readonly("scenario", [](const PyPolicy& p) { return p.policy().scenario; })
      .def_property_readonly(
          "lidar_overrides", [](const PyPolicy& p) { return rl::lidar_overrides(p.policy()); },
          "the policy's lidar as scenario overrides: VectorEnv(scenario, set=...) builds the "
          "env it senses (empty for a file without a contract)")
      .def_property_readonly("observation_layout",
                             [](const PyPolicy& p) { return p.policy().observation_layout; })
      .def_property_readonly("log_std",
                             [](const PyPolicy& p) { return to_array(p.policy().log_std); })
      .def_property_readonly("action_scale",
                             [](const PyPolicy& p) { return to_array(p.policy().action_scale); })
      .def_property_readonly("action_offset",
                             [](const PyPolicy& p) { return to_array(p.policy().action_offset); })
      .def_property_readonly("env_spec", &PyPolicy::spec,
                             "EnvSpec of its scenario, or None if that does not load");
}

}  // namespace usv::python
