/* usv_policy.h: libusvpolicy, a trained usv-engine actor on a real boat (docs/deployment.md).
 *
 * Plain C (C99 and C++). Load a policy file written by `usv train` (docs/policy-format.md), build
 * its observation from a lidar point cloud and the boat's navigation state, and act: one action
 * (push, turn) per control period (usv_policy_action_period, 0.1 s for the paper's scenarios).
 *
 * Memory: usv_policy_load allocates everything a handle needs; no other function allocates.
 * Threads: a handle holds its own scratch, so one handle must not be used by two threads at
 * once, and any number of handles may be used by as many threads.
 * Errors: functions returning int return 0 on success and -1 on bad arguments, then
 * usv_policy_last_error(policy) says why; usv_policy_load returns NULL and writes the reason.
 */
#ifndef USV_POLICY_H
#define USV_POLICY_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Symbols of the shared library; everything else in it is hidden. */
#if defined(__GNUC__) || defined(__clang__)
#define USV_POLICY_API __attribute__((visibility("default")))
#else
#define USV_POLICY_API
#endif

typedef struct usv_policy usv_policy;

/* Loads a binary policy file (versions 1 to 3). On failure returns NULL and, when `error` is
 * not NULL, writes a NUL-terminated message of at most `error_size` bytes naming the file and
 * the field ("p.usvpol: checksum: mismatch (the file is corrupted)"). */
USV_POLICY_API usv_policy* usv_policy_load(const char* path, char* error, size_t error_size);
/* The same from `size` bytes in memory (copied; `name` stands for the file in messages). */
USV_POLICY_API usv_policy* usv_policy_load_memory(const void* bytes, size_t size, const char* name,
                                                  char* error, size_t error_size);
USV_POLICY_API void usv_policy_free(usv_policy* policy);

/* Why the last call on this handle failed ("" if it did not). */
USV_POLICY_API const char* usv_policy_last_error(const usv_policy* policy);

USV_POLICY_API int usv_policy_obs_dim(
    const usv_policy* policy); /* 94 for the paper's 3 x 30 lidar */
USV_POLICY_API int usv_policy_action_dim(const usv_policy* policy); /* 2: push, turn */
USV_POLICY_API int64_t usv_policy_parameter_count(const usv_policy* policy);
USV_POLICY_API const char* usv_policy_scenario(
    const usv_policy* policy); /* the training scenario's name */
USV_POLICY_API const char* usv_policy_observation_layout(const usv_policy* policy);
/* 1 if the file carries the observation contract (version 2), which usv_policy_observe and
 * the accessors below need; 0 for a version-1 file. */
USV_POLICY_API int usv_policy_has_observation_contract(const usv_policy* policy);
USV_POLICY_API double usv_policy_action_period(
    const usv_policy* policy);                                     /* [s], 0 without a contract */
USV_POLICY_API int usv_policy_num_rings(const usv_policy* policy); /* lidar rings observed */
/* [rad] elevation of observed ring k (> 0 up), or NaN for a bad k or without a contract. */
USV_POLICY_API double usv_policy_ring_elevation(const usv_policy* policy, int ring);

/* Deterministic action (the Gaussian's mean): `observation` [obs_dim], `action` [2] as the env
 * takes it: push in [0, 1] (both jets' thrust fraction), turn in [-1, 1] (nozzle deflection,
 * > 0 to port). Bitwise what `usv eval` does for the same observation. */
USV_POLICY_API int usv_policy_act(usv_policy* policy, const float* observation, float* action);
/* `count` observations [count x obs_dim] to `count` actions [count x 2]; each action depends
 * only on its own observation, bitwise as usv_policy_act gives it. */
USV_POLICY_API int usv_policy_act_batch(usv_policy* policy, const float* observations, size_t count,
                                        float* actions);
/* Sampled action: a = mean + exp(log_std) * n in the policy's [-1, 1] space, n standard normal
 * from the engine's counter-based Philox-4x32-10 keyed by (seed, world = 0, episode, step,
 * stream kPolicy), then mapped to (push, turn) and clipped to their bounds. The same arguments
 * give the same action on any machine, thread or call order. */
