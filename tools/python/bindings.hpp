#pragma once
// The parts of the `usv` module (docs/python.md), each bound by its own file.

#include "usv/env_spec.hpp"
#include "usv/scenario.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

namespace usv::python {

namespace py = pybind11;

/// Gymnasium's Box as plain attributes (Gymnasium is not a Debian package): shape, dtype and
/// the bounds low/high, float32 arrays of that shape.
struct Box {
  py::tuple shape;
  py::dtype dtype;
  py::array low, high;
};

/// The observation box of `spec`, one observation (batch 0) or `batch` stacked: the bounds the
/// spec implies (goal bearing within +-pi, ranges within max_range, distance >= 0, both scaled),
/// infinite where it implies none (speeds).
Box observation_box(const EnvSpec& spec, int batch);
/// The env's action box, (push, turn) in [kActionLow, kActionHigh].
Box action_box(int batch);

/// A scenario by name ("phase2") or path, with `--set`-style overrides; InputError if bad.
ScenarioSpec load_scenario(const std::string& name_or_path, const std::vector<std::string>& set);

void bind_spec(py::module_& m);
void bind_vector_env(py::module_& m);
void bind_policy(py::module_& m);

}  // namespace usv::python
