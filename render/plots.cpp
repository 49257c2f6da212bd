#include "render/plots.hpp"

#include "gear_dynamics/errors.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace lgsim {

namespace {
// Single-quoted for the shell; gnuplot's own string is double-quoted inside -e.
std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

void drawRunPlots(const std::filesystem::path& run_dir) {
  if (!std::filesystem::exists(run_dir / "timeseries.csv"))
    throw InputError(run_dir.string() + ": no timeseries.csv to plot (run `lgsim run` first)");
  const std::string dir = std::filesystem::absolute(run_dir).string();
  if (dir.find('\'') != std::string::npos || dir.find('"') != std::string::npos)
    throw std::runtime_error("plot: the folder name must not contain quotes");
  const std::string script = std::string(LGSIM_SOURCE_DIR) + "/render/run_plots.gp";
  const std::string cmd = "gnuplot -e " + shellQuote("dir='" + dir + "'") + " " + shellQuote(script) + " 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gnuplot failed to draw " + dir + "/plots.png");
}

}  // namespace lgsim