USV_POLICY_API int usv_policy_act_sampled(usv_policy* policy, const float* observation,
                                          uint64_t seed, uint32_t episode, uint32_t step,
                                          float* action);
/* Batch form: observation i draws with world = i. */
USV_POLICY_API int usv_policy_act_batch_sampled(usv_policy* policy, const float* observations,
                                                size_t count, uint64_t seed, uint32_t episode,
                                                uint32_t step, float* actions);

/* A point cloud, laid out as a ROS sensor_msgs/PointCloud2 (or any array of structs): point i
 * starts at data + i * point_step; x, y and z are float32 at x_offset, x_offset + 4 and
 * x_offset + 8, in the sensor frame: x forward (the bow), y to port, z up [m], origin at the
 * lidar. ring_offset >= 0 says a uint16 ring number is stored there, whose elevation [rad] is
 * ring_elevations[ring]; with ring_offset < 0 the elevation is the point's own atan2(z, hypot(x,
 * y)). */
typedef struct usv_policy_point_cloud {
  const void* data;
  size_t count;
  size_t point_step; /* bytes from one point to the next (12 for packed x, y, z) */
  size_t x_offset;
  ptrdiff_t ring_offset;        /* bytes, or -1 for none */
  const float* ring_elevations; /* [rad] per ring number, when ring_offset >= 0 */
  uint32_t num_ring_elevations; /* 16 for a VLP-16 */
} usv_policy_point_cloud;

/* The boat's state in a world frame (x east, y north or any right-handed horizontal frame). */
typedef struct usv_policy_navigation {
  double x, y;           /* [m] lidar (hull centre) position */
  double heading;        /* [rad] bow direction, counter-clockwise from the frame's x axis */
  double surge;          /* [m/s] forward speed through the water, body frame */
  double yaw_rate;       /* [rad/s] counter-clockwise */
  double goal_x, goal_y; /* [m] */
} usv_policy_navigation;

/* Writes the policy's observation [obs_dim] as the engine builds it in training: goal distance,
 * goal bearing, surge, yaw rate, then per observed ring the shortest horizontal range per sector
 * of the fan, each scaled as the policy was trained (docs/deployment.md#observation-contract);
 * a traffic policy's target channel after them is zeroed (no targets; see below).
 * Points are kept for a ring when their elevation is within 0.5 degrees of the ring's; dropped
 * when below the water (mount height + z < 0), outside the fan, or at or beyond the ring's reach
 * (where a descending ring meets the water) or the maximum range. Needs the contract. */
USV_POLICY_API int usv_policy_observe(usv_policy* policy, const usv_policy_point_cloud* cloud,
                                      const usv_policy_navigation* navigation, float* observation);

/* A traffic policy's target channel (docs/traffic.md#target-channel): the other vessels it
 * observes after the lidar, as the boat's AIS receiver or ARPA tracker reports them. */
USV_POLICY_API int usv_policy_num_targets(const usv_policy* policy); /* K, 0 without a channel */
/* [m] the channel's range, 0 unless the file carries the channel's settings (version 3). */
USV_POLICY_API double usv_policy_target_range(const usv_policy* policy);

/* A vessel in the navigation's world frame. */
typedef struct usv_policy_target {
  double x, y;   /* [m] position (its reference point: hull centre, or AIS antenna) */
  double vx, vy; /* [m/s] velocity over ground */
} usv_policy_target;

/* Writes the target channel of `observation` (the K x 7 entries after the lidar; call after
 * usv_policy_observe) from `count` vessels: the K nearest within the channel's range, nearest
 * first (ties in the order given), each as present (1), position and velocity relative to the
 * boat in its body frame (x forward, y to port), DCPA and TCPA clipped to [0, horizon], scaled as
 * in training; unused entries zero. The boat is at (navigation x, y) heading navigation heading,
 * moving at (vx, vy) [m/s] over ground. Bitwise the engine's noise-free channel for the same
 * vessels. Needs a version-3 file. */
USV_POLICY_API int usv_policy_observe_targets(usv_policy* policy,
                                              const usv_policy_navigation* navigation, double vx,
                                              double vy, const usv_policy_target* targets,
                                              size_t count, float* observation);

#ifdef __cplusplus
}
#endif

#endif /* USV_POLICY_H */
