// Sweep cells over ranks (usvrl/eval/evaluate_ranks.hpp).
#include "usvrl/eval/evaluate_ranks.hpp"

#include "io/binary_io.hpp"

namespace usv::rl {
namespace {

void put_interval(std::string& out, const Interval& i) {
  binary::put(out, i.low);
  binary::put(out, i.high);
}

Interval get_interval(binary::Reader& r) {
  Interval i;
  i.low = r.get<double>("ci.low");
  i.high = r.get<double>("ci.high");
  return i;
}

void put_mean(std::string& out, const MeanInterval& m) {
  binary::put(out, static_cast<std::int32_t>(m.n));
  binary::put(out, m.mean);
  put_interval(out, m.ci);
}

MeanInterval get_mean(binary::Reader& r) {
  MeanInterval m;
  m.n = r.get<std::int32_t>("n");
  m.mean = r.get<double>("mean");
  m.ci = get_interval(r);
  return m;
}

}  // namespace

std::string encode_results(const std::vector<EvalResult>& results) {
  std::string out;
  binary::put(out, static_cast<std::uint64_t>(results.size()));
  for (const EvalResult& e : results) {
    binary::put_string(out, e.scenario);
    binary::put(out, static_cast<std::int32_t>(e.cell.wave_level));
    binary::put(out, e.cell.noise_variance);
    for (const int count :
         {e.episodes, e.success, e.collision, e.lost, e.diverged, e.collisions_by_kind[0],
          e.collisions_by_kind[1], e.collisions_by_kind[2]}) {
      binary::put(out, static_cast<std::int32_t>(count));
    }
    binary::put(out, e.mean_return);
    binary::put(out, e.mean_steps);
    for (const Interval* i : {&e.success_ci, &e.collision_ci, &e.lost_ci, &e.diverged_ci}) {
      put_interval(out, *i);
    }
    put_mean(out, e.time_to_goal_s);
    put_mean(out, e.path_length_m);
    binary::put(out, static_cast<std::int64_t>(e.policy_parameters));
  }
  return out;
}

std::vector<EvalResult> decode_results(const std::string& bytes) {
  binary::Reader r(bytes, bytes.size(), "evaluation results");
  std::vector<EvalResult> results(r.get<std::uint64_t>("count"));
  for (EvalResult& e : results) {
    e.scenario = r.get_string("scenario");
    e.cell.wave_level = r.get<std::int32_t>("wave_level");
    e.cell.noise_variance = r.get<double>("noise_variance");
    for (int* count :
         {&e.episodes, &e.success, &e.collision, &e.lost, &e.diverged, &e.collisions_by_kind[0],
          &e.collisions_by_kind[1], &e.collisions_by_kind[2]}) {
      *count = r.get<std::int32_t>("count");
    }
    e.mean_return = r.get<double>("mean_return");
    e.mean_steps = r.get<double>("mean_steps");
    for (Interval* i : {&e.success_ci, &e.collision_ci, &e.lost_ci, &e.diverged_ci}) {
      *i = get_interval(r);
    }
    e.time_to_goal_s = get_mean(r);
    e.path_length_m = get_mean(r);
    e.policy_parameters = r.get<std::int64_t>("policy_parameters");
  }
  return results;
}

std::vector<EvalResult> evaluate_cells_over_ranks(const ScenarioSpec& scenario,
                                                  Controller& controller,
                                                  const std::vector<EvalCell>& cells,
                                                  const EvalSpec& spec,
                                                  const dist::Communicator& comm) {
  if (comm.size() == 1) return evaluate_cells(scenario, controller, cells, spec);
  const long long n = static_cast<long long>(cells.size());
  const auto lo = static_cast<std::size_t>(comm.rank() * n / comm.size());
  const auto hi = static_cast<std::size_t>((comm.rank() + 1) * n / comm.size());
  const std::vector<EvalCell> mine(cells.begin() + lo, cells.begin() + hi);
  const std::vector<EvalResult> own =
      mine.empty() ? std::vector<EvalResult>{} : evaluate_cells(scenario, controller, mine, spec);
  std::vector<EvalResult> all;
  for (const std::string& part : comm.allgather_variable(encode_results(own))) {
    for (EvalResult& e : decode_results(part)) all.push_back(std::move(e));
  }
  return all;
}

}  // namespace usv::rl
