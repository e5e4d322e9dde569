/* policy_client: a program outside usv-engine that uses only the installed usv_policy.h,
 * libusvpolicy and its pkg-config file (docs/deployment.md#building-against-the-library).
 *
 *   policy_client POLICY OBSERVATIONS ACTIONS
 *
 * loads POLICY, reads OBSERVATIONS (raw little-endian float32, obs_dim per observation), writes
 * the deterministic action of each to ACTIONS (float32 push, turn), and builds one observation
 * from a small synthetic VLP-16 point cloud to show usv_policy_observe. */
#include <usv_policy.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int fail(const char* message) {
  fprintf(stderr, "policy_client: %s\n", message);
  return 1;
}

int main(int argc, char** argv) {
  if (argc != 4) return fail("usage: policy_client POLICY OBSERVATIONS ACTIONS");
  char error[512];
  usv_policy* policy = usv_policy_load(argv[1], error, sizeof error);
  if (policy == NULL) return fail(error);
  const int obs_dim = usv_policy_obs_dim(policy);
  printf("policy %s: scenario %s, obs_dim %d, %lld parameters, period %.3f s\n", argv[1],
         usv_policy_scenario(policy), obs_dim, (long long)usv_policy_parameter_count(policy),
         usv_policy_action_period(policy));

  FILE* in = fopen(argv[2], "rb");
  if (in == NULL) return fail("cannot open the observations");
  fseek(in, 0, SEEK_END);
  const long bytes = ftell(in);
  fseek(in, 0, SEEK_SET);
  const size_t count = (size_t)bytes / (sizeof(float) * (size_t)obs_dim);
  float* observations = malloc((size_t)bytes + sizeof(float));
  float* actions = malloc(2 * count * sizeof(float) + sizeof(float));
  if (observations == NULL || actions == NULL ||
      fread(observations, sizeof(float) * (size_t)obs_dim, count, in) != count) {
    return fail("cannot read the observations");
  }
  fclose(in);
  /* one observation at a time, as a boat acts once per control period */
  for (size_t i = 0; i < count; ++i) {
    if (usv_policy_act(policy, observations + i * (size_t)obs_dim, actions + 2 * i) != 0) {
      return fail(usv_policy_last_error(policy));
    }
  }
  FILE* out = fopen(argv[3], "wb");
  if (out == NULL || fwrite(actions, 2 * sizeof(float), count, out) != count) {
    return fail("cannot write the actions");
  }
  fclose(out);
  printf("acted on %zu observations\n", count);

  if (usv_policy_has_observation_contract(policy)) {
    /* a buoy 3 m ahead seen by the horizontal-most ring, in packed x, y, z points */
    float cloud[3 * 8];
    for (int i = 0; i < 8; ++i) {
      const float azimuth = -0.07f + 0.02f * (float)i, range = 3.0f;
      cloud[3 * i] = range * cosf(azimuth);
      cloud[3 * i + 1] = range * sinf(azimuth);
      cloud[3 * i + 2] = range * tanf((float)usv_policy_ring_elevation(policy, 0));
    }
    const usv_policy_point_cloud points = {cloud, 8, 12, 0, -1, NULL, 0};
    const usv_policy_navigation navigation = {0, 0, 0, 1.0, 0.0, 15, 5};
    float* observation = malloc((size_t)obs_dim * sizeof(float));
    float action[2];
    if (observation == NULL || usv_policy_observe(policy, &points, &navigation, observation) != 0 ||
        usv_policy_act(policy, observation, action) != 0) {
      return fail(usv_policy_last_error(policy));
    }
    printf("buoy ahead: push %.3f, turn %.3f\n", action[0], action[1]);
    free(observation);
  }
  free(observations);
  free(actions);
  usv_policy_free(policy);
  return 0;
}
