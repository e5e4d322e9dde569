#pragma once
/// @file encounters.hpp
/// COLREG figures of an evaluation (docs/colregs.md#scores): the boat's encounters with the
/// traffic vessels of every evaluated episode (usv/colregs.hpp), counted by class and violated
/// rule, their mean 0-1 rule scores, closest approaches and near misses.

#include "usv/colregs.hpp"
#include "usv/traffic.hpp"

#include <cstdint>
#include <type_traits>
#include <vector>

namespace usv::rl {

/// Counts and sums over encounters; adding in world order gives the same bits on any split.
struct EncounterTally {
  std::int32_t vessels = 0;      // vessels met (every vessel of every episode)
  std::int32_t total = 0;        // of them, encounters: a class was detected
  std::int32_t compliant = 0;    // encounters with no violation flag
  std::int32_t near_misses = 0;  // encounters closer than the near-miss distance
  std::int32_t unfinished = 0;   // encounters the episode's end cut before the vessels passed
  std::int32_t by_class[colregs::kNumEncounters] = {};
  std::int32_t violations[colregs::kNumViolations] = {};
  std::int32_t score_count[colregs::kNumScores] = {};  // encounters each rule applied to
  double score_sum[colregs::kNumScores] = {};

  void add(const colregs::Result& r);
  void add(const EncounterTally& t);
};

/// One world's episode: its tally and each encounter's closest approach [m].
struct WorldEncounters {
  EncounterTally tally;
  float cpa[kMaxTrafficVessels] = {};  // the first tally.total entries
};
static_assert(std::is_trivially_copyable_v<WorldEncounters>);

/// The scenario's figures: the tally, mean scores (NaN where no encounter applied the rule) and
/// quantiles of the closest approaches (NaN without encounters).
struct EncounterSummary {
  EncounterTally tally;
  double mean_score[colregs::kNumScores] = {};
  double cpa_min = 0, cpa_p05 = 0, cpa_p25 = 0, cpa_p50 = 0;  // [m]
};

/// World w's ended episode from BatchEnv::encounter_results (`count` vessels).
WorldEncounters world_encounters(const colregs::Result* results, int count);

/// The summary of worlds [0, n) of `worlds`, in world order.
EncounterSummary summarize_encounters(const WorldEncounters* worlds, int n);

}  // namespace usv::rl
