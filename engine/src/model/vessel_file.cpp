// Vessel parameter files: docs/vessel-format.md. Keys carry their unit in the name.
#include "usv/error.hpp"
#include "usv/real.hpp"
#include "usv/toml_fields.hpp"
#include "usv/vessel.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace usv {
namespace {

constexpr double kHuge = 1e9;

void read_hull(TomlFields t, HullSpec& h) {
  h.length = t.number("length_m", 0.05, 1000.0);
  h.beam = t.number("beam_m", 0.01, 1000.0);
  h.height = t.number("height_m", 0.01, 1000.0);
  h.bow_taper_length = t.number("bow_taper_length_m", 0.0, 1000.0);
  h.bow_beam = t.number("bow_beam_m", 0.0, 1000.0);
  h.strips = static_cast<int>(t.integer("strips", 2, 32));
  h.mass = t.number("mass_kg", 1e-3, kHuge);
  h.inertia_z = t.number("inertia_z_kgm2", 1e-6, kHuge);
  h.added_mass_surge = t.number("added_mass_surge_kg", 0.0, kHuge);
  h.added_mass_sway = t.number("added_mass_sway_kg", 0.0, kHuge);
  h.added_inertia_z = t.number("added_inertia_z_kgm2", 0.0, kHuge);
  if (h.bow_taper_length > h.length) t.fail("bow_taper_length_m", "must not exceed length_m");
  if (h.bow_beam > h.beam) t.fail("bow_beam_m", "must not exceed beam_m");
  t.finish();
}

void read_damping(TomlFields t, DampingSpec& d) {
  d.surge_linear = t.number("surge_linear_Ns_per_m", 0.0, kHuge);
  d.surge_quadratic = t.number("surge_quadratic_Ns2_per_m2", 0.0, kHuge);
  d.surge_tail_speed = t.number("surge_tail_speed_mps", 0.0, 10.0);
  d.sway_linear = t.number("sway_linear_Ns_per_m", 0.0, kHuge);
  d.sway_yaw = t.number("sway_yaw_Ns", -kHuge, kHuge);
  d.yaw_sway = t.number("yaw_sway_Ns", -kHuge, kHuge);
  d.crossflow_drag = t.number("crossflow_drag_coefficient", 0.0, 10.0);
  d.yaw_linear = t.number("yaw_linear_Nms", 0.0, kHuge);
  if (d.surge_linear == 0.0 && d.surge_quadratic == 0.0) {
    t.fail("surge_linear_Ns_per_m", "surge_linear and surge_quadratic cannot both be 0");
  }
  t.finish();
}

void read_jets(TomlFields t, JetSpec& j) {
  j.x = t.number("x_m", -1000.0, 1000.0);
  j.y = t.number("y_m", 0.0, 1000.0);
  j.max_thrust = t.number("max_thrust_N", 1e-6, kHuge);
  j.max_nozzle_angle = t.number("max_nozzle_angle_deg", 0.0, 60.0) * kDegree;
  j.differential_gain = t.number("differential_gain", 0.0, 1.0);
  j.time_constant = t.number("time_constant_s", 0.0, 10.0);
  j.spin_down_time_constant = t.number_or("spin_down_time_constant_s", 0.0, 0.0, 10.0);
  t.finish();
}

void read_windage(TomlFields t, WindageSpec& w) {
  w.frontal_area = t.number("frontal_area_m2", 0.0, kHuge);
  w.lateral_area = t.number("lateral_area_m2", 0.0, kHuge);
  w.drag_coefficient = t.number("drag_coefficient", 0.0, 10.0);
  t.finish();
}

}  // namespace

VesselSpec parse_vessel(const std::string& text, const std::string& source_name) {
  const toml::table root = parse_toml(text, source_name);
  TomlFields top(root, source_name, "");
  VesselSpec spec;
  {
    TomlFields vessel = top.table("vessel");
    spec.name = vessel.string("name");
    spec.provenance = vessel.string_or("provenance", "");
    vessel.finish();
  }
  read_hull(top.table("hull"), spec.hull);
  read_damping(top.table("damping"), spec.damping);
  read_jets(top.table("jets"), spec.jets);
  read_windage(top.table("windage"), spec.windage);
  if (top.has("trials")) {
    TomlFields trials = top.table("trials");
    if (trials.has("turning_approach_speeds_mps")) {
      spec.trial_approach_speeds = trials.number_list("turning_approach_speeds_mps", 0.01, 20.0);
    }
    spec.trial_stop_speed = trials.number_or("braking_stop_speed_mps", 0.0, 0.0, 1.0);
    trials.finish();
  }
  top.finish();
  if (spec.jets.x < -spec.hull.length || spec.jets.x > spec.hull.length) {
    throw InputError(source_name + ": jets.x_m: nozzles must lie within one hull length");
  }
  return spec;
}

