// Comparing output files across runs that must agree apart from wall-time figures (determinism, resume).
#pragma once

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

namespace lgsim::test {

/// `text` with the values of the JSON keys `keys` (numbers) replaced by a placeholder, everything else kept.
inline std::string withoutKeys(std::string text, const std::vector<std::string>& keys) {
  for (const std::string& k : keys) {
    const std::regex value("(\"" + k + "\": *)[-+0-9.eE]+");
    EXPECT_TRUE(std::regex_search(text, value)) << "no key " << k << " in\n" << text;
    text = std::regex_replace(text, value, "$1X");
  }
  return text;
}

/// A tuning's convergence.csv without its last column (wall_time_s).
inline std::string withoutLastColumn(const std::string& csv) {
  EXPECT_NE(csv.find("wall_time_s\n"), std::string::npos) << csv;
  std::string out;
  std::size_t pos = 0;
  while (pos < csv.size()) {
    std::size_t eol = csv.find('\n', pos);
    if (eol == std::string::npos) eol = csv.size();
    const std::string line = csv.substr(pos, eol - pos);
    out += line.substr(0, line.rfind(',')) + "\n";
    pos = eol + 1;
  }
  return out;
}

}  // namespace lgsim::test
