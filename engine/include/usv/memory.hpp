#pragma once
/// @file memory.hpp
/// What this process can still allocate, and the refusal of a request that needs more
/// (docs/reliability.md#sizes-the-machine-cannot-hold). The env, the demo generator and the
/// chart generator size a request before they allocate it, so that a request the machine cannot
/// hold ends in an InputError naming it, not in std::bad_alloc or the kernel's OOM killer; the
/// sizes of a batch of worlds are here too.

#include <cstdint>
#include <string>

namespace usv {

struct ScenarioSpec;  // usv/scenario.hpp
struct EnvConfig;     // usv/env.hpp

/// The memory a new allocation can still get: the smaller of the kernel's estimate of what can
/// be had without swapping (MemAvailable of /proc/meminfo) and, when RLIMIT_AS (`ulimit -v`) is
/// set, that limit less the address space this process has mapped (VmSize of
/// /proc/self/status). Reads the files anew on every call; thread-safe.
struct AvailableMemory {
  std::uint64_t bytes = UINT64_MAX;  // [B] UINT64_MAX when neither is known
  std::string limit;                 // which of the two binds, for messages; empty if neither
};
AvailableMemory available_memory();

/// "512 B", "3.1 KiB", "12.5 GiB": a size for messages, three significant digits.
std::string format_bytes(std::uint64_t bytes);

/// Saturating `count` x `each` + `fixed` [B], so an estimate of an absurd request stays an
/// absurd number instead of wrapping around to a small one.
std::uint64_t memory_product(std::uint64_t count, std::uint64_t each, std::uint64_t fixed = 0);

/// What a request asks for: `count` items of `each` bytes, plus `fixed` bytes, for the message
/// "<what>: <count> <items> need about <total> (<each> each), more than the <available> this
/// process can still allocate (<limit>); at most <n> fit".
struct MemoryRequest {
  std::string what;  // the flag or argument that asked, with its value: "--worlds 4194304"
  std::uint64_t count = 0;
  std::uint64_t each = 0;   // [B]
  std::uint64_t fixed = 0;  // [B]
  std::string items;        // what is counted: "worlds of phase2"
};

/// Throws InputError with the message above when the request needs more than
/// available_memory(); returns the total [B] otherwise.
std::uint64_t require_memory(const MemoryRequest& request);

/// Bytes [B] make_state (usv/state.hpp) allocates per world: every field of
/// USV_DYNAMICS_FIELDS and the world's RNG key.
std::uint64_t state_world_bytes();

/// Bytes [B] one world of a BatchEnv (usv/env.hpp) of `scenario` and `config` allocates, with
/// the caller's action row: the vessel State and every per-world env field (their field tables,
/// so a new field is counted), the episode records, a chart's near list and drawn obstacles, and
/// the policy vessels' lanes. Compiles the scenario as the constructor does, and throws its
/// InputError for a bad one.
std::uint64_t env_world_bytes(const ScenarioSpec& scenario, const EnvConfig& config);

/// Refuses config.num_worlds worlds that the machine cannot hold, before anything is allocated:
/// require_memory naming `what`, the flag or argument that asked ("--worlds"), with the count.
/// BatchEnv's constructor does the same naming "env: num_worlds", so every caller is covered; a
/// command calls this first to name its own flag. Returns the estimate [B].
std::uint64_t require_env_memory(const ScenarioSpec& scenario, const EnvConfig& config,
                                 const std::string& what);

/// "out of memory (std::bad_alloc): an allocation failed (<available> left, <limit>); ask for
/// fewer worlds, episodes or obstacles": the last word on an allocation that failed anyway (an
/// estimate is an estimate, and other processes allocate too). Allocates a few small strings.
std::string out_of_memory_message();

/// Prints "<program>: error: " and out_of_memory_message() to stderr (a plainer line when even
/// that cannot be allocated). Every executable's main catches std::bad_alloc with it and exits 1.
void report_out_of_memory(const char* program);

}  // namespace usv
