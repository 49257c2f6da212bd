#include "models/multibody3d/multibody3d_model.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "gear_dynamics/pilot_steering.hpp"
#include "gear_dynamics/wheel_brake.hpp"
#include "models/ground_loads.hpp"
#include "models/multibody3d/landing_system_3d.hpp"
#include "models/progress_budget.hpp"
#include "models/run_scaffold.hpp"

namespace lgsim {

using mb3d::kMainWheels;
using mb3d::kWheels;
using mb3d::LandingSystem3d;
using mb3d::Wheel;
using SimTK::State;
using SimTK::Vec3;

namespace {

const double kRadToDeg = 180.0 / SimTK::Pi;
constexpr int kStepsBetweenBudgetChecks = 256;

std::unique_ptr<SimTK::Integrator> makeIntegrator(const std::string& name, const SimTK::MultibodySystem& system,
                                                  double fixed_step_s, double controller_period_s) {
  if (name == "rk_merson") return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  if (name == "rk2") return std::make_unique<SimTK::RungeKutta2Integrator>(system);
  if (name == "explicit_euler") return std::make_unique<SimTK::ExplicitEulerIntegrator>(system);
  if (name == "rk3") return std::make_unique<SimTK::RungeKutta3Integrator>(system);
  if (name == "rk_feldberg") return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
  if (name == "semi_explicit_euler2") return std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
  if (name == "semi_explicit_euler")
    return std::make_unique<SimTK::SemiExplicitEulerIntegrator>(system, fixed_step_s > 0.0 ? fixed_step_s : controller_period_s);
  if (name == "verlet") return std::make_unique<SimTK::VerletIntegrator>(system);
  if (name == "cpodes") return std::make_unique<SimTK::CPodesIntegrator>(system);
  throw InputError("unknown multibody integrator '" + name + "' (one of multibodyIntegratorNames())");
}

const char* wheelName(Wheel w) { return w == Wheel::Left ? "left" : (w == Wheel::Right ? "right" : "nose"); }

/// The timeseries.csv columns the 3D model adds (README, "timeseries.csv"): the common columns are the left wheel's.
std::vector<std::string> extraColumns() {
  std::vector<std::string> c;
  for (Wheel w : kWheels) c.push_back(std::string("strut_stroke_") + wheelName(w) + "_m");
  // Per wheel; the nose wheel's Fz is the common column Fz_nose_N.
  for (Wheel w : kWheels) {
    const std::string n = wheelName(w);
    for (const std::string& col : {"slip_" + n, "slip_angle_" + n + "_deg", "Fx_" + n + "_N", "Fy_" + n + "_N"})
      c.push_back(col);
    if (w != Wheel::Nose) c.push_back("Fz_" + n + "_N");
  }
  for (Wheel w : kMainWheels) c.push_back(std::string("brake_pressure_") + wheelName(w) + "_Pa");
  for (Wheel w : kMainWheels) c.push_back(std::string("command_pressure_") + wheelName(w) + "_Pa");
  for (const char* col : {"nose_wheel_angle_deg", "heading_deg", "yaw_rate_degps", "lateral_m", "roll_deg", "pitch_deg",
                          "cg_height_m"})
    c.push_back(col);
  return c;
}

/// The angle of a wheel's heading from the fuselage's, about Z (left positive) [rad].
double headingAngleFromFuselage(const Vec3& wheel_heading, double fuselage_heading_rad) {
  const double a = std::atan2(wheel_heading[1], wheel_heading[0]) - fuselage_heading_rad;
  return std::remainder(a, 2.0 * SimTK::Pi);
}

struct RunContext {
  const LandingSetup& sc;
  LandingSystem3d& sys;
  BrakePort& brakes;
  RunRecord& rec;
  RunRecorder recorder;
  CommandDelayLine valve[2];
  double held_command_Pa[2] = {0.0, 0.0};
  double x0_m = 0.0;
  double last_tick_t = -1.0, last_row_t = -1.0;
  double prev_t = 0.0, prev_x = 0.0, prev_v = 0.0;
  bool ended = false, rolled_over = false;
  double end_t = 0.0, end_x = 0.0, end_v = 0.0;
  // For the summary.
  double pitch_peak_rad = 0.0, roll_peak_rad = 0.0, heading_peak_rad = 0.0, lateral_max_m = 0.0;
  double nose_angle_peak_rad = 0.0;
  double stroke_peak_m[3] = {0.0, 0.0, 0.0};
  double steer_angle_rad = 0.0;  // the pilot's steering angle, held between samples
  double spin_up_drag_peak_N = 0.0;  // touchdown: |Fx_left + Fx_right| before brake application (planar model's key)
  bool left_runway = false;
  TipBackAndLiftOffWatch tip_back_lift_off{sc};

