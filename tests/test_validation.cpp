// lgsim validate (issue 11): the multibody model against the reduced model, as a command with pass/fail. The
// shipped tolerances must pass on the shipped braking set; a tolerance tighter than a known physical gap must fail
// with exit 3 and name the comparison; the tolerances file is read strictly; the bracketing column (the reduced
// model re-run with the measured loaded radius and braking attitude) is the explanation the README gives for the
// mixed runway's gap, and must close it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>

#include "gear_dynamics/errors.hpp"
#include "scenarios/io/validation_tolerances_file.hpp"
#include "scenarios/run/validation.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

const std::string kSource(LGSIM_SOURCE_DIR);

std::string shipped(const std::string& s) { return kSource + "/scenarios/" + s + ".yaml"; }

// The default set (5 scenarios x oracle and constant pressure: 10 multibody and 20 reduced runs, 20-40 s of one
// core) passes with the shipped tolerances, and the files hold a row per case and comparison.
TEST(ValidateCommand, DefaultSetPassesWithTheShippedTolerances) {
  test::TempDir dir;
  // (The 3D check, the same command without --skip-3d, is held by tests/test_multibody3d.cpp at lower cost.)
  const test::CliOutcome o = test::runLgsim("validate --skip-3d --out " + (dir / "v").string());
  EXPECT_EQ(o.exit_code, 0) << o.output;
  const std::string csv = test::readText(dir / "v" / "validation.csv");
  const std::size_t lines = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_EQ(lines, 1 + 10 * validationComparisons().size());
  // No failing `pass` cell (it follows tolerance_kind) and no failed run.
  EXPECT_FALSE(std::regex_search(csv, std::regex(",(relative|absolute),false,"))) << csv;
  EXPECT_FALSE(std::regex_search(csv, std::regex(",,,,,,,false,"))) << csv;
  EXPECT_NE(test::readText(dir / "v" / "validation.md").find("Every comparison passes"), std::string::npos);
}

// The dry runway's stop distance differs by about 1.5 % (braking attitude, loaded radius): a 0.1 % tolerance fails.
TEST(ValidateCommand, ToleranceTighterThanAKnownGapFailsWithExitThreeAndNamesIt) {
  test::TempDir dir;
  std::string text = test::readText(kSource + "/scenarios/validation/tolerances.yaml");
  text = std::regex_replace(text, std::regex("(stop_distance:\n  relative_tolerance: )[0-9.]+"), "$010.001");
  const std::string file = dir.write("tight.yaml", text);
  const test::CliOutcome o =
      test::runLgsim("validate " + shipped("dry") + " --controller oracle --tolerances " + file + " --out " +
                     (dir / "v").string());
  EXPECT_EQ(o.exit_code, 3) << o.output;
  EXPECT_NE(o.output.find("FAIL: stop_distance_m"), std::string::npos) << o.output;
  EXPECT_NE(test::readText(dir / "v" / "validation.md").find("**FAIL**"), std::string::npos);
}

// A touchdown file has no reduced run (the reduced model starts on the ground): validate leaves that comparison out
// and says so, the 3D check still takes it; with --skip-3d nothing is left, which is bad input (exit 2), and no
// output folder is written.
TEST(ValidateCommand, ATouchdownFileSkipsTheReducedComparisonAndAloneWithSkip3dIsBadInput) {
  test::TempDir dir;
  const test::CliOutcome alone =
      test::runLgsim("validate " + shipped("touchdown_dry") + " --skip-3d --out " + (dir / "none").string());
  EXPECT_EQ(alone.exit_code, 2) << alone.output;
  EXPECT_NE(alone.output.find("nothing to compare"), std::string::npos) << alone.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "none"));
  // With a dry ground start beside it, the touchdown is named as skipped and the dry case is compared alone.
  const test::CliOutcome both = test::runLgsim("validate " + shipped("dry") + " " + shipped("touchdown_dry") +
                                               " --controller oracle --skip-3d --out " + (dir / "v").string());
  EXPECT_EQ(both.exit_code, 0) << both.output;
  EXPECT_NE(both.output.find("touchdown_dry.yaml: a touchdown start, not compared with the reduced model"),
            std::string::npos)
      << both.output;
  const std::string csv = test::readText(dir / "v" / "validation.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), std::ptrdiff_t(1 + validationComparisons().size()));
  EXPECT_EQ(csv.find("touchdown"), std::string::npos);
}

TEST(ValidateTolerancesFile, UnknownKeyIsBadInputNamingFileLineAndKey) {
  test::TempDir dir;
  std::string text = test::readText(kSource + "/scenarios/validation/tolerances.yaml");
  text = std::regex_replace(text, std::regex("stop_time:\n"), "stop_time:\n  relative_tolerence: 0.1\n");
  const std::string file = dir.write("typo.yaml", text);
  EXPECT_THROW((void)loadValidationTolerances(file), InputError);
  const test::CliOutcome o = test::runLgsim("validate " + shipped("dry") + " --tolerances " + file + " --out " +
                                            (dir / "v").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_TRUE(std::regex_search(o.output, std::regex("typo\\.yaml:[0-9]+.*stop_time\\.relative_tolerence")))
      << o.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "v"));  // nothing ran, nothing written
}

TEST(ValidateTolerancesFile, EveryComparisonHasAToleranceAndAReason) {
  const ValidationTolerances t = loadValidationTolerances(shippedValidationTolerancesFile());
  for (const ValidationComparison& k : validationComparisons()) {
    ASSERT_TRUE(t.count(k.key)) << k.key;
    EXPECT_FALSE(t.at(k.key).reason.empty()) << k.key;
  }
}

// The mixed runway with the oracle (README: +2.4 % before the runway-position fix): the reduced model re-run with the
// multibody run's measured attitude stops no shorter than the multibody model, the nominal reduced model no longer
// (the bracketing of test_multibody_vs_reduced.cpp, computed by validateCase).
TEST(ValidateCase, MeasuredAttitudeBracketsTheMixedRunwayStopDistance) {
  Scenario reduced = test::landingOn("mixed", "reduced");
  reduced.setup.reduced.tire_relaxation = true;
  const Scenario multibody = test::landingOn("mixed", "multibody");
  const ValidationCase c =
      validateCase("oracle", reduced, multibody, loadValidationTolerances(shippedValidationTolerancesFile()));
  ASSERT_TRUE(c.error.empty()) << c.error;
  EXPECT_GT(c.attitude.pitch_down_rad, 0.0);
  EXPECT_GT(c.attitude.rows, 100);
  const ValidationRow& s = c.rows.front();
  ASSERT_EQ(s.comparison, "stop_distance_m");
  EXPECT_GE(s.multibody, s.reduced);
  EXPECT_LE(s.multibody, s.reduced_attitude);
  EXPECT_TRUE(s.gap_closed);
  EXPECT_TRUE(c.rows.back().pass);  // stop_distance_bracketed_m
}

}  // namespace
}  // namespace lgsim
