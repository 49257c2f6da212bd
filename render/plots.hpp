// Drawing a run's plots with gnuplot (render/run_plots.gp).
#pragma once

#include <filesystem>

namespace lgsim {

/// Draws DIR/plots.png from DIR/timeseries.csv. Throws InputError when the time series is missing,
/// std::runtime_error when gnuplot fails.
void drawRunPlots(const std::filesystem::path& run_dir);

}  // namespace lgsim
