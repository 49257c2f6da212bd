#include "models/multibody/multibody_model.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "models/ground_loads.hpp"
#include "gear_dynamics/wheel_brake.hpp"
#include "models/multibody/landing_system.hpp"
#include "models/run_scaffold.hpp"

namespace lgsim {

using mb::Leg;
using mb::LandingSystem;
using SimTK::State;

namespace {

const double kRadToDeg = 180.0 / SimTK::Pi;

std::unique_ptr<SimTK::Integrator> makeIntegrator(const std::string& name, const SimTK::MultibodySystem& system,
                                                  double fixed_step_s, double controller_period_s) {
  if (name == "rk_merson") return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  if (name == "rk2") return std::make_unique<SimTK::RungeKutta2Integrator>(system);
  if (name == "explicit_euler") return std::make_unique<SimTK::ExplicitEulerIntegrator>(system);
  if (name == "rk3") return std::make_unique<SimTK::RungeKutta3Integrator>(system);
  if (name == "rk_feldberg") return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
  if (name == "semi_explicit_euler2") return std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
  if (name == "semi_explicit_euler") {
    // No error control: a fixed step (multibody.fixed_step_s, default the controller period).
    const double h = fixed_step_s > 0.0 ? fixed_step_s : controller_period_s;
    return std::make_unique<SimTK::SemiExplicitEulerIntegrator>(system, h);
  }
  if (name == "verlet") return std::make_unique<SimTK::VerletIntegrator>(system);
  if (name == "cpodes") return std::make_unique<SimTK::CPodesIntegrator>(system);
  throw InputError("unknown multibody integrator '" + name + "' (one of multibodyIntegratorNames())");
}

/// Everything a run's event handlers share: the system, the controller, the valve and the record.
/// The handlers hold a non-owning pointer to it; it lives on MultibodyModel::run's stack.
struct RunContext {
  const LandingSetup& sc;
  LandingSystem& sys;
  BrakePort& brakes;
  RunRecord& rec;
  RunRecorder recorder;
  CommandDelayLine valve;
  double held_command_Pa = 0.0;
  double x0_m = 0.0;
  double last_tick_t = -1.0, last_row_t = -1.0;
  double prev_t = 0.0, prev_x = 0.0, prev_v = 0.0;
  bool ended = false;
  double end_t = 0.0, end_x = 0.0;
  // Peaks for the summary.
  double pitch_peak_rad = 0.0;
  double stroke_peak_m[2] = {0.0, 0.0};
  double spin_up_drag_peak_N = 0.0;

  [[nodiscard]] double tolerance() const { return 1e-9 * brakes.samplePeriod(); }
  [[nodiscard]] double cgX(const State& s) const {
    return sys.matter().calcSystemMassCenterLocationInGround(s)[0] - x0_m;
  }
  [[nodiscard]] double cgSpeed(const State& s) const { return sys.matter().calcSystemMassCenterVelocityInGround(s)[0]; }

  [[nodiscard]] PlantTruth truthAt(const State& s, const mb::LegReadout& main) const {
    PlantTruth t;
    t.t_s = s.getTime();
    t.wheel_x_m = main.tire.hub_x_m;
    t.speed_mps = main.tire.hub_speed_mps;
    t.wheel_omega_radps = main.tire.omega_radps;
    t.rolling_radius_m = main.tire.loaded_radius_m;
    t.main_load_per_wheel_N = main.tire.radial.load_N / sys.legCount();
    t.slip = main.tire.slip;
    t.brake_pressure_Pa = main.pressure_Pa;
    // The free nose wheel (the sensors' nose_wheel ground-speed reference): its rolling rate in ground and
    // loaded radius, the same conventions as the braked wheel's.
    const mb::TireContact nose = sys.tire(Leg::Nose).calcContact(s);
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
        m << "the multibody model's state became non-finite at t = " << s.getTime() << " s";
        throw SimulationError(m.str());
      }
    }
  }

