// A landing scenario: what a scenario file (scenarios/*.yaml) describes, loaded and checked
// (scenarios/io/scenario_file.hpp). It is the model's setup, the brake system's spec and which model runs.
// The schema is documented in the README ("Writing a scenario").
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "controller/brake_system.hpp"
#include "models/landing_setup.hpp"

namespace lgsim {

struct Scenario {
  std::string name;                 ///< a plain file name: the default output folder is results/<name>
  std::string file;                 ///< the scenario file, for messages
  std::string aircraft_file;        ///< resolved path
  /// Every file the loader read for this scenario (the scenario file, its aircraft file, a gains file, wherever it
  /// was named: the file, a --set override), absolute and lexically normal, each once, in the order read. A
  /// command that must tell an edited input from the one it started with (a checkpoint) fingerprints them all:
  /// the scenario file alone says nothing of the files it names.
  std::vector<std::string> input_files;
  std::string model = "reduced";    ///< one of modelNames()
  LandingSetup setup;               ///< what the model runs (its aircraft is the plant)
  BrakeSystemSpec brakes;           ///< the anti-skid brake system (its nominal valve is the aircraft file's)

  /// The speed at which a landing counts as stopped (spec 8: v_off), or the end speed if that is higher.
  [[nodiscard]] double stopSpeed() const { return std::max(setup.end.speed_mps, brakes.anti_skid.off_speed_mps); }
};

}  // namespace lgsim
