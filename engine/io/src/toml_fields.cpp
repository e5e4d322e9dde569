#include "usv/toml_fields.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace usv {

TomlFields::TomlFields(const toml::table& table, std::string source, std::string path)
    : table_(table), source_(std::move(source)), path_(std::move(path)) {}

std::string TomlFields::where(const toml::node* node) const {
  const toml::node* located = node != nullptr ? node : &table_;
  const toml::source_region& region = located->source();
  // a node merged in from elsewhere (a --set override) names where it came from
  const std::string& file = region.path && !region.path->empty() ? *region.path : source_;
  if (region.begin.line == 0) return file + ": ";
  return file + ":" + std::to_string(region.begin.line) + ": ";
}

std::string TomlFields::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string TomlFields::locate(std::string_view key) const {
  return where(table_.get(key)) + key_path(key);
}

void TomlFields::fail(std::string_view key, const std::string& rule) const {
  throw InputError(locate(key) + ": " + rule);
}

const toml::node* TomlFields::get(std::string_view key) {
  used_.emplace(key);
  return table_.get(key);
}

bool TomlFields::has(std::string_view key) const { return table_.contains(key); }

static std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

double TomlFields::number(std::string_view key, double min, double max) {
  const toml::node* node = get(key);
  if (node == nullptr) fail(key, "missing (required number)");
  double value = 0;
  if (const auto* f = node->as_floating_point()) {
    value = f->get();
  } else if (const auto* i = node->as_integer()) {
    value = static_cast<double>(i->get());
  } else {
    fail(key,
         "expected a number, got " +
             std::string(toml::impl::node_type_friendly_names[static_cast<int>(node->type())]));
  }
  if (!std::isfinite(value)) fail(key, "must be finite, got " + format_number(value));
  if (value < min || value > max) {
    fail(key, "value " + format_number(value) + " out of range [" + format_number(min) + ", " +
                  format_number(max) + "]");
  }
  return value;
}

double TomlFields::number_or(std::string_view key, double fallback, double min, double max) {
  if (!has(key)) {
    used_.emplace(key);
    return fallback;
  }
  return number(key, min, max);
}

long long TomlFields::integer(std::string_view key, long long min, long long max) {
  const toml::node* node = get(key);
  if (node == nullptr) fail(key, "missing (required integer)");
  const auto* i = node->as_integer();
  if (i == nullptr) fail(key, "expected an integer");
  const long long value = i->get();
  if (value < min || value > max) {
    fail(key, "value " + std::to_string(value) + " out of range [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
  }
  return value;
}

long long TomlFields::integer_or(std::string_view key, long long fallback, long long min,
                                 long long max) {
  if (!has(key)) {
    used_.emplace(key);
    return fallback;
  }
  return integer(key, min, max);
}

std::string TomlFields::string(std::string_view key) {
  const toml::node* node = get(key);
  if (node == nullptr) fail(key, "missing (required string)");
  const auto* s = node->as_string();
  if (s == nullptr) fail(key, "expected a string");
  return s->get();
}

std::string TomlFields::string_or(std::string_view key, std::string fallback) {
  if (!has(key)) {
    used_.emplace(key);
    return fallback;
  }
  return string(key);
}

bool TomlFields::boolean_or(std::string_view key, bool fallback) {
  const toml::node* node = get(key);
  if (node == nullptr) return fallback;
  const auto* b = node->as_boolean();
  if (b == nullptr) fail(key, "expected true or false");
  return b->get();
}

TomlFields TomlFields::table(std::string_view key) {
  const toml::node* node = get(key);
  if (node == nullptr) fail(key, "missing (required table [" + key_path(key) + "])");
  const auto* t = node->as_table();
  if (t == nullptr) fail(key, "expected a table");
  return TomlFields(*t, source_, key_path(key));
}

void TomlFields::finish() const {
  for (const auto& [key, node] : table_) {
    if (used_.find(key.str()) == used_.end()) {
      throw InputError(where(&node) + key_path(key.str()) + ": unknown key");
    }
  }
}

toml::table parse_toml(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& error) {
    const auto& begin = error.source().begin;
    throw InputError(source + ":" + std::to_string(begin.line) + ":" +
                     std::to_string(begin.column) +
                     ": TOML syntax error: " + std::string(error.description()));
  }
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return buffer.str();
}

void write_text_file_atomic(const std::string& path, const std::string& text) {
  write_file_atomic(path, text);
}

}  // namespace usv

namespace usv {

std::vector<double> TomlFields::number_list(std::string_view key, double min, double max) {
  const toml::node* node = get(key);
  if (node == nullptr) fail(key, "missing (required array of numbers)");
  const auto* array = node->as_array();
  if (array == nullptr || array->empty()) fail(key, "expected a non-empty array of numbers");
  std::vector<double> values;
  for (const toml::node& item : *array) {
    double value = 0;
    if (const auto* f = item.as_floating_point()) {
      value = f->get();
    } else if (const auto* i = item.as_integer()) {
      value = static_cast<double>(i->get());
    } else {
      fail(key, "element " + std::to_string(values.size()) + " is not a number");
    }
    if (!std::isfinite(value) || value < min || value > max) {
      fail(key, "element " + std::to_string(values.size()) + " = " + format_number(value) +
                    " out of range [" + format_number(min) + ", " + format_number(max) + "]");
    }
    values.push_back(value);
  }
  return values;
}

}  // namespace usv

