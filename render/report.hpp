// DIR/report.html: one self-contained page (no network) with the summary table, the figures (SVG inlined),
// zoomable time plots (uPlot, inlined from the build tree) and an animated side view drawn from the run's
// own time series. Written from render/web/report.html with render/web/report.{js,css} inlined.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/figures.hpp"

namespace lgsim {

/// The runs of one scenario in a compare folder, in compare.csv's order.
struct CompareGroup {
  std::string scenario;
  std::vector<std::string> controllers;
  std::vector<std::string> folders;  ///< sub-folders of the compare folder (compareRunFolderName)
};

/// A compare folder's runs grouped by scenario (runs without a sub-folder are left out).
[[nodiscard]] std::vector<CompareGroup> compareGroups(const std::filesystem::path& dir);

/// Writes DIR/report.html (through a temporary name); `figures` are the names drawFigures returned (their
/// DIR/<name>.svg are inlined). Returns its path.
std::filesystem::path writeReport(const std::filesystem::path& dir, OutputKind kind,
                                  const std::vector<std::string>& figures);

}  // namespace lgsim
