#include "models/reduced_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/wheel_brake.hpp"
#include "models/ground_loads.hpp"
#include "models/progress_budget.hpp"
#include "models/run_scaffold.hpp"

namespace lgsim {

namespace {

// The equations, inline so that the integrator's stages (which use only the rates) are compiled without the rest.
inline ReducedEvaluation equations(const AircraftParams& ac, const Runway& runway, bool tire_relaxation, bool chute_out,
                                   double t_s, const ReducedState& s, double delayed_command_Pa) {
  ReducedEvaluation e;
  const WheelParams& wheel = ac.mainWheel();
  const double r = wheel.rolling_radius_m;
  const PacejkaCoefficients& tire = runway.segmentAt(s.x_m, t_s).tire;
  e.slip = kinematicSlip(s.v_mps, s.omega_radps, r);
  RelaxedSlip relaxed;
  if (tire_relaxation)
    relaxed = relaxedTireSlip(ac.mainTire().relaxedSlipLaw(), s.relaxed_slip, tire.mu(s.relaxed_slip), tire.B * tire.C * tire.D, s.v_mps, s.omega_radps, r);
  e.mu = tire.mu(tire_relaxation ? relaxed.force_slip : e.slip);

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
  e.rate.relaxed_slip = relaxed.kappa_rate;
  return e;
}

}  // namespace

ReducedEvaluation evaluateReducedModel(const AircraftParams& ac, const Runway& runway, bool tire_relaxation,
                                       bool chute_out, double t_s, const ReducedState& s, double delayed_command_Pa) {
  return equations(ac, runway, tire_relaxation, chute_out, t_s, s, delayed_command_Pa);
}

namespace {

constexpr int kN = 5;
using StateArray = std::array<double, kN>;

StateArray toArray(const ReducedState& s) { return {s.x_m, s.v_mps, s.omega_radps, s.pressure_Pa, s.relaxed_slip}; }
ReducedState fromArray(const StateArray& a) { return {a[0], a[1], a[2], a[3], a[4]}; }

bool allFinite(const StateArray& a) {
  for (double v : a) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

/// An explicit embedded Runge-Kutta pair with the "first same as last" property (the last stage is evaluated
/// at the new state, and is the first stage of the next step): S stages, a (lower triangular), b (the
/// propagated solution; b = a[S-1]), e (b minus the embedded solution's weights), c (stage times).
struct DormandPrince54 {  // Dormand & Prince (1980), the published tableau; 6 new evaluations per step
  static constexpr int S = 7;
  static constexpr int order = 5;  // of the propagated solution (local extrapolation)
  static constexpr std::array<double, S> c{0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
  static constexpr std::array<std::array<double, S>, S> a{{
      {},
      {1.0 / 5.0},
      {3.0 / 40.0, 9.0 / 40.0},
      {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
      {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
      {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
      {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0},
  }};
  static constexpr std::array<double, S> e{71.0 / 57600.0,      0.0,           -71.0 / 16695.0, 71.0 / 1920.0,
                                           -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0};
};
struct BogackiShampine32 {  // Bogacki & Shampine (1989), the published tableau; 3 new evaluations per step
  static constexpr int S = 4;
  static constexpr int order = 3;
  static constexpr std::array<double, S> c{0.0, 1.0 / 2.0, 3.0 / 4.0, 1.0};
  static constexpr std::array<std::array<double, S>, S> a{{
      {},
      {1.0 / 2.0},
      {0.0, 3.0 / 4.0},
      {2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0},
  }};
  // b - b*, b* = (7/24, 1/4, 1/3, 1/8)
  static constexpr std::array<double, S> e{2.0 / 9.0 - 7.0 / 24.0, 1.0 / 3.0 - 1.0 / 4.0, 4.0 / 9.0 - 1.0 / 3.0,
                                           -1.0 / 8.0};
};

/// Advances with a first-same-as-last pair, keeping the higher-order solution. Steps are controlled on the
/// error norm max_i |err_i| / (atol + rtol (|y_i| + h |y'_i|)) taken at the step's start, and the step size is
/// carried from one interval to the next (an interval ends at a controller sample, an output row, a valve
/// arrival or the chute deployment: the right-hand side may change there, so the first stage is given afresh).
constexpr double ipow(double x, int n) { return n == 0 ? 1.0 : x * ipow(x, n - 1); }

template <class Tableau>
class EmbeddedRungeKutta {
 public:
  EmbeddedRungeKutta(double abs_tolerance, double rel_tolerance) : atol_(abs_tolerance), rtol_(rel_tolerance) {}

  /// Advances y from t0 to t1 with the first stage k1 = f(t0, y) given. `rhs(t, y)` returns the full
  /// evaluation; on return `last` holds the evaluation at (t1, y(t1)) under this interval's inputs.
  /// Every 256 attempted steps the budget is told the progress (it throws when the equations are too stiff).
  /// Returns the accepted steps.
  template <class Rhs>
  long advance(Rhs&& rhs, StateArray& y, double t0, double t1, const StateArray& k1, ReducedEvaluation& last,
               ProgressBudget& budget) {
    constexpr int S = Tableau::S;
    std::array<StateArray, S> k;
    k[0] = k1;
    double t = t0;
    long accepted = 0;
    int rejected_in_a_row = 0;
    while (t < t1) {
      if ((++attempted_ & 255) == 0) budget.check(t, attempted_);
      const bool clipped = h_ >= (t1 - t) * (1.0 - 1e-9);  // no sliver of a step left before t1
      const double h = clipped ? t1 - t : h_;
      const double t_end = clipped ? t1 : t + h;
      StateArray yi;
      for (int st = 1; st < S; ++st) {
        for (int i = 0; i < kN; ++i) {
          double acc = 0.0;
          for (int j = 0; j < st; ++j) acc += Tableau::a[st][j] * k[j][i];
          yi[i] = y[i] + h * acc;
        }
        if (st < S - 1) {
          k[st] = toArray(rhs(t + Tableau::c[st] * h, yi).rate);
        } else {
          stage_last_ = rhs(t_end, yi);
          k[st] = toArray(stage_last_.rate);
        }
      }
      // yi is now the propagated solution; the error estimate is its difference from the embedded one.
      double err = 0.0;
      for (int i = 0; i < kN; ++i) {
        double d = 0.0;
        for (int j = 0; j < S; ++j) d += Tableau::e[j] * k[j][i];
        const double scale = atol_ + rtol_ * (std::abs(y[i]) + h * std::abs(k[0][i]));
        err = std::max(err, std::abs(h * d) / scale);
      }
      if (!(err <= 1.0)) {  // rejected (NaN too)
        const double fac = std::isfinite(err) ? std::max(0.2, 0.9 * inverseRoot(err)) : 0.2;
        h_ = h * fac;
        if (++rejected_in_a_row > 500 || !(h_ > 1e-15 * std::max(1.0, std::abs(t))))
          throw std::runtime_error("step size control failed (the step fell below 1e-15 s or 500 rejections in a row)");
        continue;
      }
      rejected_in_a_row = 0;
      ++accepted;
      // 0.9 err^(-1/order) in [0.2, 5]; below (0.9/5)^order it is 5, without the root.
      constexpr double kGrowAll = ipow(0.9 / 5.0, Tableau::order);
      const double fac = err > kGrowAll ? std::min(5.0, std::max(0.2, 0.9 * inverseRoot(err))) : 5.0;
      // A step cut short by the interval's end says nothing against the step size carried so far.
      h_ = clipped ? std::max(h_, h * fac) : h * fac;
      y = yi;
      t = t_end;
      k[0] = k[S - 1];
    }
    last = stage_last_;
    return accepted;
  }

 private:
  /// err^(-1/order): the step-size factor's power (cbrt for order 3 is cheaper than pow).
  static double inverseRoot(double err) {
    if constexpr (Tableau::order == 3) return 1.0 / std::cbrt(err);
    return std::pow(err, -1.0 / Tableau::order);
  }
  double atol_, rtol_;
  double h_ = 1e-4;
  long attempted_ = 0;  ///< steps tried (accepted and rejected) since the run's start
  ReducedEvaluation stage_last_;
};

/// The run loop, for one integrator.
template <class Stepper>
RunRecord runReduced(const LandingSetup& sc, BrakePort& brakes, OutputSink& rows, ControlSink& samples, Stepper& stepper,
                     const char* integrator_name) {
  const AircraftParams& ac = sc.aircraft;
  ac.validate();  // a set-up built in code is checked as strictly as one read from a file
  const bool relax = sc.reduced.tire_relaxation;
  if (sc.initial.touchdown)
    throw InputError("the reduced model starts on the ground; touchdown starts need model: multibody");

  RunRecord rec;
  RunRecorder recorder(rec, rows, samples);
  rec.integrator = integrator_name;
  // The wheel's spin equation is the stiff one (its time constant J v / (dmu/dslip Fz r^2) shrinks with v and
  // J), then the friction law's slope, then a tolerance set too tight.
  ProgressBudget budget(sc.reduced.budget, "reduced_model",
                        "gear.main.wheel.spin_inertia_kgm2 (a light wheel), the runway's friction slope (custom B, "
                        "C, D) and reduced_model.rel_tolerance / abs_tolerance");

  // On the ground, wheels rolling free, brakes off; the pilot's pressure is commanded at t = 0.
  ReducedState s;
  s.v_mps = sc.initial.speed_mps;
  s.omega_radps = s.v_mps / ac.mainWheel().rolling_radius_m;

  const double h = brakes.samplePeriod();
  const double dt_out = sc.output_sample_time_s;
  CommandDelayLine valve(ac.brake.delay_s, 0.0);
  double held_command = 0.0;
  // A command that reaches the valve within this of an event (a controller sample: the delay is usually a whole
  // number of samples, off by a rounding error) is applied at that event instead of opening an interval of 1e-16 s.
  const double arrival_snap = 1e-9;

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
    truth.force_slip = relax ? st.relaxed_slip : e.slip;
    truth.friction_coefficient = e.mu;
    truth.runway = &sc.runway;
    // The nose wheel rolls free: the reduced model has no nose-wheel dynamics, so omega = v / r_nose.
    truth.nose_wheel_radius_m = ac.gear.nose.wheel.rolling_radius_m;
    truth.nose_wheel_omega_radps = truth.nose_wheel_radius_m > 0.0 ? st.v_mps / truth.nose_wheel_radius_m : 0.0;
    return truth;
  };
  auto evaluate = [&](double t, const ReducedState& st) {
    return equations(ac, sc.runway, relax, sc.chute.outAt(t), t, st, valve.delayedAt(t + arrival_snap));
  };
  // `e` is the evaluation at (t, st); only its state-dependent fields are used (not the pressure rate).
  auto recordRow = [&](double t, const ReducedState& st, const ReducedEvaluation& e) {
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
    recorder.addRow(row);
  };
  if (relax) rec.extra_columns = {"relaxed_slip"};

  // The evaluation at the present (t, s), with the chute as it is at t. Everything in it but the pressure rate
  // depends on (t, s) and the chute only, so it serves the controller sample, the output row and the
  // integrator's first stage (whose pressure rate is recomputed for the command then at the valve).
  ReducedEvaluation e_now = evaluate(0.0, s);
  recorder.resetPort(brakes, truthAt(0.0, s, e_now), sc, /*wheels_rolling=*/true);

  long tick = 0;
  long out_index = 0;
  double t = 0.0;
  const double t_max = sc.end.time_max_s;
  const double eps = 1e-12;

  while (true) {
    const double t_tick = tick * h;
    if (t >= t_tick - eps) {
      held_command = recorder.samplePort(brakes, truthAt(t, s, e_now), sc, s.x_m, s.v_mps, e_now.Fz_nose_N);
      valve.issue(t, held_command);
      ++tick;
    }
    if (t >= out_index * dt_out - eps) {
      recordRow(t, s, e_now);
      ++out_index;
    }
    if (t >= t_max - eps) {
      recorder.endAtTimeLimit(t, s.x_m, s.v_mps);
      break;
    }

    double t_next = std::min({tick * h, out_index * dt_out, valve.nextChangeAfter(t + arrival_snap), t_max});
    if (sc.chute.enabled && sc.chute.deploy_time_s > t + eps) t_next = std::min(t_next, sc.chute.deploy_time_s);

    const double command = valve.delayedAt(t + arrival_snap);
    const bool chute_out = sc.chute.outAt(t);
    auto rhs = [&](double tt, const StateArray& y) {
      return equations(ac, sc.runway, relax, chute_out, tt, fromArray(y), command);
    };
    StateArray k1 = toArray(e_now.rate);
    k1[3] = brakePressureRate(ac.brake, command, s.pressure_Pa);
    StateArray y = toArray(s);
    const ReducedState before = s;
    ReducedEvaluation e_end;
    long steps = 0;
    try {
      steps = stepper.advance(rhs, y, t, t_next, k1, e_end, budget);
      rec.steps += steps;
    } catch (const SimulationError&) {
      throw;  // the budget's message names the time already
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
    // The last stage was evaluated at (t, y): reuse it unless the wheel was put back at rest or the chute came out.
    if (steps > 0 && s.omega_radps == y[2] && sc.chute.outAt(t) == chute_out)
      e_now = e_end;
    else
      e_now = evaluate(t, s);

    const double v_end = sc.end.speed_mps;
    if (s.v_mps <= v_end) {
      // End speed crossed inside this interval (intervals are <= h long).
      const EndCrossing at = interpolateEndCrossing(t_prev, before.x_m, before.v_mps, t, s.x_m, s.v_mps, v_end);
      t = at.t_s;
      s.x_m = at.x_m;
      s.v_mps = v_end;
      recordRow(t, s, evaluate(t, s));
      recorder.endAtSpeed(at, v_end);
      break;
    }
  }
  return rec;
}

}  // namespace

RunRecord ReducedModel::run(const LandingSetup& sc, BrakePort& brakes, OutputSink& rows, ControlSink& samples) const {
  const ReducedModelOptions& o = sc.reduced;
  if (o.integrator == "dopri5") {
    EmbeddedRungeKutta<DormandPrince54> stepper(o.abs_tolerance, o.rel_tolerance);
    return runReduced(sc, brakes, rows, samples, stepper, "dopri5");
  }
  if (o.integrator == "bs3") {
    EmbeddedRungeKutta<BogackiShampine32> stepper(o.abs_tolerance, o.rel_tolerance);
    return runReduced(sc, brakes, rows, samples, stepper, "bs3");
  }
  throw InputError("unknown reduced-model integrator '" + o.integrator + "' (one of reducedIntegratorNames())");
}

}  // namespace lgsim
