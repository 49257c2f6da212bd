// A CSV file with a header line, read by the renderer (timeseries.csv, compare.csv, convergence.csv).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lgsim {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< cells as written

  /// Index of a column, or nullopt.
  [[nodiscard]] std::optional<std::size_t> column(const std::string& name) const;
  /// A column as numbers (a cell that is not a number is NaN). Throws std::runtime_error when absent.
  [[nodiscard]] std::vector<double> numbers(const std::string& name) const;
};

/// Reads a CSV file (comma-separated, RFC 4180 quotes). Throws InputError when it cannot be read.
[[nodiscard]] CsvTable readCsv(const std::filesystem::path& file);

}  // namespace lgsim