  [[nodiscard]] bool steered() const { return sc.nose_steering.mode == NoseSteeringMode::Pilot; }

  [[nodiscard]] double tolerance() const { return 1e-9 * brakes.samplePeriod(); }
  [[nodiscard]] double cgX(const State& s) const { return sys.cgLocation(s)[0] - x0_m; }
  /// Ground speed: the CG's speed on the runway plane.
  [[nodiscard]] double cgSpeed(const State& s) const {
    const Vec3 v = sys.cgVelocity(s);
    return std::hypot(v[0], v[1]);
  }

  [[nodiscard]] PlantTruth truthAt(const State& s, const mb3d::LegReadout3d& leg, const mb3d::TireContact3d& nose) const {
    PlantTruth t;
    t.t_s = s.getTime();
    t.wheel_x_m = leg.tire.runway_x_m;
    t.speed_mps = leg.tire.heading_speed_mps;
    t.wheel_omega_radps = leg.tire.omega_radps;
    t.rolling_radius_m = leg.tire.loaded_radius_m;
    t.main_load_per_wheel_N = leg.tire.radial.load_N;
    t.slip = leg.tire.slip;
    t.brake_pressure_Pa = leg.pressure_Pa;
    t.force_slip = leg.tire.force_slip;
    t.friction_coefficient = leg.tire.mu;
    t.nose_wheel_omega_radps = nose.omega_radps;
    t.nose_wheel_radius_m = nose.loaded_radius_m;
    t.runway = &sc.runway;
    return t;
  }

  void checkFinite(const State& s) const {
    const SimTK::Vector& y = s.getY();
    for (int i = 0; i < y.size(); ++i) {
      if (!std::isfinite(y[i])) {
        std::ostringstream m;
        m << "the 3D multibody model's state became non-finite at t = " << s.getTime() << " s";
        throw SimulationError(m.str());
      }
    }
  }

  /// One controller sample at t_k (spec 6, 10): measure both main wheels, command both channels, hold.
  void tick(State& s, bool& terminate) {
    const double t = s.getTime();
    if (t <= last_tick_t + tolerance()) return;
    checkFinite(s);
    sys.system().realize(s, SimTK::Stage::Velocity);
    for (Wheel w : kWheels) {
      const double u = sys.wheel(w).getOneU(s, 0);
      if (withoutBackwardRotation(u) != u) {
        sys.wheel(w).setOneU(s, 0, withoutBackwardRotation(u));
        sys.system().realize(s, SimTK::Stage::Velocity);
      }
    }
    // The CG's location and the pitch once a sample (the state's positions do not change in it).
    const Vec3 cg = sys.cgLocation(s);
    const double x = cg[0] - x0_m, v = cgSpeed(s);
    const double v_end = sc.end.speed_mps;
    if (last_tick_t >= 0.0 && v <= v_end) {
      const EndCrossing at = interpolateEndCrossing(prev_t, prev_x, prev_v, t, x, v, v_end);
      end_t = at.t_s;
      end_x = at.x_m;
      ended = true;
      terminate = true;
      recordRow(s, end_t, end_x, v_end);
      return;
    }
    // The tip-back check before the roll: the roll angle (Z-Y-X) is meaningless near 90 deg of pitch, where it
    // jumps by 180 deg.
    const double pitch = sys.getPitch(s);
    tip_back_lift_off.checkTipBack(t, pitch);
    // Past the tipping point (the CG above the outer main contact: |roll| > atan((t / 2) / hc)) the aircraft rolls
    // over; the model has no wing or fuselage contact with the runway, so the run ends there (end_reason rolled_over).
    if (std::abs(sys.getRoll(s)) > std::atan(0.5 * sys.track() / sc.aircraft.geometry.cg_height_m)) {
      ended = rolled_over = true;
      end_t = t;
      end_x = x;
      end_v = v;
      terminate = true;
      recordRow(s, t, x, v);
      return;
    }
    const mb3d::LegReadout3d left = sys.readLeg(s, Wheel::Left), right = sys.readLeg(s, Wheel::Right);
    const mb3d::TireContact3d nose = sys.tire(Wheel::Nose).calcContact(s);
    tip_back_lift_off.checkLiftOff(
        t, cg[2], left.tire.radial.load_N > 0.0 || right.tire.radial.load_N > 0.0 || nose.radial.load_N > 0.0);
    const std::vector<PlantTruth> truths = {truthAt(s, left, nose), truthAt(s, right, nose)};
    // Touchdown starts: the wheels are still, each channel's touchdown protection holds its brake until spin-up.
    if (last_tick_t < 0.0) recorder.resetPortChannels(brakes, truths, sc, /*wheels_rolling=*/!sc.initial.touchdown);
    const std::vector<double> commands = recorder.samplePortChannels(brakes, truths, sc, x, v, nose.radial.load_N);
    // The spin-up drag of both main wheels until the brakes arm: the planar model's lumped leg's |Fx|.
    if (!brakes.isArmed())
      spin_up_drag_peak_N = std::max(spin_up_drag_peak_N, std::abs(left.tire.Fx_N + right.tire.Fx_N));
    for (int i = 0; i < 2; ++i) {
      held_command_Pa[i] = commands[i];
      valve[i].issue(t, commands[i]);
      sys.brake(kMainWheels[i]).setValveCommand(s, valve[i].delayedAt(t + tolerance()));
    }
    if (steered()) {
      // The pilot's law at the controller's rate, its angle held until the next sample (the rate limit allows
      // 0.02 deg a millisecond: the hold is far finer than the law's own dynamics, and it keeps the continuous
      // equations free of the law's limits).
      const PilotSteeringMeasurement m{cg[1], sys.getHeading(s), sys.getYawRate(s)};
      steer_angle_rad = pilotSteeringAngle(sc.nose_steering.pilot, steer_angle_rad, m,
                                           last_tick_t < 0.0 ? 0.0 : t - last_tick_t);
      sys.tire(Wheel::Nose).setSteerAngle(s, steer_angle_rad);
    }
    noteExtremes(s, pitch, cg, nose);
    prev_t = t;
    prev_x = x;
    prev_v = v;
    last_tick_t = t;
  }

