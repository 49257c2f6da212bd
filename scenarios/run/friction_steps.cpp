#include "scenarios/run/friction_steps.hpp"

#include <algorithm>
#include <cmath>

#include "gear_dynamics/release_bound.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

std::vector<SlipExcursion> slipExcursions(const RunRecord& rec, double threshold, bool inclusive) {
  std::vector<SlipExcursion> out;
  SlipExcursion open;
  auto close = [&]() {
    if (open.samples > 0) out.push_back(open);
    open = {};
  };
  for (const ControlSample& c : rec.control) {
    if (c.t_s < rec.t_brake_s) continue;
    const bool above = inclusive ? c.slip >= threshold : c.slip > threshold;
    if (!c.braking || !above) {
      close();
      continue;
    }
    if (open.samples == 0) open.t_start_s = c.t_s;
    ++open.samples;
  }
  close();
  return out;
}

namespace {

bool tireRelaxation(const Scenario& sc) {
  return sc.model == "multibody" ? sc.setup.multibody.tire_relaxation : sc.setup.reduced.tire_relaxation;
}

/// The bound from control sample i (the first on the lower segment), for the run's plant.
ReleaseBoundResult boundAt(const Scenario& sc, const RunRecord& rec, std::size_t i, const PacejkaCoefficients& tire) {
  const AircraftParams& ac = sc.setup.aircraft;
  const ControlSample& c = rec.control[i];
  ReleaseBoundInput in;
  in.wheel.spin_inertia_kgm2 = ac.mainWheel().spin_inertia_kgm2;
  in.wheel.bearing_damping_Nms = ac.mainWheel().bearing_damping_Nms;
  in.wheel.tire_law = ac.mainTire().relaxedSlipLaw();
  in.wheel.relaxation = tireRelaxation(sc);
  in.wheel.brake = ac.brake;  // the plant's valve and torque gain (a valve variation is the plant's)
  in.tire = tire;
  in.speed_mps = c.hub_speed_mps;
  in.accel_mps2 = i > 0 && c.t_s > rec.control[i - 1].t_s
                      ? (c.hub_speed_mps - rec.control[i - 1].hub_speed_mps) / (c.t_s - rec.control[i - 1].t_s)
                      : 0.0;
  in.omega_radps = c.wheel_omega_radps;
  in.kappa = c.force_slip;
  in.pressure_Pa = c.brake_pressure_Pa;
  in.radius_m = c.rolling_radius_m;
  in.load_N = c.Fz_main_N;
  // The delay line at t_i: the command at the valve is the latest one issued at least `delay` before; those
  // issued since are still on their way.
  const double delay = ac.brake.delay_s;
  const double eps = 1e-9;
  in.command_at_valve_Pa = 0.0;
  std::size_t first_pending = i;
  for (std::size_t j = i; j-- > 0;) {
    if (rec.control[j].t_s + delay <= c.t_s + eps) {
      in.command_at_valve_Pa = rec.control[j].command_Pa;
      break;
    }
    first_pending = j;
  }
  for (std::size_t j = first_pending; j < i; ++j)
    in.pending.emplace_back(rec.control[j].t_s + delay - c.t_s, rec.control[j].command_Pa);
  in.horizon_s = kFrictionStepBoundHorizon_s;
  return releaseBound(in, kDeepSkidSlip, kLockedSlip);
}

}  // namespace

FrictionStepReport frictionSteps(const Scenario& sc, const RunRecord& rec) {
  FrictionStepReport report;
  const auto& c = rec.control;
  const double h = sc.brakes.controller.sample_time_s;
  const Runway& runway = sc.setup.runway;
  for (std::size_t i = 1; i < c.size(); ++i) {
    if (!c[i].braking || !c[i - 1].braking || c[i].t_s < rec.t_brake_s) continue;
    const RunwaySegment& before = runway.segmentAt(c[i - 1].wheel_x_m, c[i - 1].t_s);
    const RunwaySegment& after = runway.segmentAt(c[i].wheel_x_m, c[i].t_s);
    if (!(after.tire.peakMu() < before.tire.peakMu())) continue;
    FrictionStep s;
    s.t_s = c[i].t_s;
    s.x_m = c[i].wheel_x_m;
    s.v_mps = c[i].hub_speed_mps;
    s.from = before.condition;
    s.to = after.condition;
    // A record without the wheel's state (synthetic records of tests, say) has no bound to compute.
    const bool has_state = c[i].rolling_radius_m > 0.0 && c[i].hub_speed_mps > 1.0;
    const ReleaseBoundResult b = has_state ? boundAt(sc, rec, i, after.tire) : ReleaseBoundResult{};
    s.bound_peak_slip = b.peak_slip;
    s.bound_time_above_0p3_s = b.time_above_deep_s;
    s.bound_lock_s = b.lock_s;
    // The run over the window, and to the end of a stretch above 0.3 that runs past it.
    for (std::size_t j = i; j < c.size() && c[j].braking; ++j) {
      if (c[j].t_s > s.t_s + kFrictionStepWindow_s + 1e-9 && c[j].slip <= kDeepSkidSlip) break;
      s.run_peak_slip = std::max(s.run_peak_slip, c[j].slip);
      if (c[j].slip > kDeepSkidSlip) s.run_time_above_0p3_s += h;
      if (c[j].slip >= kLockedSlip) s.run_lock_s += h;
    }
    report.steps.push_back(s);
  }

  // A step excuses at most one deep skid and one lock: the first that starts in its window. A second one there is
  // the controller's (it did not recover).
  std::vector<char> skid_used(report.steps.size(), 0), lock_used(report.steps.size(), 0);
  auto unavoidable = [&](double t_start, bool lock) {
    for (std::size_t k = 0; k < report.steps.size(); ++k) {
      const FrictionStep& s = report.steps[k];
      char& used = lock ? lock_used[k] : skid_used[k];
      if (used || t_start < s.t_s - 1e-9 || t_start > s.t_s + kFrictionStepWindow_s + 1e-9) continue;
      if (lock ? s.bound_peak_slip >= kLockedSlip : s.bound_time_above_0p3_s > kDeepSkidMinDuration_s) {
        used = 1;
        return true;
      }
    }
    return false;
  };
  // Deep skids exactly as the metrics count them (spec 8: longer than 50 ms, counted in samples).
  const long min_skid_samples = std::lround(kDeepSkidMinDuration_s / h);
  for (const SlipExcursion& e : slipExcursions(rec, kDeepSkidSlip, false)) {
    if (e.samples <= min_skid_samples) continue;
    ++(unavoidable(e.t_start_s, false) ? report.deep_skids_unavoidable : report.deep_skids_avoidable);
  }
  for (const SlipExcursion& e : slipExcursions(rec, kLockedSlip, true))
    ++(unavoidable(e.t_start_s, true) ? report.wheel_locks_unavoidable : report.wheel_locks_avoidable);
  return report;
}

}  // namespace lgsim
