// Reference trial data: the paper's Tables 1 and 2, and the CSV form for a user's own trials.
#include "usv/error.hpp"
#include "usv/trials.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace usv {

TrialData paper_trial_data() {
  TrialData d;
  d.source = "paper Tables 1 and 2 (Zu et al. 2025)";
  // Table 1: initial velocity, actual and virtual sailing distance.
  d.braking = {{0.3, 2.26, 2.38}, {0.6, 3.35, 3.53}, {0.9, 4.43, 4.68}, {1.2, 5.71, 6.05}};
  // Table 2: leading distance (advance), rotary initial diameter (tactical), horizontal
  // distance (transfer), rotary diameter (steady), at yaw rates 0.35, 0.52, 0.70 rad/s.
  d.turning = {{1, 0.35, {3.76, 5.68, 2.91, 5.47}, {3.88, 5.94, 3.12, 5.58}},
               {2, 0.52, {3.08, 4.87, 2.48, 4.78}, {3.26, 5.04, 2.59, 4.93}},
               {3, 0.70, {2.69, 3.58, 1.77, 3.55}, {2.83, 3.72, 1.92, 3.81}}};
  d.top_speed = 1.5;
  return d;
}

namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

double parse_cell(const std::string& where, const std::string& column, const std::string& text,
                  bool optional) {
  if (text.empty()) {
    if (optional) return 0.0;
    throw InputError(where + column + ": missing value");
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(value)) {
    throw InputError(where + column + ": '" + text + "' is not a number");
  }
  if (value < 0.0) throw InputError(where + column + ": must not be negative, got " + text);
  return value;
}

int metric_index(const std::string& where, const std::string& name) {
  for (int m = 0; m < 4; ++m) {
    if (name == kTurningMetrics[m]) return m;
  }
  throw InputError(where + "metric: '" + name +
                   "' unknown (advance, tactical_diameter, transfer, steady_diameter)");
}

}  // namespace

TrialData load_trial_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file for reading");
  TrialData d;
  d.source = path;
  d.top_speed = 0.0;
  std::string line;
  int line_number = 0;
  bool header_seen = false;
  std::vector<std::array<bool, 4>> seen;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    const auto cells = split_csv_line(line);
    if (!header_seen) {
      if (line.rfind("kind,scenario,speed_mps,yaw_rate_radps,metric,actual_m,simulated_m", 0) !=
          0) {
        throw InputError(where +
                         "expected the header kind,scenario,speed_mps,yaw_rate_radps,metric,"
                         "actual_m,simulated_m");
      }
      header_seen = true;
      continue;
    }
    if (cells.size() != 7) {
      throw InputError(where + "expected 7 columns, got " + std::to_string(cells.size()));
    }
    const std::string& kind = cells[0];
    if (kind == "braking") {
      BrakingReference b;
      b.speed = parse_cell(where, "speed_mps", cells[2], false);
      b.actual = parse_cell(where, "actual_m", cells[5], false);
      b.simulated = parse_cell(where, "simulated_m", cells[6], true);
      if (b.speed <= 0.0) throw InputError(where + "speed_mps: must be positive");
      d.braking.push_back(b);
    } else if (kind == "turning") {
      const int scenario = static_cast<int>(parse_cell(where, "scenario", cells[1], false));
      const double yaw_rate = parse_cell(where, "yaw_rate_radps", cells[3], false);
      if (yaw_rate <= 0.0) throw InputError(where + "yaw_rate_radps: must be positive");
      const int m = metric_index(where, cells[4]);
      std::size_t t = 0;
      while (t < d.turning.size() && d.turning[t].scenario != scenario) ++t;
      if (t == d.turning.size()) {
        d.turning.push_back(TurningReference{scenario, yaw_rate, {}, {}});
        seen.push_back({false, false, false, false});
      }
      if (std::fabs(d.turning[t].yaw_rate - yaw_rate) > 1e-12) {
        throw InputError(where + "yaw_rate_radps: differs from earlier rows of scenario " +
                         std::to_string(scenario));
      }
      if (seen[t][m]) throw InputError(where + "metric: '" + cells[4] + "' given twice");
      seen[t][m] = true;
      d.turning[t].actual[m] = parse_cell(where, "actual_m", cells[5], false);
      d.turning[t].simulated[m] = parse_cell(where, "simulated_m", cells[6], true);
    } else if (kind == "top_speed") {
      d.top_speed = parse_cell(where, "speed_mps", cells[2], false);
    } else {
      throw InputError(where + "kind: '" + kind + "' unknown (braking, turning, top_speed)");
    }
  }
  if (!header_seen) throw InputError(path + ": empty file (no CSV header)");
  for (std::size_t t = 0; t < d.turning.size(); ++t) {
    for (int m = 0; m < 4; ++m) {
      if (!seen[t][m]) {
        throw InputError(path + ": turning scenario " + std::to_string(d.turning[t].scenario) +
                         ": metric '" + kTurningMetrics[m] + "' missing");
      }
    }
  }
  if (d.braking.empty() && d.turning.empty()) throw InputError(path + ": no trials");
  if (d.top_speed <= 0.0) throw InputError(path + ": a top_speed row is required");
  return d;
}

std::string format_trial_csv(const TrialData& d) {
  std::ostringstream out;
  out << std::setprecision(9);
  out << "# Manoeuvring trial data (docs/maneuvering.md#csv). Source: " << d.source << "\n";
  out << "kind,scenario,speed_mps,yaw_rate_radps,metric,actual_m,simulated_m\n";
  for (const auto& b : d.braking) {
    out << "braking,," << b.speed << ",,glide," << b.actual << ",";
    if (b.simulated > 0) out << b.simulated;
    out << "\n";
  }
  for (const auto& t : d.turning) {
    for (int m = 0; m < 4; ++m) {
      out << "turning," << t.scenario << ",," << t.yaw_rate << "," << kTurningMetrics[m] << ","
          << t.actual[m] << ",";
      if (t.simulated[m] > 0) out << t.simulated[m];
      out << "\n";
    }
  }
  out << "top_speed,," << d.top_speed << ",,,,\n";
  return out.str();
}

}  // namespace usv
