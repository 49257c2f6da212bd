#include "scenarios/run/friction_steps.hpp"

#include <algorithm>
#include <cmath>

#include "scenarios/run/metrics.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

std::optional<SlipExcursion> SlipExcursionTracker::add(const ControlSample& c) {
  const bool above = inclusive_ ? c.slip >= threshold_ : c.slip > threshold_;
  if (!c.braking || !above) return close();
  if (open_.samples == 0) open_.t_start_s = c.t_s;
  ++open_.samples;
  return std::nullopt;
}

std::optional<SlipExcursion> SlipExcursionTracker::finish() { return close(); }

std::optional<SlipExcursion> SlipExcursionTracker::close() {
  if (open_.samples == 0) return std::nullopt;
  const SlipExcursion done = open_;
  open_ = {};
  return done;
}

namespace {

bool tireRelaxation(const Scenario& sc) {
  return sc.model == "multibody" ? sc.setup.multibody.tire_relaxation : sc.setup.reduced.tire_relaxation;
}

/// Times are compared with this slack [s] (the samples' times are sums of periods).
constexpr double kTimeSlack_s = 1e-9;

}  // namespace

FrictionStepAccumulator::FrictionStepAccumulator(const Scenario& sc)
    : sc_(sc), h_(sc.brakes.controller.sample_time_s) {}

void FrictionStepAccumulator::brakeApplied() {
  report_ = {};
  skid_used_.clear();
  lock_used_.clear();
  open_windows_.clear();
}

ReleaseBoundResult FrictionStepAccumulator::boundAt(const ControlSample& c, const ControlSample& previous,
                                                    const PacejkaCoefficients& tire, double reaction_s) const {
  const AircraftParams& ac = sc_.setup.aircraft;
  ReleaseBoundInput in;
  in.wheel.spin_inertia_kgm2 = ac.mainWheel().spin_inertia_kgm2;
  in.wheel.bearing_damping_Nms = ac.mainWheel().bearing_damping_Nms;
  in.wheel.tire_law = ac.mainTire().relaxedSlipLaw();
  in.wheel.relaxation = tireRelaxation(sc_);
  in.wheel.brake = ac.brake;  // the plant's valve and torque gain (a valve variation is the plant's)
  in.tire = tire;
  in.speed_mps = c.hub_speed_mps;
  in.accel_mps2 = c.t_s > previous.t_s ? (c.hub_speed_mps - previous.hub_speed_mps) / (c.t_s - previous.t_s) : 0.0;
  in.omega_radps = c.wheel_omega_radps;
  in.kappa = c.force_slip;
  in.pressure_Pa = c.brake_pressure_Pa;
  in.radius_m = c.rolling_radius_m;
  in.load_N = c.Fz_main_N;
  // The delay line at t: the command at the valve is the latest one issued at least `delay` before (the front of
  // delay_line_ when it is that old, else none yet: 0); those issued since are still on their way.
  const double delay = ac.brake.delay_s;
  std::size_t first_pending = 0;
  in.command_at_valve_Pa = 0.0;
  if (!delay_line_.empty() && delay_line_.front().t_s + delay <= c.t_s + kTimeSlack_s) {
    in.command_at_valve_Pa = delay_line_.front().command_Pa;
    first_pending = 1;
  }
  for (std::size_t j = first_pending; j < delay_line_.size(); ++j)
    in.pending.emplace_back(delay_line_[j].t_s + delay - c.t_s, delay_line_[j].command_Pa);
  in.reaction_s = reaction_s;
  in.held_command_Pa = delay_line_.empty() ? 0.0 : delay_line_.back().command_Pa;  // previous's command
  in.horizon_s = kFrictionStepBoundHorizon_s;
  return releaseBound(in, kDeepSkidSlip, kLockedSlip);
}

void FrictionStepAccumulator::sample(const ControlSample& c, bool counting) {
  // Only the latest command old enough to have reached the valve, and those after it, can still matter.
  const double delay = sc_.setup.aircraft.brake.delay_s;
  while (delay_line_.size() >= 2 && delay_line_[1].t_s + delay <= c.t_s + kTimeSlack_s) delay_line_.pop_front();

  if (counting && previous_ && c.braking && previous_->braking) {
    const Runway& runway = sc_.setup.runway;
    const RunwaySegment& before = runway.segmentAt(previous_->wheel_x_m, previous_->t_s);
    const RunwaySegment& after = runway.segmentAt(c.wheel_x_m, c.t_s);
    if (after.tire.peakMu() < before.tire.peakMu()) {
      FrictionStep s;
      s.t_s = c.t_s;
      s.x_m = c.wheel_x_m;
      s.v_mps = c.hub_speed_mps;
      s.from = before.condition;
      s.to = after.condition;
      // A record without the wheel's state (synthetic records of tests, say) has no bound to compute.
      const bool has_state = c.rolling_radius_m > 0.0 && c.hub_speed_mps > 1.0;
      const ReleaseBoundResult b = has_state ? boundAt(c, *previous_, after.tire) : ReleaseBoundResult{};
      s.bound_peak_slip = b.peak_slip;
      s.bound_time_above_0p3_s = b.time_above_deep_s;
      s.bound_lock_s = b.lock_s;
      if (has_state)
        for (std::size_t i = 0; i < kFrictionStepReactionTimes_s.size(); ++i)
          s.bound_reacting[i] = boundAt(c, *previous_, after.tire, kFrictionStepReactionTimes_s[i]);
      report_.steps.push_back(s);
      skid_used_.push_back(0);
      lock_used_.push_back(0);
      open_windows_.push_back(report_.steps.size() - 1);
    }
  }
  // The run over each step's window, and to the end of a stretch above 0.3 that runs past it; a window ends with
  // the braking.
  std::erase_if(open_windows_, [&](std::size_t k) {
    FrictionStep& s = report_.steps[k];
    if (!c.braking || (c.t_s > s.t_s + kFrictionStepWindow_s + kTimeSlack_s && c.slip <= kDeepSkidSlip)) return true;
    s.run_peak_slip = std::max(s.run_peak_slip, c.slip);
    if (c.slip > kDeepSkidSlip) s.run_time_above_0p3_s += h_;
    if (c.slip >= kLockedSlip) s.run_lock_s += h_;
    return false;
  });
  delay_line_.push_back({c.t_s, c.command_Pa});
  previous_ = c;
}

bool FrictionStepAccumulator::excused(double t_start, bool lock) {
  for (std::size_t k = 0; k < report_.steps.size(); ++k) {
    const FrictionStep& s = report_.steps[k];
    char& used = lock ? lock_used_[k] : skid_used_[k];
    if (used || t_start < s.t_s - kTimeSlack_s || t_start > s.t_s + kFrictionStepWindow_s + kTimeSlack_s) continue;
    if (lock ? s.bound_peak_slip >= kLockedSlip : s.bound_time_above_0p3_s > kDeepSkidMinDuration_s) {
      used = 1;
      return true;
    }
  }
  return false;
}

}  // namespace lgsim