VesselSpec load_vessel_file(const std::string& path) {
  return parse_vessel(read_text_file(path), path);
}

void validate_vessel(const VesselSpec& spec, const std::string& source_name) {
  // A round trip through the file format applies exactly the file's rules.
  parse_vessel(format_vessel(spec), source_name);
}

std::string format_vessel(const VesselSpec& spec) {
  std::ostringstream out;
  out << std::setprecision(9);
  const auto& h = spec.hull;
  const auto& d = spec.damping;
  const auto& j = spec.jets;
  const auto& w = spec.windage;
  out << "# Vessel parameter file (docs/vessel-format.md).\n\n";
  out << "[vessel]\n";
  out << "name = " << toml::value<std::string>(spec.name) << "\n";
  if (!spec.provenance.empty()) {
    out << "provenance = " << toml::value<std::string>(spec.provenance) << "\n";
  }
  out << "\n[hull]\n";
  out << "length_m = " << h.length << "\n";
  out << "beam_m = " << h.beam << "\n";
  out << "height_m = " << h.height << "\n";
  out << "bow_taper_length_m = " << h.bow_taper_length << "\n";
  out << "bow_beam_m = " << h.bow_beam << "\n";
  out << "strips = " << h.strips << "\n";
  out << "mass_kg = " << h.mass << "\n";
  out << "inertia_z_kgm2 = " << h.inertia_z << "\n";
  out << "added_mass_surge_kg = " << h.added_mass_surge << "\n";
  out << "added_mass_sway_kg = " << h.added_mass_sway << "\n";
  out << "added_inertia_z_kgm2 = " << h.added_inertia_z << "\n";
  out << "\n[damping]\n";
  out << "surge_linear_Ns_per_m = " << d.surge_linear << "\n";
  out << "surge_quadratic_Ns2_per_m2 = " << d.surge_quadratic << "\n";
  out << "surge_tail_speed_mps = " << d.surge_tail_speed << "\n";
  out << "sway_linear_Ns_per_m = " << d.sway_linear << "\n";
  out << "sway_yaw_Ns = " << d.sway_yaw << "\n";
  out << "yaw_sway_Ns = " << d.yaw_sway << "\n";
  out << "crossflow_drag_coefficient = " << d.crossflow_drag << "\n";
  out << "yaw_linear_Nms = " << d.yaw_linear << "\n";
  out << "\n[jets]\n";
  out << "x_m = " << j.x << "\n";
  out << "y_m = " << j.y << "\n";
  out << "max_thrust_N = " << j.max_thrust << "\n";
  out << "max_nozzle_angle_deg = " << j.max_nozzle_angle / kDegree << "\n";
  out << "differential_gain = " << j.differential_gain << "\n";
  out << "time_constant_s = " << j.time_constant << "\n";
  if (j.spin_down_time_constant > 0.0) {
    out << "spin_down_time_constant_s = " << j.spin_down_time_constant << "\n";
  }
  out << "\n[windage]\n";
  out << "frontal_area_m2 = " << w.frontal_area << "\n";
  out << "lateral_area_m2 = " << w.lateral_area << "\n";
  out << "drag_coefficient = " << w.drag_coefficient << "\n";
  if (!spec.trial_approach_speeds.empty() || spec.trial_stop_speed > 0.0) out << "\n[trials]\n";
  if (!spec.trial_approach_speeds.empty()) {
    out << "turning_approach_speeds_mps = [";
    for (std::size_t i = 0; i < spec.trial_approach_speeds.size(); ++i) {
      out << (i == 0 ? "" : ", ") << spec.trial_approach_speeds[i];
    }
    out << "]\n";
  }
  if (spec.trial_stop_speed > 0.0) {
    out << "braking_stop_speed_mps = " << spec.trial_stop_speed << "\n";
  }
  return out.str();
}

void write_vessel_file(const VesselSpec& spec, const std::string& path) {
  validate_vessel(spec, path);
  write_text_file_atomic(path, format_vessel(spec));
}

}  // namespace usv
