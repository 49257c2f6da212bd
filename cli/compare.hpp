// `lgsim compare SCENARIO... --controllers adrc,pbm,... [--controller-file F]... [--model reduced|multibody] [--out DIR]`:
// runs each controller on each scenario and writes one table (DIR/compare.csv, DIR/compare.md), also
// printed: the table a user looks at to choose a controller; and each run's timeseries.csv and summary.json
// in DIR/<scenario>__<controller>/ (compareRunFolderName), which the overlays of --plot read.
#pragma once

#include <string>
#include <vector>

namespace lgsim::cli {

struct CompareOptions {
  std::vector<std::string> scenarios;
  std::string controllers = "adrc,adrc_torque,ladrc,pbm,pid,bang_bang,none,oracle";  ///< comma-separated
  std::vector<std::string> controller_files;  ///< --controller-file: one more column each, named after the file
  std::string model;                       ///< empty: each scenario's own
  std::string out_dir = "results/compare";
  std::vector<std::string> overrides;      ///< --set, applied to every scenario
  bool plot = false;                       ///< --plot: overlay figures and DIR/report.html
  bool progress = false;                   ///< --progress: the progress line also when stderr is not a terminal
};

/// Throws InputError for bad input (unknown controller, scenario file errors).
int commandCompare(const CompareOptions& options);

}  // namespace lgsim::cli
