#include "scenarios/run/robustness_set.hpp"

#include <utility>

#include "gear_dynamics/pacejka.hpp"

namespace lgsim {

namespace {

struct Layout {
  const char* name;
  std::vector<std::pair<double, const char*>> segments;  // from_m, named condition
};

const std::vector<Layout>& layouts() {
  static const std::vector<Layout> l = {
      {"dry", {{0.0, "dry"}}},
      {"wet", {{0.0, "wet"}}},
      {"ice", {{0.0, "ice"}}},
      {"mixed", {{0.0, "dry"}, {300.0, "wet"}, {450.0, "ice"}}},  // scenarios/paper_mixed_runway.yaml
  };
  return l;
}

double draw(SweepRandom& r, const RobustnessRange& range) { return r.uniform(range.lo, range.hi); }

}  // namespace

const RobustnessSetBounds& robustnessSetBounds() {
  static const RobustnessSetBounds b;
  return b;
}

const std::vector<std::string>& robustnessLayoutNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& l : layouts()) n.emplace_back(l.name);
    return n;
  }();
  return names;
}

RobustnessDraw drawRobustness(SweepRandom& r, std::size_t index) {
  // The order of the draws is the stream's contract: changing it changes every sample of every seed.
  const RobustnessSetBounds& b = robustnessSetBounds();
  RobustnessDraw d;
  d.index = index;
  d.valve_delay_s = draw(r, b.valve_delay_s);
  d.valve_lag_s = draw(r, b.valve_lag_s);
  d.valve_rate_limit_MPa_per_s = draw(r, b.valve_rate_limit_MPa_per_s);
  d.torque_gain_scale = draw(r, b.torque_gain_scale);
  d.sensor_latency_s = draw(r, b.sensor_latency_s);
  d.sensor_seed = static_cast<unsigned long>(r.bits() % 2147483648ull);
  d.aircraft_mass_kg = draw(r, b.aircraft_mass_kg);
  d.cg_height_offset_m = draw(r, b.cg_height_offset_m);
  // Equal shares of the layouts by index, not by a draw: every block of four samples holds each once.
  const Layout& layout = layouts()[index % layouts().size()];
  d.layout = layout.name;
  for (std::size_t k = 0; k < kRobustnessMaxSegments; ++k) {
    const double scale = draw(r, b.D_scale);  // always drawn, so the stream does not depend on the layout
    if (k < layout.segments.size()) d.D_scale.push_back(scale);
  }
  d.initial_speed_mps = draw(r, b.initial_speed_mps);
  return d;
}

RobustnessDraw drawRobustness(std::uint64_t seed, std::size_t index) {
  SweepRandom r(seed, index);
  return drawRobustness(r, index);
}

std::vector<std::string> robustnessValues(const RobustnessDraw& d) {
  std::vector<std::string> v = {sweepNumberText(d.valve_delay_s),     sweepNumberText(d.valve_lag_s),
                                sweepNumberText(d.valve_rate_limit_MPa_per_s), sweepNumberText(d.torque_gain_scale),
                                sweepNumberText(d.sensor_latency_s),  std::to_string(d.sensor_seed),
                                sweepNumberText(d.aircraft_mass_kg),  sweepNumberText(d.cg_height_offset_m),
                                d.layout};
  for (std::size_t k = 0; k < kRobustnessMaxSegments; ++k)
    v.push_back(k < d.D_scale.size() ? sweepNumberText(d.D_scale[k]) : std::string());
  v.push_back(sweepNumberText(d.initial_speed_mps));
  return v;
}

std::vector<std::string> robustnessOverrides(const RobustnessDraw& d) {
  const RobustnessSetBounds& b = robustnessSetBounds();
  std::vector<std::string> o = {
      "brakes.valve_delay_s=" + sweepNumberText(d.valve_delay_s),
      "brakes.valve_lag_s=" + sweepNumberText(d.valve_lag_s),
      "brakes.valve_rate_limit_MPa_per_s=" + sweepNumberText(d.valve_rate_limit_MPa_per_s),
      "brakes.torque_gain_scale=" + sweepNumberText(d.torque_gain_scale),
      // The reference ground speed from the unbraked nose wheel (its own slip and the same noise), not the truth.
      "sensors={ideal: false, ground_speed: nose_wheel, wheel_speed_noise_radps: " +
          sweepNumberText(b.wheel_speed_noise_radps) +
          ", wheel_speed_quantum_radps: " + sweepNumberText(b.wheel_speed_quantum_radps) +
          ", latency_s: " + sweepNumberText(d.sensor_latency_s) + ", seed: " + std::to_string(d.sensor_seed) + "}",
      "aircraft_overrides.mass_kg=" + sweepNumberText(d.aircraft_mass_kg),
      "aircraft_overrides.cg_height_offset_m=" + sweepNumberText(d.cg_height_offset_m)};
  // Every segment custom: its named condition's B and C, its peak D scaled (spec 11: B, C unchanged).
  const Layout* layout = nullptr;
  for (const auto& l : layouts())
    if (d.layout == l.name) layout = &l;
  std::string runway = "runway={segments: [";
  for (std::size_t k = 0; layout != nullptr && k < layout->segments.size() && k < d.D_scale.size(); ++k) {
    PacejkaCoefficients c;
    (void)findNamedCondition(layout->segments[k].second, c);
    runway += std::string(k ? ", " : "") + "{from_m: " + sweepNumberText(layout->segments[k].first) +
              ", B: " + sweepNumberText(c.B) + ", C: " + sweepNumberText(c.C) +
              ", D: " + sweepNumberText(c.D * d.D_scale[k]) + "}";
  }
  o.push_back(runway + "]}");
  o.push_back("initial.speed_mps=" + sweepNumberText(d.initial_speed_mps));
  return o;
}

std::vector<SweepSample> drawRobustnessSamples(std::uint64_t seed, std::size_t count) {
  std::vector<SweepSample> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    const RobustnessDraw d = drawRobustness(seed, i);
    out[i].index = i;
    out[i].values = robustnessValues(d);
    out[i].overrides = robustnessOverrides(d);
  }
  return out;
}

}  // namespace lgsim
