// Strict reading of numeric CSV files (usvplot/curves.hpp: CsvTable). A learning curve drawn
// from a half-parsed file is worse than no curve, so every irregularity is refused by line.
#include "usvplot/curves.hpp"

#include "usv/error.hpp"

#include <charconv>
#include <fstream>

namespace usv::plot {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  std::string columns;
  for (const std::string& h : header) columns += (columns.empty() ? "" : ", ") + h;
  throw InputError(path + ":1: no column \"" + name + "\" (the header has: " + columns + ")");
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  CsvTable table;
  table.path = path;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ":1: empty file, expected a header line");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  for (const std::string& cell : split(line)) {
    const std::string name = trim(cell);
    if (name.empty()) {
      throw InputError(path + ":1: column " + std::to_string(table.header.size() + 1) +
                       ": empty column name");
    }
    table.header.push_back(name);
  }
  std::vector<std::string> pending_blank;  // blank lines count only if data follows them
  for (long long number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (trim(line).empty()) {
      pending_blank.push_back(where);
      continue;
    }
    if (!pending_blank.empty()) throw InputError(pending_blank.front() + "empty line");
    const std::vector<std::string> cells = split(line);
    if (cells.size() != table.header.size()) {
      throw InputError(where + std::to_string(cells.size()) + " cells, the header has " +
                       std::to_string(table.header.size()) +
                       (cells.size() < table.header.size() ? " (truncated row?)" : ""));
    }
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string cell = trim(cells[c]);
      const char* first = cell.data();
      const char* last = cell.data() + cell.size();
      if (!cell.empty() && *first == '+') ++first;  // from_chars refuses a plus sign
      const auto [end, error] = std::from_chars(first, last, row[c]);
      if (cell.empty() || error != std::errc{} || end != last) {
        throw InputError(
            where + "column " + std::to_string(c + 1) + " (" + table.header[c] +
            "): " + (cell.empty() ? "empty cell" : "\"" + cell + "\" is not a number"));
      }
    }
    table.rows.push_back(std::move(row));
  }
  if (in.bad()) throw InputError(path + ": read error");
  return table;
}

}  // namespace usv::plot