  /// The summary's peaks at a sample, given its pitch and CG location.
  void noteExtremes(const State& s, double pitch, const Vec3& cg, const mb3d::TireContact3d& nose) {
    const double roll = sys.getRoll(s), heading = sys.getHeading(s);
    if (std::abs(pitch) > std::abs(pitch_peak_rad)) pitch_peak_rad = pitch;
    if (std::abs(roll) > std::abs(roll_peak_rad)) roll_peak_rad = roll;
    if (std::abs(heading) > std::abs(heading_peak_rad)) heading_peak_rad = heading;
    const double lateral = cg[1];
    if (std::abs(lateral) > std::abs(lateral_max_m)) lateral_max_m = lateral;
    // The rule of `left_runway` (README): the CG's deviation plus half the track beyond the runway's half width.
    if (std::abs(lateral) + 0.5 * sys.track() > sc.runway.halfWidth_m()) left_runway = true;
    const double nose_angle = headingAngleFromFuselage(nose.heading, heading);
    if (std::abs(nose_angle) > std::abs(nose_angle_peak_rad)) nose_angle_peak_rad = nose_angle;
    for (Wheel w : kWheels) stroke_peak_m[int(w)] = std::max(stroke_peak_m[int(w)], sys.oleo(w).getStroke(s));
  }

  void valveChange(State& s) {
    for (int i = 0; i < 2; ++i)
      sys.brake(kMainWheels[i]).setValveCommand(s, valve[i].delayedAt(s.getTime() + tolerance()));
  }

  void recordRow(const State& s, double t, double x, double v) {
    sys.system().realize(s, SimTK::Stage::Velocity);
    mb3d::LegReadout3d legs[3];
    for (Wheel w : kWheels) legs[int(w)] = sys.readLeg(s, w);
    const mb3d::LegReadout3d& left = legs[int(Wheel::Left)];
    OutputRow row;
    row.t_s = t;
    row.x_m = x;
    row.v_mps = v;
    row.wheel_omega_radps = left.tire.omega_radps;
    row.slip = left.tire.slip;
    row.mu = left.tire.mu;
    row.Fz_main_N = left.tire.radial.load_N;
    row.Fz_nose_N = legs[int(Wheel::Nose)].tire.radial.load_N;
    row.brake_pressure_Pa = left.pressure_Pa;
    row.brake_torque_Nm = left.brake_torque_Nm;
    row.command_pressure_Pa = held_command_Pa[0];
    row.runway = left.tire.segment->condition;
    for (Wheel w : kWheels) row.extra.push_back(legs[int(w)].stroke_m);
    for (Wheel w : kWheels) {
      const mb3d::TireContact3d& c = legs[int(w)].tire;
      for (double value : {c.slip, c.slip_angle_rad * kRadToDeg, c.Fx_N, c.Fy_N}) row.extra.push_back(value);
      if (w != Wheel::Nose) row.extra.push_back(c.radial.load_N);
    }
    for (Wheel w : kMainWheels) row.extra.push_back(legs[int(w)].pressure_Pa);
    for (double p : held_command_Pa) row.extra.push_back(p);
    const double heading = sys.getHeading(s);
    const Vec3 cg = sys.cgLocation(s);
    for (double value : {headingAngleFromFuselage(legs[int(Wheel::Nose)].tire.heading, heading) * kRadToDeg,
                         heading * kRadToDeg, sys.getYawRate(s) * kRadToDeg, cg[1], sys.getRoll(s) * kRadToDeg,
                         sys.getPitch(s) * kRadToDeg, cg[2]})
      row.extra.push_back(value);
    recorder.addRow(row);
    last_row_t = t;
  }
  void report(const State& s) {
    if (ended || s.getTime() <= last_row_t + tolerance()) return;
    recordRow(s, s.getTime(), cgX(s), cgSpeed(s));
  }
};

class ControllerTick final : public SimTK::PeriodicEventHandler {
 public:
  ControllerTick(RunContext* ctx, double h) : SimTK::PeriodicEventHandler(h), ctx_(ctx) {}
  void handleEvent(State& s, SimTK::Real, bool& terminate) const override { ctx_->tick(s, terminate); }

