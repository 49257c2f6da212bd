#include "cli/progress.hpp"

#include <unistd.h>

#include <iomanip>
#include <iostream>
#include <sstream>

namespace lgsim::cli {

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) != 0; }

ProgressLine::ProgressLine(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), start_(std::chrono::steady_clock::now()) {}

std::string ProgressLine::format(const std::string& label, std::size_t done, std::size_t total, double elapsed_s,
                                 const std::string& detail) {
  std::ostringstream s;
  s << "  " << label << " " << done << "/" << total << "  elapsed " << std::fixed << std::setprecision(0) << elapsed_s
    << " s";
  if (done > 0 && done < total)
    s << "  left ~" << elapsed_s / static_cast<double>(done) * static_cast<double>(total - done) << " s";
  if (!detail.empty()) s << "  " << detail;
  return s.str();
}

void ProgressLine::update(std::size_t done, const std::string& detail) {
  update(done, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(), detail);
}

void ProgressLine::update(std::size_t done, double elapsed_s, const std::string& detail) {
  if (!enabled_) return;
  // Trailing blanks clear what a longer earlier line left on the terminal.
  const std::string text = format(label_, done, total_, elapsed_s, detail);
  std::cerr << "\r" << text << "   " << std::flush;
  drawn_ = text.size() + 3;
  if (done >= total_) {
    std::cerr << "\n" << std::flush;
    drawn_ = 0;
  }
}

void ProgressLine::clear() {
  if (!enabled_ || drawn_ == 0) return;
  std::cerr << "\r" << std::string(drawn_, ' ') << "\r" << std::flush;
  drawn_ = 0;
}

}  // namespace lgsim::cli
