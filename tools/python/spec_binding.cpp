// The env spec (usv/env_spec.hpp) and the spaces it implies, for Python.
#include "arrays.hpp"
#include "bindings.hpp"

#include <cmath>
#include <limits>
#include <pybind11/stl.h>

namespace usv::python {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

py::array_t<float> batched(const std::vector<float>& row, int batch) {
  const auto d = static_cast<py::ssize_t>(row.size());
  py::array_t<float> a =
      batch > 0 ? py::array_t<float>({static_cast<py::ssize_t>(batch), d}) : py::array_t<float>(d);
  float* out = a.mutable_data();
  for (int b = 0; b < std::max(batch, 1); ++b) {
    std::copy(row.begin(), row.end(), out + static_cast<std::size_t>(b) * row.size());
  }
  return a;
}

Box make_box(const std::vector<float>& low, const std::vector<float>& high, int batch) {
  Box box;
  box.low = batched(low, batch);
  box.high = batched(high, batch);
  box.shape = batch > 0 ? py::make_tuple(batch, low.size()) : py::make_tuple(low.size());
  box.dtype = py::dtype::of<float>();
  return box;
}

bool box_contains(const Box& box, const py::array& x) {
  const py::array_t<float, py::array::c_style | py::array::forcecast> v(x);
  if (v.ndim() != static_cast<py::ssize_t>(py::len(box.shape))) return false;
  for (py::ssize_t k = 0; k < v.ndim(); ++k) {
    if (v.shape(k) != box.shape[k].cast<py::ssize_t>()) return false;
  }
  const float* lo = static_cast<const float*>(box.low.data());
  const float* hi = static_cast<const float*>(box.high.data());
  for (py::ssize_t i = 0; i < v.size(); ++i) {
    if (!(v.data()[i] >= lo[i] && v.data()[i] <= hi[i])) return false;
  }
  return true;
}

// One name per observation index: "goal_distance", ..., "lidar_ring0[0]", ...
std::vector<std::string> observation_names(const EnvSpec& spec) {
  std::vector<std::string> names;
  for (const ObservationField& f : spec.observation) {
    for (int k = 0; k < f.count; ++k) {
      names.push_back(f.count == 1 ? f.name : f.name + "[" + std::to_string(k) + "]");
    }
  }
  return names;
}

std::vector<float> to_vector(const float* values, int n) { return {values, values + n}; }

}  // namespace

Box observation_box(const EnvSpec& spec, int batch) {
  std::vector<float> low(spec.obs_dim, -kInf), high(spec.obs_dim, kInf);
  low[kObsGoalDistance] = 0;
  low[kObsGoalBearing] = static_cast<float>(-kPi) * spec.scale.goal_bearing;
  high[kObsGoalBearing] = static_cast<float>(kPi) * spec.scale.goal_bearing;
  const float range = static_cast<float>(spec.max_range) * spec.scale.range;
  for (int i = kObsLidar; i < spec.obs_dim; ++i) low[i] = 0, high[i] = range;
  return make_box(low, high, batch);
}

Box action_box(int batch) {
  return make_box(to_vector(kActionLow, kActionDim), to_vector(kActionHigh, kActionDim), batch);
}

ScenarioSpec load_scenario(const std::string& name_or_path, const std::vector<std::string>& set) {
  return load_scenario_file(resolve_scenario_path(name_or_path), set);
}

