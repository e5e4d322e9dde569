// Fuzz harness: the CSV files `usv plot curves` reads (metrics.csv of `usv train`) through
// read_csv_table, then what the command does with an accepted table before drawing: load_curve of
// a per-episode column (rows without episodes dropped) and of the last column, smoothed over 5
// rows as by default, and the runs' mean and band (aggregate_runs) of it and of it without its
// first row.
#include "fuzz_input.hpp"
#include "usvplot/curves.hpp"
#include "usvrl/train/metrics.hpp"

#include <cstdlib>
#include <fstream>

namespace {

// Seeds: metrics.csv as `usv train` writes it (metrics_header, metrics_row), three updates, the
// first without a finished episode.
void write_seeds(const std::string& dir) {
  std::ofstream out(dir + "/metrics.csv", std::ios::binary);
  out << usv::rl::metrics_header() << "\n";
  for (int update = 1; update <= 3; ++update) {
    usv::rl::EpisodeMetrics m;
    m.phase = update < 3 ? 1 : 2;
    m.env_steps = 3000LL * update;
    m.wall_seconds = 1.25 * update;
    m.episodes = update - 1;
    m.mean_return = update == 1 ? 0 : -40.5 + 12.25 * update;
    m.success_rate = update == 1 ? 0 : 0.5;
    m.collision_rate = update == 1 ? 0 : 0.25;
    m.lost_rate = update == 1 ? 0 : 0.25;
    m.terms[0] = 0.125 * update;
    m.steps_per_second = 2400;
    usv::rl::LearnerColumns learner;
    learner.policy_loss = -0.0125;
    learner.value_loss = 3.5;
    learner.approx_kl = 0.004;
    learner.entropy = 2.75;
    out << usv::rl::metrics_row(m, learner) << "\n";
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool seeds_written = [] {
    const std::string dir = usv::fuzz::seed_folder();
    if (!dir.empty()) write_seeds(dir);
    return !dir.empty();
  }();
  static_cast<void>(seeds_written);
  const std::string path = usv::fuzz::write_scratch(usv::fuzz::bytes(data, size), ".csv");
  usv::plot::CsvTable table;
  if (!usv::fuzz::accepts([&] { table = usv::plot::read_csv_table(path); })) return 0;
  for (const std::vector<double>& row : table.rows) {
    if (row.size() != table.header.size()) std::abort();
  }
  for (const std::string& column : {std::string("mean_return"), table.header.back()}) {
    usv::fuzz::accepts([&] {
      const usv::plot::Curve curve = usv::plot::load_curve(path, column, 5);
      if (curve.x.empty() || curve.x.size() != curve.y.size()) std::abort();
      usv::plot::aggregate_runs(column, {curve});
      // a second seed that starts one row later: interpolated onto the first's grid
      usv::plot::Curve later = curve;
      if (later.x.size() > 1) {
        later.x.erase(later.x.begin());
        later.y.erase(later.y.begin());
      }
      const usv::plot::Series both = usv::plot::aggregate_runs(column, {curve, later});
      if (both.y.size() != both.x.size() || both.lower.size() != both.x.size()) std::abort();
    });
  }
  return 0;
}
