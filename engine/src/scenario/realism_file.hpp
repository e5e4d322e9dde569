#pragma once
// Reading the deployed boat's tables of a scenario file (realism_file.cpp): its delays, its
// sensors' errors and the vessel drawn per episode (docs/environment.md#timing, #sensors,
// #vessel-variation).

#include "usv/scenario.hpp"
#include "usv/toml_fields.hpp"

namespace usv::detail {

/// [timing], after [step] and [observation]: the command delay is a whole number of physics
/// steps (s.step.command_delay_substeps), and the target channel's delay needs the channel.
void read_timing(TomlFields t, ScenarioSpec& s);

/// [sensors]: the position, heading, speed and gyro errors and the lidar's faults.
void read_sensors(TomlFields t, SensorSpec& s);

/// [vessel_variation]: each factor one number or a range in [0.25, 4].
void read_vessel_variation(TomlFields t, VesselVariationSpec& v);

}  // namespace usv::detail
