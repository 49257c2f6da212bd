// Where a model's time-series rows go as it runs (issue "Reliability": memory flat in simulated time). The
// model calls row() once per output instant; the scenarios layer streams them to timeseries.csv
// (scenarios/run/timeseries_csv.hpp), tests and in-memory consumers keep them (RowsInMemory).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "models/run_record.hpp"

namespace lgsim {

class OutputSink {
 public:
  virtual ~OutputSink() = default;
  /// Once, before the first row: the model's own columns after the common ones (RunRecord::extra_columns).
  virtual void columns(const std::vector<std::string>& extra_columns) = 0;
  /// One row, in time order.
  virtual void row(const OutputRow& row) = 0;
};

/// Keeps every row (LandingModel::run without a sink puts them in RunRecord::rows).
class RowsInMemory final : public OutputSink {
 public:
  explicit RowsInMemory(std::vector<OutputRow>& rows) : rows_(rows) {}
  void columns(const std::vector<std::string>&) override {}
  void row(const OutputRow& r) override { rows_.push_back(r); }

 private:
  std::vector<OutputRow>& rows_;
};

/// Forgets every row (runs whose summary is all that counts: tuning, sweeps).
class DiscardRows final : public OutputSink {
 public:
  void columns(const std::vector<std::string>&) override {}
  void row(const OutputRow&) override {}
};

}  // namespace lgsim
