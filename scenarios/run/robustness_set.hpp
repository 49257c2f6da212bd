// The robustness set of spec section 11 as a sampler: what differs between a design model and a real aircraft
// (plant valve, plant brake torque gain, wheel-speed sensor and the nose-wheel ground-speed reference, mass, CG
// height, runway friction peaks and layout, initial speed). Pure and seeded: sample i draws from its own stream
// (SweepRandom(seed, i)), so a sample depends on (seed, i) only, never on the thread count or the sample count.
// A sample is a list of `--set` overrides (key=value) that the caller's loader applies to a scenario file, so
// each sample is also a plain `lgsim run SCENARIO --set ...` command line. The controller keeps its nominal
// models (valve copy, Kb, r, Jw): only plant keys are drawn.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/run/sweep.hpp"

namespace lgsim {

/// A closed interval a draw lies in.
struct RobustnessRange {
  double lo = 0.0;
  double hi = 0.0;
};

/// Spec 11's bounds (uniform draws) and fixed values.
struct RobustnessSetBounds {
  RobustnessRange valve_delay_s{0.003, 0.010};
  RobustnessRange valve_lag_s{0.010, 0.030};
  RobustnessRange valve_rate_limit_MPa_per_s{250.0, 500.0};
  RobustnessRange torque_gain_scale{0.8, 1.2};          ///< plant Kb / nominal Kb [-]
  RobustnessRange sensor_latency_s{0.0, 0.002};
  RobustnessRange aircraft_mass_kg{12000.0, 15000.0};
  RobustnessRange cg_height_offset_m{-0.1, 0.1};
  RobustnessRange D_scale{0.85, 1.15};                  ///< each runway segment's peak D, scaled [-]
  RobustnessRange initial_speed_mps{62.0, 82.0};
  double wheel_speed_noise_radps = 0.2;                 ///< sigma of the wheel-speed noise
  double wheel_speed_quantum_radps = 0.05;
};
[[nodiscard]] const RobustnessSetBounds& robustnessSetBounds();

/// The runway layouts, in equal shares (sample i gets layout i mod 4): dry, wet, ice and "mixed", the distance
/// layout of scenarios/paper_mixed_runway.yaml (dry from 0 m, wet from 300 m, ice from 450 m).
[[nodiscard]] const std::vector<std::string>& robustnessLayoutNames();
/// At most this many runway segments per layout (the D_scale columns).
inline constexpr std::size_t kRobustnessMaxSegments = 3;

/// One sample's draws, as numbers.
struct RobustnessDraw {
  std::size_t index = 0;
  double valve_delay_s = 0.0;
  double valve_lag_s = 0.0;
  double valve_rate_limit_MPa_per_s = 0.0;
  double torque_gain_scale = 1.0;
  double sensor_latency_s = 0.0;
  unsigned long sensor_seed = 0;  ///< the sensor noise's own seed, < 2^31
  double aircraft_mass_kg = 0.0;
  double cg_height_offset_m = 0.0;
  std::string layout;             ///< one of robustnessLayoutNames()
  std::vector<double> D_scale;    ///< one per segment of the layout
  double initial_speed_mps = 0.0;
};

/// Sample `index` of the set for `seed` (its own stream: SweepRandom(seed, index)).
[[nodiscard]] RobustnessDraw drawRobustness(std::uint64_t seed, std::size_t index);
/// The same, from a stream the caller owns (the sweep draws its --vary keys after these from the same stream).
[[nodiscard]] RobustnessDraw drawRobustness(SweepRandom& random, std::size_t index);

/// The value columns of a draw, in the order of robustnessColumns() ("" for a segment the layout lacks).
[[nodiscard]] std::vector<std::string> robustnessValues(const RobustnessDraw& d);
/// The draw as `--set` overrides (key=value): numbers in their shortest round-trip form, so the loaded
/// scenario holds exactly the drawn values.
[[nodiscard]] std::vector<std::string> robustnessOverrides(const RobustnessDraw& d);

/// Samples 0..count-1 of the set for `seed`, as sweep samples (values and overrides).
[[nodiscard]] std::vector<SweepSample> drawRobustnessSamples(std::uint64_t seed, std::size_t count);

}  // namespace lgsim
