// Landing set-ups built in code for the physics tests, so that editing a shipped scenario file never changes
// a physics test (the shipped files have their own suite, test_shipped_scenarios.cpp). Each mirrors the
// standard start of spec sections 8-10: the reference aircraft (models/aircraft/fighter_chute.yaml) on the
// ground at 72 m/s, chute out at t = 0, pilot pressure 10 MPa, v_off = end speed = 7 m/s, 120 s limit, output
// every 10 ms, the oracle at 1 kHz with ideal sensors.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gear_dynamics/pacejka.hpp"
#include "scenarios/io/aircraft_file.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim::test {

/// One segment of a named condition (spec 2 table) from `from` (metres, or seconds for a runway by time).
inline RunwaySegment segment(double from, const std::string& condition) {
  RunwaySegment s;
  s.from = from;
  s.condition = condition;
  if (!findNamedCondition(condition, s.tire)) throw std::invalid_argument("unknown runway condition " + condition);
  return s;
}

/// "dry", "wet" or "ice" all the way.
inline Runway uniformRunway(const std::string& condition) { return Runway({segment(0.0, condition)}, false); }
/// The mixed runway of spec 9 by distance: dry from 0 m, wet from 300 m, ice from 450 m.
inline Runway mixedRunway() {
  return Runway({segment(0.0, "dry"), segment(300.0, "wet"), segment(450.0, "ice")}, false);
}
/// The paper's literal layout by time: dry from 0 s, wet from 10 s, ice from 20 s.
inline Runway mixedRunwayByTime() {
  return Runway({segment(0.0, "dry"), segment(10.0, "wet"), segment(20.0, "ice")}, true);
}
/// Ice for 250 m, then dry: a low-to-high step.
inline Runway iceToDryRunway() { return Runway({segment(0.0, "ice"), segment(250.0, "dry")}, false); }

/// The runways above by name, for parameterised tests: "dry", "wet", "ice", "mixed" (mixedRunway),
/// "mixed_by_time" (mixedRunwayByTime), "ice_to_dry".
inline Runway standardRunway(const std::string& name) {
  if (name == "dry" || name == "wet" || name == "ice") return uniformRunway(name);
  if (name == "mixed") return mixedRunway();
  if (name == "mixed_by_time") return mixedRunwayByTime();
  if (name == "ice_to_dry") return iceToDryRunway();
  throw std::invalid_argument("no standard runway '" + name + "'");
}

/// The standard landing on `runway` with `model` ("reduced" | "multibody"), oracle controller.
inline Scenario landing(Runway runway, const std::string& model = "reduced", const std::string& name = "test") {
  Scenario sc;
  sc.name = name;
  sc.file = "(built in code: " + name + ")";
  sc.model = model;
  sc.setup.aircraft = referenceAircraft();
  sc.setup.runway = std::move(runway);
  sc.setup.pilot_pressure_Pa = sc.setup.aircraft.brake.pressure_max_Pa;
  sc.brakes.nominal_valve = sc.setup.aircraft.brake;
  sc.brakes.nominal_wheel = sc.setup.aircraft.mainWheel();
  sc.brakes.controller.params = OracleParams{};
  return sc;
}

/// A touchdown start (multibody): 3.05 m/s sink, 6 deg nose-up, 5 cm clearance, lift equal to weight.
inline Scenario touchdown(Runway runway, const std::string& name = "touchdown") {
  Scenario sc = landing(std::move(runway), "multibody", name);
  sc.setup.initial.touchdown = true;
  return sc;
}

/// Controller settings (the defaults of each type, h = sample_time_s, lambda_ref = 0.10).
inline ControllerConfig controller(ControllerParams params, double sample_time_s = 0.001) {
  ControllerConfig c;
  c.sample_time_s = sample_time_s;
  c.params = std::move(params);
  return c;
}
inline ControllerConfig constantPressure(double pressure_MPa) {
  return controller(ConstantPressureParams{pressure_MPa * 1e6});
}
/// The shipped ADRC defaults (controller/adrc.hpp, equal to controller/gains/adrc_default.yaml), h0 = h.
inline ControllerConfig adrc(double sample_time_s = 0.001) {
  AdrcParams p;
  p.h0_s = sample_time_s;
  return controller(p, sample_time_s);
}

/// The standard landing on the standard runway `runway` (named after it), oracle controller.
inline Scenario landingOn(const std::string& runway, const std::string& model = "reduced") {
  return landing(standardRunway(runway), model, runway);
}

/// `sc` with another controller.
inline Scenario with(Scenario sc, ControllerConfig c) {
  sc.brakes.controller = std::move(c);
  return sc;
}

}  // namespace lgsim::test
