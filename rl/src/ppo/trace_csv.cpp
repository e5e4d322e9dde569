// trace.csv of `usv train --trace` (docs/learner.md#traces): per-update diagnostics of the PPO
// update and of the observations, on-policy samples and demonstrations apart.
#include "usvrl/ppo/trainer.hpp"

#include <sstream>

namespace usv::rl {

std::string trace_header() {
  return "env_steps,phase,epochs_run,approx_kl,kl_policy,kl_demo,clip_policy,clip_demo,"
         "ratio_min_policy,ratio_max_policy,ratio_min_demo,ratio_max_demo,"
         "advantage_mean_policy,advantage_std_policy,advantage_mean_demo,advantage_std_demo,"
         "return_mean_policy,return_std_policy,return_mean_demo,return_std_demo,"
         "value_mean_policy,value_mean_demo,value_loss,"
         "action_mean_push,action_mean_turn,action_abs_mean_push,action_abs_mean_turn,"
         "action_std_push,action_std_turn,obs_goal_distance_mean,obs_goal_distance_max,"
         "obs_surge_mean,obs_nearest_range_mean,success_rate";
}

std::string trace_row(const UpdateMetrics& m) {
  const PpoTrace& t = m.ppo.trace;
  const ObservationTrace& o = m.observations;
  std::ostringstream out;
  out << m.env_steps << "," << m.phase << "," << m.ppo.epochs_run << "," << m.ppo.approx_kl;
  for (const double v : {t.kl_policy,
                         t.kl_demo,
                         t.clip_policy,
                         t.clip_demo,
                         t.ratio_min_policy,
                         t.ratio_max_policy,
                         t.ratio_min_demo,
                         t.ratio_max_demo,
                         t.advantage_mean_policy,
                         t.advantage_std_policy,
                         t.advantage_mean_demo,
                         t.advantage_std_demo,
                         t.return_mean_policy,
                         t.return_std_policy,
                         t.return_mean_demo,
                         t.return_std_demo,
                         t.value_mean_policy,
                         t.value_mean_demo,
                         m.ppo.value_loss,
                         t.action_mean[0],
                         t.action_mean[1],
                         t.action_abs_mean[0],
                         t.action_abs_mean[1],
                         t.action_std[0],
                         t.action_std[1],
                         o.goal_distance_mean,
                         o.goal_distance_max,
                         o.surge_mean,
                         o.nearest_range_mean,
                         m.success_rate}) {
    out << "," << v;
  }
  return out.str();
}

}  // namespace usv::rl
