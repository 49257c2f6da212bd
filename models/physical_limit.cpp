#include "models/physical_limit.hpp"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <stdexcept>

#include "gear_dynamics/errors.hpp"
#include "models/ground_loads.hpp"

namespace lgsim {

PhysicalLimit physicalLimit(const LandingSetup& sc, double stop_speed_mps, double v_start_mps, double x_start_m,
                            double t_start_s) {
  namespace odeint = boost::numeric::odeint;
  using State = std::array<double, 2>;  // x, v
  const AircraftParams& ac = sc.aircraft;
  const bool split = sc.runway.isSplit();
  auto rhs = [&](const State& y, State& dy, double t) {
    // On a split runway (the 3D model, spec 12) each main wheel brakes at its own side's peak on the same
    // quasi-static load, so the ideal braking force is Fz (D_left + D_right): the mean peak, yaw left aside.
    const double D = split ? 0.5 * (sc.runway.segmentAt(y[0], t, RunwaySide::Left).tire.peakMu() +
                                    sc.runway.segmentAt(y[0], t, RunwaySide::Right).tire.peakMu())
                           : sc.runway.segmentAt(y[0], t).tire.peakMu();
    const AirframeForces f = airframeForces(ac, y[1], sc.chute.outAt(t));
    const GearLoads loads = quasiStaticGearLoads(ac, f, D);
    dy[0] = y[1];
    dy[1] = longitudinalAcceleration(ac, f, D, loads.main_per_wheel_N);
  };
  auto stepper = odeint::make_dense_output(1e-10, 1e-10, odeint::runge_kutta_dopri5<State>());
  State y{x_start_m, v_start_mps};
  stepper.initialize(y, t_start_s, 1e-3);
  const double v_end = stop_speed_mps;
  while (stepper.current_state()[1] > v_end) {
    if (stepper.current_time() > t_start_s + 3600.0)
      throw InputError("the physical limit does not reach the stop speed within an hour (residual thrust above the braking force)");
    stepper.do_step(rhs);
  }
  // Bisect the crossing inside the last step on the dense output.
  double lo = stepper.previous_time();
  double hi = stepper.current_time();
  State mid{};
  for (int i = 0; i < 60; ++i) {
    const double tm = 0.5 * (lo + hi);
    stepper.calc_state(tm, mid);
    (mid[1] > v_end ? lo : hi) = tm;
  }
  stepper.calc_state(hi, mid);
  return PhysicalLimit{hi - t_start_s, mid[0] - x_start_m};
}

}  // namespace lgsim
