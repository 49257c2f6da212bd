// timeseries.csv, written row by row as the model runs (issue "Reliability": memory flat in simulated time).
// The rows go to FILE.tmp; commit() renames it to FILE, and a sink destroyed without commit() (a failed run)
// removes it, so a failed run never leaves a time series that looks complete.
#pragma once

#include <filesystem>
#include <fstream>
#include <iosfwd>
#include <string>
#include <vector>

#include "models/output_sink.hpp"

namespace lgsim {

/// The header line and one row of timeseries.csv (the one format; full precision, 9 digits).
void writeTimeseriesHeader(std::ostream& out, const std::vector<std::string>& extra_columns);
void writeTimeseriesRow(std::ostream& out, const OutputRow& row);

class TimeseriesCsvSink final : public OutputSink {
 public:
  /// Opens `path`.tmp (std::runtime_error when it cannot).
  explicit TimeseriesCsvSink(std::filesystem::path path);
  TimeseriesCsvSink(const TimeseriesCsvSink&) = delete;
  TimeseriesCsvSink& operator=(const TimeseriesCsvSink&) = delete;
  ~TimeseriesCsvSink() override;

  void columns(const std::vector<std::string>& extra_columns) override;
  void row(const OutputRow& row) override;
  /// Flushes, closes and renames FILE.tmp to FILE (std::runtime_error when the disk refused a write).
  void commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool header_written_ = false, committed_ = false;
};

}  // namespace lgsim