namespace {

void bind_box(py::module_& m) {
  py::class_<Box>(m, "Box",
                  "A box space as plain attributes: shape, dtype (float32), low and high (arrays "
                  "of that shape). Gymnasium's Box(low, high, dtype=float32) holds the same.")
      .def_readonly("shape", &Box::shape)
      .def_readonly("dtype", &Box::dtype)
      .def_readonly("low", &Box::low)
      .def_readonly("high", &Box::high)
      .def("contains", &box_contains, py::arg("x"), "x has this shape and lies within the bounds")
      .def("__repr__", [](const Box& b) {
        return "usv.Box(shape=" + py::repr(b.shape).cast<std::string>() + ", dtype=float32)";
      });
}

void bind_observation_field(py::module_& m) {
  py::class_<ObservationField>(m, "ObservationField",
                               "One named block of the observation: observed = physical * scale")
      .def_readonly("name", &ObservationField::name)
      .def_readonly("unit", &ObservationField::unit, "unit of the physical value")
      .def_readonly("offset", &ObservationField::offset, "first index in the observation")
      .def_readonly("count", &ObservationField::count)
      .def_readonly("scale", &ObservationField::scale, "[1/unit]")
      .def("__repr__", [](const ObservationField& f) {
        return "usv.ObservationField(" + f.name + ", [" + std::to_string(f.offset) + ":" +
               std::to_string(f.offset + f.count) + "], " + f.unit + ")";
      });
}

void bind_env_spec(py::module_& m) {
  py::class_<EnvSpec>(m, "EnvSpec",
                      "The env's contract (engine/include/usv/env_spec.hpp, "
                      "docs/environment.md#observation)")
      .def_readonly("obs_dim", &EnvSpec::obs_dim)
      .def_readonly("action_dim", &EnvSpec::action_dim)
      .def_readonly("num_rings", &EnvSpec::num_rings)
      .def_readonly("sectors", &EnvSpec::sectors)
      .def_readonly("observation", &EnvSpec::observation, "the ObservationFields, in order")
      .def_property_readonly("observation_names", &observation_names,
                             "one name per observation index")
      .def_property_readonly(
          "observation_scale",
          [](const EnvSpec& e) {
            std::vector<float> s;
            for (const ObservationField& f : e.observation) {
              s.insert(s.end(), f.count, f.scale);
            }
            return py::array_t<float>(py::cast(s));
          },
          "per index: observed = physical * scale")
      .def_readonly("action_period", &EnvSpec::action_period, "[s] one action per period")
      .def_readonly("top_speed", &EnvSpec::top_speed, "[m/s] at full push in calm water")
      .def_readonly("max_range", &EnvSpec::max_range, "[m] lidar range of no return")
      .def_readonly("ring_reach", &EnvSpec::ring_reach, "[m] per ring: where beams meet water")
      .def_readonly("observation_layout", &EnvSpec::observation_layout)
      .def_property_readonly("action_low", [](const EnvSpec&) { return action_box(0).low; })
      .def_property_readonly("action_high", [](const EnvSpec&) { return action_box(0).high; })
      .def_property_readonly(
          "policy_action_scale",
          [](const EnvSpec&) { return to_vector(kPolicyActionScale, kActionDim); },
          "env action = scale * a + offset for a policy output a in [-1, 1]")
      .def_property_readonly("policy_action_offset", [](const EnvSpec&) {
        return to_vector(kPolicyActionOffset, kActionDim);
      });
}

// describe, policy_to_env_action and OUTCOMES
void bind_functions(py::module_& m) {
  m.def(
      "describe",
      [](const std::string& scenario, const std::vector<std::string>& set) {
        return describe(load_scenario(scenario, set));
      },
      py::arg("scenario"), py::arg("set") = std::vector<std::string>{},
      "The EnvSpec of a scenario (name or path) with overrides, without building an env");
  m.def(
      "policy_to_env_action",
      [](const py::array_t<float, py::array::c_style | py::array::forcecast>& a) {
        if (a.ndim() < 1 || a.shape(a.ndim() - 1) != kActionDim) {
          throw py::value_error("policy_to_env_action: expected shape (..., 2), got " +
                                shape_string(a));
        }
        py::array_t<float> out(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()));
        for (py::ssize_t i = 0; i < a.size(); i += kActionDim) {
          policy_to_env_action(a.data() + i, out.mutable_data() + i);
        }
        return out;
      },
      py::arg("a"),
      "(push, turn) = ((a0 + 1) / 2, a1) for policy outputs a in [-1, 1], float32, last axis 2 "
      "(usv/env_spec.hpp)");
  m.attr("OUTCOMES") = py::make_tuple("none", "success", "collision", "lost", "diverged");
}

}  // namespace

// In this order: describe's EnvSpec is bound before its signature names it.
void bind_spec(py::module_& m) {
  bind_box(m);
  bind_observation_field(m);
  bind_env_spec(m);
  bind_functions(m);
}

}  // namespace usv::python
