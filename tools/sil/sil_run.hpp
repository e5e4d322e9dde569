#pragma once
// Software in the loop (docs/deployment.md#software-in-the-loop): the engine stands in for the
// boat. Each world's lidar is published as VLP-16 clouds at the action rate (10 Hz) and its pose as
// odometry at the physics rate (50 Hz) in simulated time on /clock; a usv_policy_node per world
// answers each cloud with a command, which the engine holds until the next; outcomes are counted as
// `usv eval` counts them (episode e is world e's first, keyed by e).

#include "latency_histogram.hpp"

#include "usv/scenario.hpp"

#include <cstdint>
#include <functional>
#include <string>

namespace usv::sil {

struct SilSpec {
  std::string policy;  // the nodes' policy file
  std::string node;    // the usv_policy_node executable
  int episodes = 50;
  std::uint64_t seed = 1;
  int worlds = 1;                // worlds stepped at once, one node each (namespace /usv<w>)
  std::string master;            // ROS master URI; empty: a private master on a free port
  std::string ros_home;          // logs of the master and nodes
  std::string bag;               // when set, every message of the run is recorded here
  double command_timeout_s = 5;  // [s] of wall time a node may take to answer a cloud
};

/// A stage's latency over a run [µs].
struct StageLatency {
  double p50 = 0, p99 = 0, max = 0;
};

struct SilResult {
  int episodes = 0, success = 0, collision = 0, lost = 0, diverged = 0;
  std::int64_t clouds = 0;                // clouds published and answered
  std::int64_t timeouts = 0;              // clouds not answered in time (the safe command held)
  std::int64_t safe_answers = 0;          // clouds answered with zero push and turn
  std::int64_t safe_commands = 0;         // the nodes' own count, their watchdogs' included
  StageLatency observe, act, publish;     // the nodes' own stages (their diagnostics, world 0's)
  ros_node::LatencyHistogram round_trip;  // cloud published to command received, wall time
  double wall_s = 0, simulated_s = 0;     // [s] the run's, wall and on /clock
  double episode_s = 0;                   // [s] the episodes' simulated durations, summed
};

/// Progress after each episode: (finished, total).
using SilProgress = std::function<void(int, int)>;

/// Runs spec.episodes episodes of `scenario` through the nodes; throws InputError for a bad
/// spec, a scenario the bridge cannot publish, or a node that does not start or connect.
SilResult run_sil(const ScenarioSpec& scenario, const SilSpec& spec,
                  const SilProgress& progress = {});

struct ReplayResult {
  std::int64_t clouds = 0;  // clouds of the recording published to the node
  std::int64_t equal = 0;   // answers bitwise equal to the recorded ones
  std::int64_t timeouts = 0;
};

/// Publishes world 0's recorded clock, goals, odometry and clouds of `spec.bag` to a new node
/// of spec.policy and compares its answers with the recorded commands.
ReplayResult replay_bag(const SilSpec& spec);

}  // namespace usv::sil
