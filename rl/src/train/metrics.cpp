// metrics.csv (usvrl/train/metrics.hpp, docs/learner.md#outputs-and-checkpoints): one header, one
// row format for both trainers, so usv plot and the reward curve read either.
#include "usvrl/train/metrics.hpp"

#include <sstream>

namespace usv::rl {

std::string metrics_header() {
  std::string h = "env_steps,wall_s,episodes,mean_return,success_rate,collision_rate,lost_rate";
  for (const char* name : kRewardTermNames) h += std::string(",term_") + name;
  return h +
         ",policy_loss,value_loss,approx_kl,clip_fraction,entropy,steps_per_s,phase,demo_loss,"
         "demo_weight,diverged_rate";  // a column may join (a reward term, at the end): read by
                                       // name
}

std::string metrics_row(const EpisodeMetrics& m, const LearnerColumns& learner) {
  std::ostringstream out;
  out << m.env_steps << "," << m.wall_seconds << "," << m.episodes << "," << m.mean_return << ","
      << m.success_rate << "," << m.collision_rate << "," << m.lost_rate;
  for (const double term : m.terms) out << "," << term;
  out << "," << learner.policy_loss << "," << learner.value_loss << "," << learner.approx_kl << ","
      << learner.clip_fraction << "," << learner.entropy << "," << m.steps_per_second << ","
      << m.phase << "," << learner.demo_loss << "," << learner.demo_weight << ","
      << m.diverged_rate;
  return out.str();
}

}  // namespace usv::rl
