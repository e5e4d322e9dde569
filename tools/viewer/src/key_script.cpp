// The key-script reader (usvviewer/key_script.hpp).
#include "usvviewer/key_script.hpp"

#include "usv/error.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace usv::viewer {
namespace {

std::string key_list() {
  std::string names;
  for (int k = 0; k < kNumKeys; ++k) {
    names += (k == 0 ? "" : ", ") + std::string(key_name(static_cast<Key>(k)));
  }
  return names;
}

// A whole field as a finite number, or NaN (a NUL byte inside the field ends strtod's string,
// not the field).
double parse_time(const std::string& field) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  if (errno != 0 || end == field.c_str() || end != field.c_str() + field.size() ||
      !std::isfinite(value)) {
    return NAN;
  }
  return value;
}

}  // namespace

std::vector<KeyEvent> parse_key_script(const std::string& text, const std::string& source) {
  std::vector<KeyEvent> events;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  double previous = 0;
  while (std::getline(lines, line)) {
    ++number;
    const std::string where = source + ":" + std::to_string(number) + ": ";
    // fields of the line before any comment
    const std::size_t hash = line.find('#');
    std::istringstream words(hash == std::string::npos ? line : line.substr(0, hash));
    std::vector<std::string> fields;
    for (std::string word; words >> word;) fields.push_back(word);
    if (fields.empty()) continue;
    if (fields.size() != 3) {
      throw InputError(where + "expected \"<sim_time_s> <key> down|up\", got " +
                       std::to_string(fields.size()) + " fields");
    }
    KeyEvent e;
    e.sim_time = parse_time(fields[0]);
    if (!(e.sim_time >= 0)) {
      throw InputError(where + "time: \"" + fields[0] + "\" is not a finite number >= 0");
    }
    if (e.sim_time < previous) {
      throw InputError(where + "time: " + fields[0] + " is before the previous event's " +
                       std::to_string(previous) + " (times never decrease)");
    }
    previous = e.sim_time;
    const std::optional<Key> key = parse_key(fields[1]);
    if (!key) {
      throw InputError(where + "key: unknown key \"" + fields[1] + "\" (one of " + key_list() +
                       ")");
    }
    e.key = *key;
    if (fields[2] != "down" && fields[2] != "up") {
      throw InputError(where + "state: \"" + fields[2] + "\" is neither down nor up");
    }
    e.down = fields[2] == "down";
    events.push_back(e);
  }
  return events;
}

std::vector<KeyEvent> read_key_script(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the key script");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_key_script(text.str(), path);
}

}  // namespace usv::viewer