namespace usv {

std::vector<TomlFields> TomlFields::table_array(std::string_view key) {
  std::vector<TomlFields> tables;
  const toml::node* node = get(key);
  if (node == nullptr) return tables;
  const auto* array = node->as_array();
  if (array == nullptr) fail(key, "expected an array of tables [[" + key_path(key) + "]]");
  for (std::size_t i = 0; i < array->size(); ++i) {
    const auto* t = array->get(i)->as_table();
    if (t == nullptr) fail(key, "element " + std::to_string(i) + " is not a table");
    tables.emplace_back(*t, source_, key_path(key) + "[" + std::to_string(i) + "]");
  }
  return tables;
}

bool TomlFields::has_table(std::string_view key) const {
  const toml::node* node = table_.get(key);
  return node != nullptr && node->is_table();
}

}  // namespace usv

namespace usv {

std::pair<double, double> TomlFields::range_or(std::string_view key,
                                               std::pair<double, double> fallback, double lo,
                                               double hi) {
  const toml::node* node = get(key);
  if (node == nullptr) return fallback;
  if (node->as_array() == nullptr) {
    const double value = number(key, lo, hi);
    return {value, value};
  }
  const std::vector<double> values = number_list(key, lo, hi);
  if (values.size() != 2) fail(key, "expected a number or a range [min, max]");
  if (values[0] > values[1]) {
    fail(key, "range [" + format_number(values[0]) + ", " + format_number(values[1]) +
                  "]: min must not exceed max");
  }
  return {values[0], values[1]};
}

std::pair<long long, long long> TomlFields::integer_range_or(
    std::string_view key, std::pair<long long, long long> fallback, long long lo, long long hi) {
  const toml::node* node = get(key);
  if (node == nullptr) return fallback;
  const auto* array = node->as_array();
  if (array == nullptr) {
    const long long value = integer(key, lo, hi);
    return {value, value};
  }
  if (array->size() != 2 || !array->get(0)->is_integer() || !array->get(1)->is_integer()) {
    fail(key, "expected an integer or a range [min, max] of integers");
  }
  const long long a = array->get(0)->as_integer()->get(), b = array->get(1)->as_integer()->get();
  if (a < lo || b > hi || a > hi || b < lo) {
    fail(key, "range [" + std::to_string(a) + ", " + std::to_string(b) + "] out of [" +
                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  if (a > b) {
    fail(key,
         "range [" + std::to_string(a) + ", " + std::to_string(b) + "]: min must not exceed max");
  }
  return {a, b};
}

}  // namespace usv

namespace usv {

std::vector<std::vector<double>> TomlFields::row_list(std::string_view key, std::size_t width,
                                                      std::size_t min_count, double min, double max,
                                                      std::string_view row_name) {
  const std::string shape = std::string(row_name) + "s";
  const toml::node* node = get(key);
  if (node == nullptr) fail(key, "missing (required array of " + shape + ")");
  const auto* array = node->as_array();
  if (array == nullptr) fail(key, "expected an array of " + shape);
  std::vector<std::vector<double>> rows;
  for (const toml::node& item : *array) {
    const std::string name = "row " + std::to_string(rows.size());
    const auto* row = item.as_array();
    if (row == nullptr || row->size() != width) {
      fail(key, name + " is not " + std::string(row_name));
    }
    std::vector<double> values(width);
    for (std::size_t k = 0; k < width; ++k) {
      const toml::node& c = *row->get(k);
      if (const auto* f = c.as_floating_point()) {
        values[k] = f->get();
      } else if (const auto* i = c.as_integer()) {
        values[k] = static_cast<double>(i->get());
      } else {
        fail(key, name + " has an entry that is not a number");
      }
      if (!std::isfinite(values[k]) || values[k] < min || values[k] > max) {
        fail(key, name + " entry " + std::to_string(k) + " = " + format_number(values[k]) +
                      " out of range [" + format_number(min) + ", " + format_number(max) + "]");
      }
    }
    rows.push_back(std::move(values));
  }
  if (rows.size() < min_count) {
    fail(key, "has " + std::to_string(rows.size()) + " rows, at least " +
                  std::to_string(min_count) + " needed");
  }
  return rows;
}

std::vector<std::pair<double, double>> TomlFields::point_list(std::string_view key,
                                                              std::size_t min_count, double min,
                                                              double max) {
  std::vector<std::pair<double, double>> points;
  for (const std::vector<double>& row : row_list(key, 2, min_count, min, max, "a point [x, y]")) {
    points.emplace_back(row[0], row[1]);
  }
  return points;
}

}  // namespace usv
