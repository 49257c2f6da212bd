#include "models/reduced_model.hpp"

#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>
#include <sstream>

#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/wheel_brake.hpp"
#include "models/ground_loads.hpp"
#include "models/run_scaffold.hpp"

namespace lgsim {

ReducedEvaluation evaluateReducedModel(const AircraftParams& ac, const Runway& runway, bool tire_relaxation,
                                       bool chute_out, double t_s, const ReducedState& s, double delayed_command_Pa) {
  ReducedEvaluation e;
  const WheelParams& wheel = ac.mainWheel();
  const double r = wheel.rolling_radius_m;
  const PacejkaCoefficients& tire = runway.segmentAt(s.x_m, t_s).tire;
  e.slip = kinematicSlip(s.v_mps, s.omega_radps, r);
  e.mu = tire.mu(tire_relaxation ? s.relaxed_slip : e.slip);

  const AirframeForces f = airframeForces(ac, s.v_mps, chute_out);
  const GearLoads loads = quasiStaticGearLoads(ac, f, e.mu);  // Eqs. 2-3 with the braking transfer
  e.Fz_main_N = loads.main_per_wheel_N;
  e.Fz_nose_N = loads.nose_N;
  e.tire_force_N = e.mu * e.Fz_main_N;
  e.drag_N = f.drag_N;
  e.lift_N = f.lift_N;
  e.chute_N = f.chute_N;
  e.thrust_N = f.thrust_N;

  const double capacity = brakeTorqueCapacity(ac.brake, s.pressure_Pa);
  const double drive = e.tire_force_N * r;  // torque of the tire force about the axle (Eq. 4)
  e.rate.x_m = s.v_mps;
  e.rate.v_mps = longitudinalAcceleration(ac, f, e.mu, e.Fz_main_N);  // Eq. 1
  e.rate.omega_radps =
      wheelSpinAcceleration(s.omega_radps, drive, wheel.bearing_damping_Nms, capacity, wheel.spin_inertia_kgm2);
  e.brake_torque_Nm = brakeTorqueOnWheel(s.omega_radps, drive, wheel.bearing_damping_Nms, capacity);
  e.rate.pressure_Pa = brakePressureRate(ac.brake, delayed_command_Pa, s.pressure_Pa);
  e.rate.relaxed_slip =
      tire_relaxation ? relaxedSlipRate(s.relaxed_slip, s.v_mps, s.omega_radps, r, ac.mainTire().relaxation_length_m) : 0.0;
  return e;
}

namespace {

using StateArray = std::array<double, 5>;

StateArray toArray(const ReducedState& s) { return {s.x_m, s.v_mps, s.omega_radps, s.pressure_Pa, s.relaxed_slip}; }
ReducedState fromArray(const StateArray& a) { return {a[0], a[1], a[2], a[3], a[4]}; }

bool allFinite(const StateArray& a) {
  for (double v : a) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

RunRecord ReducedModel::run(const LandingSetup& sc, BrakePort& brakes) const {
  namespace odeint = boost::numeric::odeint;
  const AircraftParams& ac = sc.aircraft;
  ac.validate();  // a set-up built in code is checked as strictly as one read from a file
  const bool relax = sc.reduced.tire_relaxation;
  if (sc.initial.touchdown)
    throw InputError("the reduced model starts on the ground; touchdown starts need model: multibody");

  RunRecord rec;
  RunRecorder recorder(rec);
  rec.integrator = "boost-odeint-dopri5";

  // On the ground, wheels rolling free, brakes off; the pilot's pressure is commanded at t = 0.
  ReducedState s;
  s.v_mps = sc.initial.speed_mps;
  s.omega_radps = s.v_mps / ac.mainWheel().rolling_radius_m;

  const double h = brakes.samplePeriod();
  const double dt_out = sc.output_sample_time_s;
  const double pilot = sc.pilot_pressure_Pa;
  CommandDelayLine valve(ac.brake.delay_s, 0.0);
  double held_command = 0.0;

  auto truthAt = [&](double t, const ReducedState& st, const ReducedEvaluation& e) {
    PlantTruth truth;
    truth.t_s = t;
    truth.wheel_x_m = st.x_m;
    truth.speed_mps = st.v_mps;
    truth.wheel_omega_radps = st.omega_radps;
    truth.rolling_radius_m = ac.mainWheel().rolling_radius_m;
    truth.main_load_per_wheel_N = e.Fz_main_N;
    truth.slip = e.slip;
    truth.brake_pressure_Pa = st.pressure_Pa;
    truth.runway = &sc.runway;
    // The nose wheel rolls free: the reduced model has no nose-wheel dynamics, so omega = v / r_nose.
    truth.nose_wheel_radius_m = ac.gear.nose.wheel.rolling_radius_m;
    truth.nose_wheel_omega_radps = truth.nose_wheel_radius_m > 0.0 ? st.v_mps / truth.nose_wheel_radius_m : 0.0;
    return truth;
  };
  auto evaluate = [&](double t, const ReducedState& st) {
    return evaluateReducedModel(ac, sc.runway, relax, sc.chute.outAt(t), t, st, valve.delayedAt(t));
  };
  auto recordRow = [&](double t, const ReducedState& st) {
    const ReducedEvaluation e = evaluate(t, st);
    OutputRow row;
    row.t_s = t;
    row.x_m = st.x_m;
    row.v_mps = st.v_mps;
    row.wheel_omega_radps = st.omega_radps;
    row.slip = e.slip;
    row.mu = e.mu;
    row.Fz_main_N = e.Fz_main_N;
    row.Fz_nose_N = e.Fz_nose_N;
    row.brake_pressure_Pa = st.pressure_Pa;
    row.brake_torque_Nm = e.brake_torque_Nm;
    row.command_pressure_Pa = held_command;
    row.runway = sc.runway.segmentAt(st.x_m, t).condition;
    if (relax) row.extra = {st.relaxed_slip};
    recorder.addRow(std::move(row));
  };
  if (relax) rec.extra_columns = {"relaxed_slip"};

  {
    const ReducedEvaluation e0 = evaluate(0.0, s);
    brakes.reset(truthAt(0.0, s, e0), pilot, /*wheels_rolling=*/true);
  }

  auto stepper = odeint::make_controlled<odeint::runge_kutta_dopri5<StateArray>>(1e-9, sc.reduced.rel_tolerance);
  long tick = 0;
  long out_index = 0;
  double t = 0.0;
  double dt_guess = 1e-4;
  const double t_max = sc.end.time_max_s;
  const double eps = 1e-12;

  while (true) {
    const double t_tick = tick * h;
    if (t >= t_tick - eps) {
      const ReducedEvaluation e = evaluate(t, s);
      held_command = recorder.samplePort(brakes, truthAt(t, s, e), pilot, s.x_m, s.v_mps, e.Fz_nose_N);
      valve.issue(t, held_command);
      ++tick;
    }
    if (t >= out_index * dt_out - eps) {
      recordRow(t, s);
      ++out_index;
    }
    if (t >= t_max - eps) {
      recorder.endAtTimeLimit(t, s.x_m, s.v_mps);
      break;
    }

    double t_next = std::min({tick * h, out_index * dt_out, valve.nextChangeAfter(t), t_max});
    if (sc.chute.enabled && sc.chute.deploy_time_s > t + eps) t_next = std::min(t_next, sc.chute.deploy_time_s);

    const double command = valve.delayedAt(t);
    const bool chute_out = sc.chute.outAt(t);
    auto rhs = [&](const StateArray& y, StateArray& dydt, double tt) {
      const ReducedEvaluation e = evaluateReducedModel(ac, sc.runway, relax, chute_out, tt, fromArray(y), command);
      dydt = toArray(e.rate);
    };
    StateArray y = toArray(s);
    const ReducedState before = s;
    try {
      rec.steps += static_cast<long>(
          odeint::integrate_adaptive(stepper, rhs, y, t, t_next, std::min(dt_guess, t_next - t)));
    } catch (const std::exception& ex) {
      std::ostringstream m;
      m << "integrator failure at t = " << t << " s: " << ex.what();
      throw SimulationError(m.str());
    }
    if (!allFinite(y)) {
      std::ostringstream m;
      m << "the reduced model's state became non-finite at t = " << t << " s";
      throw SimulationError(m.str());
    }
    s = fromArray(y);
    s.omega_radps = withoutBackwardRotation(s.omega_radps);
    const double t_prev = t;
    t = t_next;

    const double v_end = sc.end.speed_mps;
    if (s.v_mps <= v_end) {
      // End speed crossed inside this interval (intervals are <= h long).
      const EndCrossing at = interpolateEndCrossing(t_prev, before.x_m, before.v_mps, t, s.x_m, s.v_mps, v_end);
      t = at.t_s;
      s.x_m = at.x_m;
      s.v_mps = v_end;
      recordRow(t, s);
      recorder.endAtSpeed(at, v_end);
      break;
    }
  }
  return rec;
}

}  // namespace lgsim
