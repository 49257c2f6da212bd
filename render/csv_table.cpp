#include "render/csv_table.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "gear_dynamics/errors.hpp"

namespace lgsim {

namespace {
// Comma-separated cells; a cell in double quotes may hold commas, and "" in it is one quote (RFC 4180).
std::vector<std::string> splitLine(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}
}  // namespace

std::optional<std::size_t> CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const auto c = column(name);
  if (!c) throw std::runtime_error("CSV: no column '" + name + "'");
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) {
    double v = std::numeric_limits<double>::quiet_NaN();
    if (*c < r.size()) {
      try {
        std::size_t used = 0;
        v = std::stod(r[*c], &used);
        if (used != r[*c].size()) v = std::numeric_limits<double>::quiet_NaN();
      } catch (const std::exception&) {
      }
    }
    out.push_back(v);
  }
  return out;
}

CsvTable readCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open file");
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw InputError(file.string() + ": empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  t.header = splitLine(line);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    t.rows.push_back(splitLine(line));
  }
  return t;
}

}  // namespace lgsim
