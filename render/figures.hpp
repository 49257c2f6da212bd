// The paper's figures of any lgsim output folder, drawn by gnuplot (render/figures_*.gp), PNG and SVG,
// and the folder's report (render/report.hpp). render/README.md lists each figure.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lgsim {

enum class OutputKind { Run, Compare, Tune };

/// What an output folder holds: a run (timeseries.csv), a compare (compare.csv), a tuning
/// (convergence.csv or algorithm_comparison.csv). Throws InputError for anything else.
[[nodiscard]] OutputKind outputKind(const std::filesystem::path& dir);

struct FigureOptions {
  /// Non-empty: gnuplot also writes the plotted tables here (`set table`), for the tests.
  std::filesystem::path table_dir;
};

/// Draws every figure of the folder as DIR/<name>.png and DIR/<name>.svg; returns the names, in the order a
/// reader should see them. Throws InputError for a folder that is not lgsim output, std::runtime_error when
/// gnuplot fails (the folder then holds no half-written figure).
std::vector<std::string> drawFigures(const std::filesystem::path& dir, const FigureOptions& options = {});

/// Everything the renderer makes of a folder: plots.png (a run's overview), the figures and DIR/report.html.
/// Returns the report's path.
std::filesystem::path renderFolder(const std::filesystem::path& dir, const FigureOptions& options = {});

}  // namespace lgsim