  /// One controller sample at t_k (spec 6, 10): measure, command, hold.
  void tick(State& s, bool& terminate) {
    const double t = s.getTime();
    if (t <= last_tick_t + tolerance()) return;  // already sampled at this instant
    checkFinite(s);
    sys.system().realize(s, SimTK::Stage::Velocity);
    // The brake holds a stopped wheel and never turns it backwards (gear_dynamics/wheel_brake.hpp).
    for (Leg leg : {Leg::Main, Leg::Nose}) {
      const double u = sys.wheel(leg).getOneU(s, 0);
      if (withoutBackwardRotation(u) != u) {
        sys.wheel(leg).setOneU(s, 0, withoutBackwardRotation(u));
        sys.system().realize(s, SimTK::Stage::Velocity);
      }
    }
    const double x = cgX(s), v = cgSpeed(s);
    const double v_end = sc.end.speed_mps;
    if (last_tick_t >= 0.0 && v <= v_end) {
      // End speed crossed since the last sample (samples are h apart).
      const EndCrossing at = interpolateEndCrossing(prev_t, prev_x, prev_v, t, x, v, v_end);
      end_t = at.t_s;
      end_x = at.x_m;
      ended = true;
      terminate = true;
      recordRow(s, end_t, end_x, v_end);
      return;
    }
    const mb::LegReadout main = sys.readLeg(s, Leg::Main);
    const PlantTruth truth = truthAt(s, main);
    if (last_tick_t < 0.0) brakes.reset(truth, sc.pilot_pressure_Pa, /*wheels_rolling=*/!sc.initial.touchdown);
    held_command_Pa =
        recorder.samplePort(brakes, truth, sc.pilot_pressure_Pa, x, v, sys.tire(Leg::Nose).calcContact(s).radial.load_N);
    valve.issue(t, held_command_Pa);
    sys.brake(Leg::Main).setValveCommand(s, valve.delayedAt(t + tolerance()));

    if (!brakes.isArmed()) spin_up_drag_peak_N = std::max(spin_up_drag_peak_N, std::abs(main.tire.longitudinal_N));
    const double pitch = sys.getPitch(s);
    if (std::abs(pitch) > std::abs(pitch_peak_rad)) pitch_peak_rad = pitch;
    for (Leg leg : {Leg::Main, Leg::Nose})
      stroke_peak_m[int(leg)] = std::max(stroke_peak_m[int(leg)], sys.oleo(leg).getStroke(s));
    prev_t = t;
    prev_x = x;
    prev_v = v;
    last_tick_t = t;
  }

  /// The valve's delayed command reaches the valve (only when the delay is not a multiple of h).
  void valveChange(State& s) { sys.brake(Leg::Main).setValveCommand(s, valve.delayedAt(s.getTime() + tolerance())); }

