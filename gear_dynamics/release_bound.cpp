#include "gear_dynamics/release_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gear_dynamics/tire_slip.hpp"

namespace lgsim {

ReleaseBoundResult releaseBound(const ReleaseBoundInput& in, double deep_slip, double lock_slip) {
  // The valve's delay line as it stands at the step, then the zero command issued at the step (tau = 0), or, with
  // a reaction time, the last command held until the controller notices the step and then zero.
  CommandDelayLine line(in.wheel.brake.delay_s, in.command_at_valve_Pa);
  for (const auto& [arrives, value] : in.pending) line.issue(arrives - in.wheel.brake.delay_s, value);
  // With reaction 0 the zero replaces the held command (a later command arriving at the same instant wins).
  line.issue(0.0, in.held_command_Pa);
  line.issue(std::max(in.reaction_s, 0.0), 0.0);

  WheelSubmodelInputs u;
  u.hub_speed_mps = in.speed_mps;
  u.hub_accel_mps2 = in.accel_mps2;
  u.load_N = in.load_N;
  u.radius_m = in.radius_m;
  u.friction_slope = in.tire.B * in.tire.C * in.tire.D;
  WheelSubmodelState x{in.omega_radps, in.kappa, in.pressure_Pa};
  WheelSubmodelIntegrals unused;
  auto friction = [&](double slip, double) { return in.tire.mu(slip); };

  ReleaseBoundResult r;
  const double dt = in.step_s;
  const long steps = std::lround(in.horizon_s / dt);
  double previous_slip = std::numeric_limits<double>::infinity();
  for (long i = 0; i < steps; ++i) {
    const double tau = static_cast<double>(i) * dt;
    const double v = in.speed_mps + in.accel_mps2 * tau;
    if (v <= kSlipSpeedFloor_mps) break;  // the bound is asked above v_off; stop before the slip's floor
    const double slip = kinematicSlip(v, x.omega_radps, in.radius_m);
    r.peak_slip = std::max(r.peak_slip, slip);
    // Each RK4 step is counted with the slip at its start (a left Riemann sum of the time above).
    if (slip > deep_slip) r.time_above_deep_s += dt;
    if (slip >= lock_slip) r.lock_s += dt;
    u.valve_command_Pa = line.delayedAt(tau + 1e-12);
    // Nothing more can be counted once the release has reached the valve for good, the brake holds no torque and
    // the slip is falling below the deep line with kappa in [0, 0.3]: the tire alone (its force of the sign of kappa,
    // which lags the falling slip from above) only spins the wheel back toward rolling, so neither the peak nor the
    // time above 0.3 nor the lock can grow. Stop there rather than run the 0.5 s horizon out (the bound is computed
    // five times at every step: spec 11's and four reaction times).
    if (u.valve_command_Pa == 0.0 && line.nextChangeAfter(tau) == std::numeric_limits<double>::infinity() &&
        brakeTorqueCapacity(in.wheel.brake, x.pressure_Pa) == 0.0 && slip <= deep_slip && x.kappa <= deep_slip &&
        slip < previous_slip && x.kappa >= 0.0)
      break;
    previous_slip = slip;
    // A command arriving inside a step is applied from the step's start: steps of 50 us against a 5 ms delay.
    advanceWheelSubmodel(in.wheel, u, friction, x, unused, tau, dt, 1);
  }
  return r;
}

}  // namespace lgsim
