#include "scenarios/run/invariants.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "gear_dynamics/errors.hpp"

namespace lgsim {

namespace {
[[noreturn]] void broken(double t_s, const std::string& what) {
  std::ostringstream m;
  m << "physically impossible result at t = " << t_s << " s: " << what;
  throw SimulationError(m.str());
}
}  // namespace

void checkRowInvariants(const OutputRow& r) {
  for (double v : {r.t_s, r.x_m, r.v_mps, r.wheel_omega_radps, r.slip, r.mu, r.Fz_main_N, r.Fz_nose_N,
                   r.brake_pressure_Pa, r.brake_torque_Nm})
    if (!std::isfinite(v)) broken(r.t_s, "a non-finite value in the time series");
  for (double v : r.extra)
    if (!std::isfinite(v)) broken(r.t_s, "a non-finite value in the time series");
}

void checkSampleInvariants(const Scenario& sc, const ControlSample& c) {
  const bool reduced = sc.model == "reduced";
  for (double v : {c.t_s, c.x_m, c.v_mps, c.slip, c.Fz_main_N, c.Fz_nose_N}) {
    if (!std::isfinite(v)) broken(c.t_s, "a non-finite value in the controller sample");
  }
  if (reduced && c.Fz_main_N < 0.0) {
    std::ostringstream w;
    w << "main-gear load " << c.Fz_main_N << " N < 0 (the aircraft would leave the ground on its mains)";
    broken(c.t_s, w.str());
  }
  if (reduced && c.Fz_nose_N < 0.0) {
    std::ostringstream w;
    w << "nose-gear load " << c.Fz_nose_N << " N < 0 (the aircraft would tip onto its tail)";
    broken(c.t_s, w.str());
  }
  // A wheel whose hub moves backwards along its heading (the 3D model's aircraft turned past 90 deg in a ground
  // loop) has slip (v - omega R) / |v| <= -1 while it still turns forwards: the floor is for wheels rolling forwards.
  const bool rolling_backwards = c.hub_speed_mps < 0.0;
  if (c.slip > kSlipCeiling || (c.slip < kSlipFloor && !rolling_backwards)) {
    std::ostringstream w;
    w << "braked-wheel slip " << c.slip << " outside [" << kSlipFloor << ", " << kSlipCeiling << "]";
    broken(c.t_s, w.str());
  }
}

void checkRunInvariants(const Scenario& sc, const RunRecord& rec, const RunMetrics& m) {
  const bool reduced = sc.model == "reduced";
  for (const ControlSample& c : rec.control) checkSampleInvariants(sc, c);
  for (const OutputRow& r : rec.rows) checkRowInvariants(r);
  if (reduced && m.braking_efficiency && *m.braking_efficiency > 1.0 + kEfficiencyTolerance) {
    std::ostringstream w;
    w << "stop distance " << m.stop_distance_m << " m is shorter than the physical limit " << m.ideal_stop_distance_m
      << " m of the same model";
    broken(rec.t_end_s, w.str());
  }
}

}  // namespace lgsim
