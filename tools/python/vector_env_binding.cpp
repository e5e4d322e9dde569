// usv.VectorEnv for Python: Gymnasium's vector-env interface (docs/python.md#vectorenv).
#include "vector_env.hpp"

#include <pybind11/stl.h>

namespace usv::python {

void bind_vector_env(py::module_& m) {
  py::class_<VectorEnv>(
      m, "VectorEnv",
      "num_worlds worlds of one scenario stepped in lockstep by the C++ engine, with Gymnasium's "
      "vector-env semantics and same-step autoreset. Returned arrays are read-only views of the "
      "engine's buffers: the same objects every step, rewritten in place by the next step or "
      "reset (copy what you keep). docs/python.md")
      .def(py::init<const std::string&, int, std::uint64_t, int, const std::vector<std::string>&>(),
           py::arg("scenario"), py::arg("num_worlds"), py::arg("seed") = 0, py::arg("threads") = 1,
           py::kw_only(), py::arg("set") = std::vector<std::string>{},
           "scenario: a name (phase1, phase2, test) or a path; set: overrides, one TOML line "
           "each ('lidar.rings_deg = [1]'); InputError names file, line and key")
      .def(
          "reset",
          [](VectorEnv& e, std::optional<std::uint64_t> seed, const py::object& options) {
            if (!options.is_none()) {
              throw py::value_error(
                  "usv.VectorEnv.reset: options are not supported; pass scenario overrides as "
                  "set=[...] to the constructor");
            }
            return e.reset(seed);
          },
          py::kw_only(), py::arg("seed") = py::none(), py::arg("options") = py::none(),
          "-> (obs, info): every world begins a new episode; a seed first rebuilds the engine "
          "with that seed (new arrays), so reset(seed=s) is reproducible")
      .def("step", &VectorEnv::step, py::arg("actions"),
           "actions (num_worlds, 2) of (push in [0, 1], turn in [-1, 1]), clipped; a world whose "
           "action holds NaN/inf keeps its last command. -> (obs, reward, terminated, truncated, "
           "info) with info['final_obs'], info['episode'] valid where info['_final_obs']")
      .def("close", &VectorEnv::close)
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](VectorEnv& e, const py::args&) { e.close(); })
      .def_property_readonly("num_envs", &VectorEnv::num_worlds)
      .def_property_readonly("num_worlds", &VectorEnv::num_worlds)
      .def_property_readonly("threads", &VectorEnv::threads)
      .def_property_readonly("seed", &VectorEnv::seed, "seed of the current engine")
      .def_property_readonly("scenario_path", &VectorEnv::scenario_path)
      .def_property_readonly("env_spec", &VectorEnv::spec, py::return_value_policy::copy,
                             "the EnvSpec: observation fields, names and scales, action bounds")
      .def_property_readonly("obs_dim", [](const VectorEnv& e) { return e.spec().obs_dim; })
      .def_property_readonly("single_observation_space",
                             [](const VectorEnv& e) { return observation_box(e.spec(), 0); })
      .def_property_readonly("single_action_space", [](const VectorEnv&) { return action_box(0); })
      .def_property_readonly(
          "observation_space",
          [](const VectorEnv& e) { return observation_box(e.spec(), e.num_worlds()); })
      .def_property_readonly("action_space",
                             [](const VectorEnv& e) { return action_box(e.num_worlds()); })
      .def_property_readonly("final_obs", &VectorEnv::final_obs,
                             "the view info['final_obs'] also holds")
      .def_property_readonly("invalid_actions", &VectorEnv::invalid_actions,
                             "[num_worlds] uint32: actions refused per world (NaN or infinite)")
      .def("state_hash", &VectorEnv::state_hash,
           "FNV-1a hash of the whole dynamics state (usv::hash_state), to compare with C++")
      .def("_cpp_step_loop", &VectorEnv::step_loop, py::arg("action_sets"), py::arg("steps"),
           "benchmark: steps from C++ through action_sets (k, num_worlds, 2) in turn, no Python "
           "per step -> (seconds, episodes)")
      .def_property_readonly_static(
          "metadata",
          [](const py::object&) { return py::dict(py::arg("autoreset_mode") = "same-step"); })
      .def("__repr__", [](const VectorEnv& e) {
        return "usv.VectorEnv(" + e.scenario_path() +
               ", num_worlds=" + std::to_string(e.num_worlds()) +
               ", seed=" + std::to_string(e.seed()) + ", threads=" + std::to_string(e.threads()) +
               ")";
      });
  py::tuple terms(static_cast<py::ssize_t>(kNumRewardTerms));
  for (int k = 0; k < kNumRewardTerms; ++k) terms[k] = kRewardTermNames[k];
  m.attr("REWARD_TERMS") = terms;
  m.attr("EPISODE_DTYPE") = episode_dtype();
}

}  // namespace usv::python
