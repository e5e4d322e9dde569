#pragma once
/// @file toml_fields.hpp
/// Strict reading of TOML tables: every key must be known, present (unless optional), of the
/// right type and in range. Errors name "<source>:<line>: <path>.<key>: <rule>" so a user can go
/// straight to the line.

#include <toml++/toml.h>

#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace usv {

class TomlFields {
 public:
  TomlFields(const toml::table& table, std::string source, std::string path);

  /// A required number in [min, max]; integers are accepted for real-valued keys.
  double number(std::string_view key, double min, double max);
  /// An optional number; `fallback` when the key is absent.
  double number_or(std::string_view key, double fallback, double min, double max);
  /// A required non-empty array of numbers, each in [min, max].
  std::vector<double> number_list(std::string_view key, double min, double max);
  /// A required array of at least `min_count` points [x, y], each coordinate in [min, max]
  /// (polygon vertices, docs/chart-format.md).
  /// A required array of at least `min_count` rows of `width` numbers, each in [min, max];
  /// `row_name` says what a row is in messages, e.g. "a waypoint [t, x, y]".
  std::vector<std::vector<double>> row_list(std::string_view key, std::size_t width,
                                            std::size_t min_count, double min, double max,
                                            std::string_view row_name);
  std::vector<std::pair<double, double>> point_list(std::string_view key, std::size_t min_count,
                                                    double min, double max);
  /// An optional range: one number (min = max) or an array [min, max] with min <= max, each
  /// in [lo, hi]; `fallback` when the key is absent.
  std::pair<double, double> range_or(std::string_view key, std::pair<double, double> fallback,
                                     double lo, double hi);
  /// The same for integers.
  std::pair<long long, long long> integer_range_or(std::string_view key,
                                                   std::pair<long long, long long> fallback,
                                                   long long lo, long long hi);
  long long integer(std::string_view key, long long min, long long max);
  long long integer_or(std::string_view key, long long fallback, long long min, long long max);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, std::string fallback);
  bool boolean_or(std::string_view key, bool fallback);
  bool has(std::string_view key) const;
  /// A required sub-table.
  TomlFields table(std::string_view key);
  /// An optional array of tables ([[key]]); empty when absent.
  std::vector<TomlFields> table_array(std::string_view key);
  /// An optional sub-table; nullopt-like: returns false when absent.
  bool has_table(std::string_view key) const;
  /// Rejects every key that no accessor asked for.
  void finish() const;

  /// "<source>:<line>: " for a node, "<source>: " when the line is unknown.
  std::string where(const toml::node* node) const;
  /// "<source>:<line>: <path>.<key>", the prefix of fail()'s message, for a check made later
  /// by a reader of what the key names (a policy file's contract, say).
  std::string locate(std::string_view key) const;
  /// Throws InputError at `key` (or at the table when the key is absent).
  [[noreturn]] void fail(std::string_view key, const std::string& rule) const;

  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }

 private:
  const toml::node* get(std::string_view key);
  std::string key_path(std::string_view key) const;

  const toml::table& table_;
  std::string source_;
  std::string path_;
  std::set<std::string, std::less<>> used_;
};

/// Parses TOML text; a syntax error becomes InputError "<source>:<line>:<column>: ...".
toml::table parse_toml(const std::string& text, const std::string& source);

/// Reads a whole file; throws InputError if it cannot be opened.
std::string read_text_file(const std::string& path);

/// Writes `text` to `path` atomically: a temporary file in the same folder, flushed, renamed.
void write_text_file_atomic(const std::string& path, const std::string& text);

}  // namespace usv