 private:
  RunContext* ctx_;  // not owned
};

class ValveDelayHandler final : public SimTK::ScheduledEventHandler {
 public:
  explicit ValveDelayHandler(RunContext* ctx) : ctx_(ctx) {}
  SimTK::Real getNextEventTime(const State& s, bool) const override {
    double next = SimTK::Infinity;
    for (const CommandDelayLine& v : ctx_->valve) {
      const double n = v.nextChangeAfter(s.getTime() + ctx_->tolerance());
      if (std::isfinite(n)) next = std::min(next, n);
    }
    return next;
  }
  void handleEvent(State& s, SimTK::Real, bool&) const override { ctx_->valveChange(s); }

 private:
  RunContext* ctx_;  // not owned
};

class OutputReporter final : public SimTK::PeriodicEventReporter {
 public:
  OutputReporter(RunContext* ctx, double dt) : SimTK::PeriodicEventReporter(dt), ctx_(ctx) {}
  void handleEvent(const State& s) const override { ctx_->report(s); }

 private:
  RunContext* ctx_;  // not owned
};

}  // namespace

void Multibody3dModel::checkStart(const LandingSetup& sc) const {
  if (sc.initial.touchdown) return;  // airborne: no trim
  mb3d::LandingSystem3dOptions options;
  options.tire_relaxation = sc.multibody.tire_relaxation;
  options.nose_steered = sc.nose_steering.mode == NoseSteeringMode::Pilot;
  const LandingSystem3d sys(sc.aircraft, sc.runway, sc.chute, options);
  (void)sys.makeTrimmedState(sc.initial.speed_mps);
}

RunRecord Multibody3dModel::run(const LandingSetup& sc, BrakePort& brakes, OutputSink& rows, ControlSink& samples) const {
  if (brakes.channelCount() != brakeChannels()) {
    throw InputError("model multibody3d brakes its left and right main wheels apart: it needs a brake system with 2 "
                     "channels (this one has " + std::to_string(brakes.channelCount()) + ")");
  }
  const MultibodyOptions& opt = sc.multibody;
  mb3d::LandingSystem3dOptions options;
  options.tire_relaxation = opt.tire_relaxation;
  options.nose_steered = sc.nose_steering.mode == NoseSteeringMode::Pilot;
  // Touchdown starts: the lift at the touchdown attitude is the scenario's fraction of the weight (spec 10, 14 CFR
  // 25.473), as in the planar model; ground starts keep the ground-roll lift of spec 3.
  const double pitch_rad = sc.initial.pitch_deg * SimTK::Pi / 180.0;
  if (sc.initial.touchdown)
    options.lift_slope_per_rad =
        touchdownLiftSlope(sc.aircraft, sc.initial.speed_mps, pitch_rad, sc.initial.lift_fraction);
  LandingSystem3d sys(sc.aircraft, sc.runway, sc.chute, options);
  RunRecord rec;
  rec.extra_columns = extraColumns();
  RunContext ctx{sc, sys, brakes, rec, RunRecorder(rec, rows, samples),
                 {CommandDelayLine(sc.aircraft.brake.delay_s, 0.0), CommandDelayLine(sc.aircraft.brake.delay_s, 0.0)}};

  const double h = brakes.samplePeriod();
  sys.system().addEventHandler(new ControllerTick(&ctx, h));
  const double delay_in_ticks = sc.aircraft.brake.delay_s / h;
  if (std::abs(delay_in_ticks - std::round(delay_in_ticks)) > 1e-6) sys.system().addEventHandler(new ValveDelayHandler(&ctx));
  sys.system().addEventReporter(new OutputReporter(&ctx, sc.output_sample_time_s));
  sys.system().realizeTopology();

  State s = sc.initial.touchdown
                ? sys.makeTouchdownState(sc.initial.speed_mps, sc.initial.sink_rate_mps, pitch_rad, sc.initial.height_m)
                : sys.makeTrimmedState(sc.initial.speed_mps);
  sys.setRunwayOrigin(s);
  sys.system().realize(s, SimTK::Stage::Velocity);
  ctx.x0_m = sys.cgLocation(s)[0];

  bool terminate = false;
  ctx.tick(s, terminate);
  ctx.report(s);

  std::unique_ptr<SimTK::Integrator> integ = makeIntegrator(opt.integrator, sys.system(), opt.fixed_step_s, h);
  integ->setAccuracy(opt.accuracy);
  if (opt.fixed_step_s > 0.0) integ->setFixedStepSize(opt.fixed_step_s);
  rec.integrator = "simbody-" + opt.integrator;
  SimTK::TimeStepper ts(sys.system(), *integ);
  ts.setReportAllSignificantStates(true);
  integ->setInternalStepLimit(kStepsBetweenBudgetChecks);
  ProgressBudgetLimits limits = opt.budget;
  if (opt.fixed_step_s > 0.0 && limits.max_steps_per_sim_s > 0.0)
    limits.max_steps_per_sim_s = std::max(limits.max_steps_per_sim_s, 2.0 / opt.fixed_step_s);
  ProgressBudget budget(limits, "multibody",
                        "the tire and strut stiffnesses (gear.main/nose.tire.stiffness_Npm, "
                        "strut.end_stop_stiffness_Npm) against the unsprung masses, gear.main/nose.wheel."
                        "spin_inertia_kgm2 and multibody.accuracy");
  try {
    ts.initialize(s);
    while (!integ->isSimulationOver() && integ->getTime() < sc.end.time_max_s) {
      ts.stepTo(sc.end.time_max_s);
      budget.check(integ->getTime(), integ->getNumStepsAttempted());
    }
  } catch (const SimulationError&) {
    throw;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& ex) {
    std::ostringstream m;
    m << "3D multibody integrator failure at t = " << integ->getTime() << " s: " << ex.what();
    throw SimulationError(m.str());
  }
  rec.steps = integ->getNumStepsTaken();
  rec.extra_summary["eom_evaluations"] = sys.system().getNumRealizationsOfThisStage(SimTK::Stage::Acceleration);
  const State& sf = integ->getState();
  double heading_end = 0.0;
  if (ctx.rolled_over) {
    ctx.recorder.endAtRollOver(ctx.end_t, ctx.end_x, ctx.end_v);
  } else if (ctx.ended) {
    ctx.recorder.endAtSpeed({ctx.end_t, ctx.end_x}, sc.end.speed_mps);
  } else {
    ctx.checkFinite(sf);
    sys.system().realize(sf, SimTK::Stage::Velocity);
    ctx.recorder.endAtTimeLimit(sf.getTime(), ctx.cgX(sf), ctx.cgSpeed(sf));
    ctx.report(sf);
  }
  sys.system().realize(sf, SimTK::Stage::Velocity);
  heading_end = sys.getHeading(sf);
  rec.extra_summary["pitch_peak_deg"] = ctx.pitch_peak_rad * kRadToDeg;
  rec.extra_summary["roll_peak_deg"] = ctx.roll_peak_rad * kRadToDeg;
  rec.extra_summary["heading_peak_deg"] = ctx.heading_peak_rad * kRadToDeg;
  rec.extra_summary["heading_end_deg"] = heading_end * kRadToDeg;
  rec.extra_summary["lateral_deviation_max_m"] = ctx.lateral_max_m;
  rec.extra_summary["left_runway"] = ctx.left_runway;
  rec.extra_summary["nose_wheel_angle_peak_deg"] = ctx.nose_angle_peak_rad * kRadToDeg;
  rec.extra_summary["strut_stroke_peak_m"] = {
      {"left", ctx.stroke_peak_m[0]}, {"right", ctx.stroke_peak_m[1]}, {"nose", ctx.stroke_peak_m[2]}};
  if (sc.initial.touchdown) rec.extra_summary["spin_up_drag_peak_N"] = ctx.spin_up_drag_peak_N;
  return rec;
}

}  // namespace lgsim
