// One progress line on stderr for the commands that can run longer than a few seconds (tune, sweep, compare,
// robustness, validate, loads --vary):
// "\r  LABEL done/total  elapsed 12 s  left ~30 s  DETAIL", redrawn in place, ended with a newline when done.
// Shown only when stderr is a terminal, or when the user asks (--progress), so a pipe or a log stays clean.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace lgsim::cli {

/// Whether stderr is a terminal (isatty).
[[nodiscard]] bool stderrIsTerminal();

class ProgressLine {
 public:
  /// `label` names a unit of work ("run", "sample", "iteration"); shown iff `enabled`.
  ProgressLine(std::string label, std::size_t total, bool enabled);
  /// The default for a command: shown on a terminal, or when forced (--progress).
  static bool wanted(bool forced) { return forced || stderrIsTerminal(); }

  /// `done` of the total units are finished; `detail` is appended (e.g. the best fitness so far). The ETA is the
  /// mean time per unit so far times the units left.
  void update(std::size_t done, const std::string& detail = "");
  /// The same with the elapsed wall time given (tune's iterations carry their own clock).
  void update(std::size_t done, double elapsed_s, const std::string& detail);
  /// Blanks the line drawn last (if any), so that a line the command prints on stdout to the same terminal starts
  /// clean; the next update draws it again below.
  void clear();

  /// The line's text (without the leading carriage return), for tests.
  [[nodiscard]] static std::string format(const std::string& label, std::size_t done, std::size_t total,
                                          double elapsed_s, const std::string& detail);

 private:
  std::string label_;
  std::size_t total_;
  bool enabled_;
  std::size_t drawn_ = 0;  ///< length of the line on the terminal (0: none)
  std::chrono::steady_clock::time_point start_;
};

}  // namespace lgsim::cli