  void recordRow(const State& s, double t, double x, double v) {
    sys.system().realize(s, SimTK::Stage::Velocity);
    const mb::LegReadout main = sys.readLeg(s, Leg::Main);
    const mb::LegReadout nose = sys.readLeg(s, Leg::Nose);
    const double n = sys.legCount();
    OutputRow row;
    row.t_s = t;
    row.x_m = x;
    row.v_mps = v;
    row.wheel_omega_radps = main.tire.omega_radps;
    row.slip = main.tire.slip;
    row.mu = main.tire.mu;
    row.Fz_main_N = main.tire.radial.load_N / n;  // per braked wheel, as in the reduced model
    row.Fz_nose_N = nose.tire.radial.load_N;
    row.brake_pressure_Pa = main.pressure_Pa;
    row.brake_torque_Nm = main.brake_torque_Nm / n;
    row.command_pressure_Pa = held_command_Pa;
    row.runway = sc.runway.segmentAt(main.tire.hub_x_m, t).condition;
    row.extra = {main.stroke_m,
                 nose.stroke_m,
                 main.strut.total_N,
                 nose.strut.total_N,
                 main.tire.radial.load_N,
                 nose.tire.radial.load_N,
                 sys.getPitch(s) * kRadToDeg,
                 sys.getPitchRate(s) * kRadToDeg,
                 sys.matter().calcSystemMassCenterLocationInGround(s)[1]};
    recorder.addRow(std::move(row));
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
    const double next = ctx_->valve.nextChangeAfter(s.getTime() + ctx_->tolerance());
    return std::isfinite(next) ? next : SimTK::Infinity;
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

RunRecord MultibodyModel::run(const LandingSetup& sc, BrakePort& brakes) const {
  const MultibodyOptions& opt = sc.multibody;
  // Touchdown starts: the lift at the touchdown attitude is the scenario's fraction of the weight (spec 10,
  // 14 CFR 25.473); ground starts keep the ground-roll lift of spec 3.
  const double lift_slope =
      sc.initial.touchdown ? touchdownLiftSlope(sc.aircraft, sc.initial.speed_mps, sc.initial.pitch_deg * SimTK::Pi / 180.0,
                                                sc.initial.lift_fraction)
                           : 0.0;
  LandingSystem sys(sc.aircraft, sc.runway, sc.chute, {true, opt.tire_relaxation, lift_slope});
  RunRecord rec;
  rec.extra_columns = {"strut_stroke_main_m", "strut_stroke_nose_m", "strut_force_main_gear_N",
                       "strut_force_nose_gear_N", "tire_load_main_gear_N", "tire_load_nose_gear_N",
                       "pitch_deg", "pitch_rate_degps", "cg_height_m"};
  RunContext ctx{sc, sys, brakes, rec, RunRecorder(rec), CommandDelayLine(sc.aircraft.brake.delay_s, 0.0)};

  const double h = brakes.samplePeriod();
  // Handlers are owned by the system (addEventHandler takes ownership).
  sys.system().addEventHandler(new ControllerTick(&ctx, h));
  const double delay_in_ticks = sc.aircraft.brake.delay_s / h;
  if (std::abs(delay_in_ticks - std::round(delay_in_ticks)) > 1e-6)
    sys.system().addEventHandler(new ValveDelayHandler(&ctx));
  sys.system().addEventReporter(new OutputReporter(&ctx, sc.output_sample_time_s));
  // Optional live view (lgsim run --visualize): Simbody's visualizer, a frame every 1/30 s of simulated time.
  std::unique_ptr<SimTK::Visualizer> viz;
  if (opt.visualize) {
    try {
      viz = std::make_unique<SimTK::Visualizer>(sys.system());
      viz->setMode(SimTK::Visualizer::PassThrough);  // draws in the reporter (RealTime's drawing thread outlives the run)
      viz->setShowSimTime(true);
      sys.system().addEventReporter(new SimTK::Visualizer::Reporter(*viz, 1.0 / 30.0));
    } catch (const std::exception& e) {
      std::cerr << "visualize: Simbody's visualizer did not start (" << e.what() << "); running without it\n";
      viz.reset();
    }
  }
  sys.system().realizeTopology();

  State s = sc.initial.touchdown
                ? sys.makeTouchdownState(sc.initial.speed_mps, sc.initial.sink_rate_mps,
                                         sc.initial.pitch_deg * SimTK::Pi / 180.0, sc.initial.height_m)
                : sys.makeTrimmedState(sc.initial.speed_mps);
  sys.system().realize(s, SimTK::Stage::Velocity);
  ctx.x0_m = sys.matter().calcSystemMassCenterLocationInGround(s)[0];

  bool terminate = false;
  ctx.tick(s, terminate);  // the first sample at t = 0 (brakes applied, or touchdown protection armed)
  ctx.report(s);

  std::unique_ptr<SimTK::Integrator> integ = makeIntegrator(opt.integrator, sys.system(), opt.fixed_step_s, h);
  integ->setAccuracy(opt.accuracy);
  if (opt.fixed_step_s > 0.0) integ->setFixedStepSize(opt.fixed_step_s);
  rec.integrator = "simbody-" + opt.integrator;
  SimTK::TimeStepper ts(sys.system(), *integ);
  ts.setReportAllSignificantStates(false);
  try {
    ts.initialize(s);
    ts.stepTo(sc.end.time_max_s);
  } catch (const SimulationError&) {
    throw;
  } catch (const std::exception& ex) {
    std::ostringstream m;
    m << "multibody integrator failure at t = " << integ->getTime() << " s: " << ex.what();
    throw SimulationError(m.str());
  }
  rec.steps = integ->getNumStepsTaken();
  rec.extra_summary["eom_evaluations"] = sys.system().getNumRealizationsOfThisStage(SimTK::Stage::Acceleration);
  const State& sf = integ->getState();
  if (ctx.ended) {
    ctx.recorder.endAtSpeed({ctx.end_t, ctx.end_x}, sc.end.speed_mps);
  } else {
    ctx.checkFinite(sf);
    sys.system().realize(sf, SimTK::Stage::Velocity);
    ctx.recorder.endAtTimeLimit(sf.getTime(), ctx.cgX(sf), ctx.cgSpeed(sf));
    ctx.report(sf);
  }
  rec.extra_summary["pitch_peak_deg"] = ctx.pitch_peak_rad * kRadToDeg;
  rec.extra_summary["strut_stroke_peak_m"] = {{"main", ctx.stroke_peak_m[0]}, {"nose", ctx.stroke_peak_m[1]}};
  if (sc.initial.touchdown) rec.extra_summary["spin_up_drag_peak_N"] = ctx.spin_up_drag_peak_N;
  return rec;
}

}  // namespace lgsim
