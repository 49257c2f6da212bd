#include "models/multibody/multibody_model.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "models/ground_loads.hpp"
#include "gear_dynamics/wheel_brake.hpp"
#include "gear_dynamics/wheel_spin_submodel.hpp"
#include "models/multibody/landing_system.hpp"
#include "models/progress_budget.hpp"
#include "models/run_scaffold.hpp"

namespace lgsim {

using mb::Leg;
using mb::LandingSystem;
using SimTK::State;

namespace {

const double kRadToDeg = 180.0 / SimTK::Pi;

/// Runs `step` (which advances `integ`), turning any exception other than our own into a SimulationError that
/// names the time the integrator had reached: numerical trouble is an error with a message, never a crash.
template <class Step>
void withIntegratorErrors(const SimTK::Integrator& integ, Step&& step) {
  try {
    step();
  } catch (const SimulationError&) {
    throw;
  } catch (const std::exception& ex) {
    std::ostringstream m;
    m << "multibody integrator failure at t = " << integ.getTime() << " s: " << ex.what();
    throw SimulationError(m.str());
  }
}

/// The Simbody integrator returns to the caller after this many internal steps, so that the progress budget is
/// checked inside a controller period too (one stiff period could otherwise take forever).
constexpr int kStepsBetweenBudgetChecks = 256;

/// The multibody run's progress budget: the stiff parts are the tires' and struts' springs (and their end
/// stops) on light unsprung masses and the wheels' spin. A fixed step asks for 1 / fixed_step_s steps per
/// simulated second, which the budget allows (twice over).
ProgressBudget makeBudget(const MultibodyOptions& opt) {
  ProgressBudgetLimits limits = opt.budget;
  if (opt.fixed_step_s > 0.0 && limits.max_steps_per_sim_s > 0.0)
    limits.max_steps_per_sim_s = std::max(limits.max_steps_per_sim_s, 2.0 / opt.fixed_step_s);
  return ProgressBudget(limits, "multibody",
                        "the tire and strut stiffnesses (gear.main/nose.tire.stiffness_Npm, "
                        "strut.end_stop_stiffness_Npm) against the unsprung masses, gear.main/nose.wheel."
                        "spin_inertia_kgm2 and multibody.accuracy");
}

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
  TipBackAndLiftOffWatch tip_back_lift_off{sc};

  [[nodiscard]] double tolerance() const { return 1e-9 * brakes.samplePeriod(); }
  [[nodiscard]] double cgX(const State& s) const {
    return sys.matter().calcSystemMassCenterLocationInGround(s)[0] - x0_m;
  }
  [[nodiscard]] double cgSpeed(const State& s) const { return sys.matter().calcSystemMassCenterVelocityInGround(s)[0]; }

  [[nodiscard]] PlantTruth truthAt(const State& s, const mb::LegReadout& main) const {
    PlantTruth t;
    t.t_s = s.getTime();
    t.wheel_x_m = main.tire.runway_x_m;
    t.speed_mps = main.tire.hub_speed_mps;
    t.wheel_omega_radps = main.tire.omega_radps;
    t.rolling_radius_m = main.tire.loaded_radius_m;
    t.main_load_per_wheel_N = main.tire.radial.load_N / sys.legCount();
    t.slip = main.tire.slip;
    t.brake_pressure_Pa = main.pressure_Pa;
    t.force_slip = main.tire.force_slip;
    t.friction_coefficient = main.tire.mu;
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
    const double pitch = sys.getPitch(s);
    tip_back_lift_off.checkTipBack(t, pitch);
    const mb::LegReadout main = sys.readLeg(s, Leg::Main);
    const double nose_load_N = sys.tire(Leg::Nose).calcContact(s).radial.load_N;
    tip_back_lift_off.checkLiftOff(t, sys.matter().calcSystemMassCenterLocationInGround(s)[1],
                                main.tire.radial.load_N > 0.0 || nose_load_N > 0.0);
    const PlantTruth truth = truthAt(s, main);
    if (last_tick_t < 0.0) recorder.resetPort(brakes, truth, sc, /*wheels_rolling=*/!sc.initial.touchdown);
    held_command_Pa = recorder.samplePort(brakes, truth, sc, x, v, nose_load_N);
    valve.issue(t, held_command_Pa);
    sys.brake(Leg::Main).setValveCommand(s, valve.delayedAt(t + tolerance()));

    if (!brakes.isArmed()) spin_up_drag_peak_N = std::max(spin_up_drag_peak_N, std::abs(main.tire.longitudinal_N));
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
    row.runway = sc.runway.segmentAt(main.tire.runway_x_m, t).condition;
    row.extra = {main.stroke_m,
                 nose.stroke_m,
                 main.strut.total_N,
                 nose.strut.total_N,
                 main.tire.radial.load_N,
                 nose.tire.radial.load_N,
                 sys.getPitch(s) * kRadToDeg,
                 sys.getPitchRate(s) * kRadToDeg,
                 sys.matter().calcSystemMassCenterLocationInGround(s)[1]};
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


// ------------------------------------------------------------------------------------------- multirate
// multibody.coupling: multirate. Simbody advances the articulated bodies in macro steps of H = k h (k =
// macro_step_ticks, h the controller period); inside each, the wheel sub-model (gear_dynamics/
// wheel_spin_submodel.hpp: spin, relaxed slip, valve pressure, brake with stiction) of each leg advances at
// the controller rate with the hub's speed, the tire load and the pitch rate extrapolated linearly from the
// Simbody state at the macro step's start (values and rates at Stage::Acceleration), and the controller
// samples at every period h through the BrakePort. The sub-model's results go back to Simbody as loads held
// over the macro step: the load-weighted mean friction coefficient (Fx = -mu_mean Fz(t), so the longitudinal
// force follows Simbody's own load inside the step) and the mean brake-plus-bearing reaction on the strut.
// The record's samples inside a macro step get the plant's CG motion and gear loads by cubic Hermite
// interpolation between the macro step's two Simbody states (what the controller saw were the
// extrapolations; the slip and the wheel are the sub-model's own).

/// What the sub-model and the record need from a Simbody state realized to Stage::Acceleration.
struct Snapshot {
  double t = 0.0;
  double cg_x = 0.0, cg_v = 0.0, cg_a = 0.0;
  double pitch = 0.0, pitch_rate = 0.0, pitch_acc = 0.0;
  double hub_x[2] = {0, 0}, hub_v[2] = {0, 0}, hub_a[2] = {0, 0}, radius[2] = {0, 0};
  double load[2] = {0, 0}, load_rate[2] = {0, 0};
  double stroke[2] = {0, 0}, stroke_rate[2] = {0, 0};
};

/// Cubic Hermite interpolation on [0, H] from values and slopes at both ends.
double hermite(double f0, double d0, double f1, double d1, double H, double tau) {
  const double u = tau / H, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * f0 + (u3 - 2 * u2 + u) * H * d0 + (-2 * u3 + 3 * u2) * f1 + (u3 - u2) * H * d1;
}

class MultirateRun {
 public:
  MultirateRun(const LandingSetup& sc, LandingSystem& sys, BrakePort& brakes, RunRecord& rec, OutputSink& rows,
               ControlSink& samples)
      : sc_(sc), sys_(sys), brakes_(brakes), rec_(rec), recorder_(rec, rows, samples),
        valve_(sc.aircraft.brake.delay_s, 0.0), h_(brakes.samplePeriod()), k_(sc.multibody.macro_step_ticks),
        n_sub_(sc.multibody.wheel_substeps), weight_N_(sc.aircraft.weight_N()) {
    recorder_.holdSamples();  // a macro step's samples get the plant's interpolated values before they are final
    for (Leg leg : {Leg::Main, Leg::Nose}) {
      WheelSubmodelParams& p = params_[int(leg)];
      p.spin_inertia_kgm2 = sys.lumpedWheel(leg).spin_inertia_kgm2;
      p.bearing_damping_Nms = sys.lumpedWheel(leg).bearing_damping_Nms;
      p.tire_law = sys.lumpedTire(leg).relaxedSlipLaw();
      p.relaxation = sc.multibody.tire_relaxation;
      p.braked = leg == Leg::Main;
      p.brake = sys.lumpedBrake(leg);
    }
  }

  void run(State s) {
    const MultibodyOptions& opt = sc_.multibody;
    sys_.system().realize(s, SimTK::Stage::Velocity);
    x0_ = sys_.matter().calcSystemMassCenterLocationInGround(s)[0];
    for (Leg leg : {Leg::Main, Leg::Nose}) {
      WheelSubmodelState& w = wheel_[int(leg)];
      w.omega_radps = sys_.wheel(leg).getOneU(s, 0);
      w.kappa = sys_.tire(leg).getRelaxedSlip(s);
      w.pressure_Pa = sys_.brake(leg).getPressure(s);
    }
    std::unique_ptr<SimTK::Integrator> integ = makeIntegrator(opt.integrator, sys_.system(), opt.fixed_step_s, k_ * h_);
    integ->setAccuracy(opt.accuracy);
    if (opt.fixed_step_s > 0.0) integ->setFixedStepSize(opt.fixed_step_s);
    rec_.integrator = "simbody-" + opt.integrator;
    integ->setInternalStepLimit(kStepsBetweenBudgetChecks);
    ProgressBudget budget = makeBudget(opt);
    integ->initialize(s);
    const double tol = 1e-9 * h_;
    const double dt_row = sc_.output_sample_time_s;
    long tick = 0;      // global index of the next controller sample (t = tick h)
    long next_row = 0;  // index of the next output row (t = next_row dt_row)
    bool ended = false;
    double end_t = 0.0, end_x = 0.0;
    double prev_t = 0.0, prev_x = 0.0, prev_v = 0.0;
    bool have_prev = false;
    withIntegratorErrors(*integ, [&] {
      while (true) {
        const State& s0 = integ->getState();
        sys_.system().realize(s0, SimTK::Stage::Acceleration);
        checkFinite(s0);
        const Snapshot A = snapshot(s0);
        // As the monolithic coupling's tick, at each macro step's start (one controller period apart while a tire is
        // off the ground, as it is for an aircraft pitching up off the runway).
        tip_back_lift_off_.checkTipBack(A.t, A.pitch);
        tip_back_lift_off_.checkLiftOff(A.t, sys_.matter().calcSystemMassCenterLocationInGround(s0)[1],
                                     A.load[0] > 0.0 || A.load[1] > 0.0);
        const double t0 = A.t;
        if (t0 >= sc_.end.time_max_s - tol) break;
        const int ticks_left = int(std::floor((sc_.end.time_max_s - t0) / h_ + 1e-6));
        int k = std::max(1, std::min(macroTicks(A), ticks_left));
        // A macro step ends at the next output row when the row is on the sample grid, so that rows are read
        // from Simbody's own states (an interpolated state costs a State copy, about as much as 60 evaluations).
        {
          long r = next_row;
          while (double(r) * dt_row <= t0 + tol) ++r;
          const double to_row = double(r) * dt_row - t0;
          const long ticks_to_row = std::lround(to_row / h_);
          if (ticks_to_row >= 1 && std::abs(double(ticks_to_row) * h_ - to_row) < 1e-6 * h_ && ticks_to_row < k)
            k = int(ticks_to_row);
        }
        setInputs(A);
        WheelSubmodelIntegrals acc[2];
        ticks_.clear();
        int done = 0;  // ticks completed (sub-model advanced past them)
        for (int i = 0; i < k; ++i) {
          const double t = double(tick + i) * h_;
          const double tau = t - t0;
          const double v_cg = A.cg_v + A.cg_a * tau;
          const double x_cg = A.cg_x + A.cg_v * tau + 0.5 * A.cg_a * tau * tau;
          if (have_prev && v_cg <= sc_.end.speed_mps) {
            ended = true;
            break;
          }
          // The sample: the sub-model's wheels with the extrapolated airframe (spec 6, 10).
          const PlantTruth truth = truthAt(A, t, tau);
          if (tick + i == 0) recorder_.resetPort(brakes_, truth, sc_, /*wheels_rolling=*/!sc_.initial.touchdown);
          held_command_Pa_ = recorder_.samplePort(brakes_, truth, sc_, x_cg, v_cg, loadAt(A, Leg::Nose, tau));
          valve_.issue(t, held_command_Pa_);
          if (!brakes_.isArmed())
            spin_up_drag_peak_N_ =
                std::max(spin_up_drag_peak_N_, std::abs(frictionAt(Leg::Main, forceSlip(Leg::Main, tau), tau) *
                                                        loadAt(A, Leg::Main, tau)));
          ticks_.push_back({t, tau, recorder_.heldSampleCount() - 1, wheel_[0], wheel_[1], held_command_Pa_});
          advanceWheels(t0, tau, acc);
          ++done;
        }
        const double t1 = double(tick + done) * h_;
        if (done > 0) {
          const double span = t1 - t0;
          State& sa = integ->updAdvancedState();
          for (Leg leg : {Leg::Main, Leg::Nose}) {
            const WheelSubmodelIntegrals& a = acc[int(leg)];
            sys_.tire(leg).setHeldFriction(sa, a.load_Ns > 0.0 ? a.mu_load_Ns / a.load_Ns : 0.0);
            sys_.brake(leg).setHeldStrutTorque(sa, a.strut_torque_Nms / span);
            brake_work_J_[int(leg)] += a.brake_work_J;
            slip_work_J_[int(leg)] += a.slip_work_J;
          }
          integ->reinitialize(SimTK::Stage::Dynamics, false);
          ++macro_steps_;
          // Output rows inside the macro step (at its start from A's state, after it by interpolation).
          for (; double(next_row) * dt_row < t1 - tol; ++next_row) {
            const double tr = double(next_row) * dt_row;
            if (tr <= t0 + tol) {
              recordRow(s0, tr, nearestTick(tr));
            } else {
              // (stepTo may return at the start of the continuous interval without advancing.)
              while (integ->getTime() < tr - tol) {
                integ->stepTo(tr, t1);
                budget.check(integ->getTime(), integ->getNumStepsAttempted());
              }
              recordRow(integ->getState(), tr, nearestTick(tr));
            }
          }
          while (integ->getTime() < t1 - tol) {
            integ->stepTo(t1, t1);
            budget.check(integ->getTime(), integ->getNumStepsAttempted());
          }
        }
        const State& s1 = integ->getState();
        sys_.system().realize(s1, SimTK::Stage::Acceleration);
        const Snapshot B = snapshot(s1);
        // The record's samples: the plant's values, Hermite-interpolated inside the macro step.
        for (const TickInfo& ti : ticks_) {
          ControlSample& c = recorder_.heldSample(ti.control_ix);
          const double H = t1 - t0;
          if (ti.tau > tol && H > 0.0) {
            c.x_m = hermite(A.cg_x, A.cg_v, B.cg_x, B.cg_v, H, ti.tau);
            c.v_mps = hermite(A.cg_v, A.cg_a, B.cg_v, B.cg_a, H, ti.tau);
            c.Fz_main_N = hermite(A.load[0], A.load_rate[0], B.load[0], B.load_rate[0], H, ti.tau) / sys_.legCount();
            c.Fz_nose_N = hermite(A.load[1], A.load_rate[1], B.load[1], B.load_rate[1], H, ti.tau);
          }
          const double pitch = H > 0.0 ? hermite(A.pitch, A.pitch_rate, B.pitch, B.pitch_rate, H, ti.tau) : A.pitch;
          if (std::abs(pitch) > std::abs(pitch_peak_rad_)) pitch_peak_rad_ = pitch;
          for (int l = 0; l < 2; ++l) {
            const double st =
                H > 0.0 ? hermite(A.stroke[l], A.stroke_rate[l], B.stroke[l], B.stroke_rate[l], H, ti.tau) : A.stroke[l];
            stroke_peak_m_[l] = std::max(stroke_peak_m_[l], st);
          }
          prev_t = ti.t;
          prev_x = c.x_m;
          prev_v = c.v_mps;
          have_prev = true;
        }
        recorder_.flushSamples();  // final now
        tick += done;
        if (ended) {
          const EndCrossing at = interpolateEndCrossing(prev_t, prev_x, prev_v, B.t, B.cg_x, B.cg_v, sc_.end.speed_mps);
          end_t = at.t_s;
          end_x = at.x_m;
          recordRow(s1, end_t, {B.t, 0.0, 0, wheel_[0], wheel_[1], held_command_Pa_}, end_x, sc_.end.speed_mps);
          break;
        }
      }
    });
    rec_.steps = integ->getNumStepsTaken();
    rec_.extra_summary["eom_evaluations"] = sys_.system().getNumRealizationsOfThisStage(SimTK::Stage::Acceleration);
    if (ended) {
      recorder_.endAtSpeed({end_t, end_x}, sc_.end.speed_mps);
    } else {
      const State& sf = integ->getState();
      checkFinite(sf);
      sys_.system().realize(sf, SimTK::Stage::Velocity);
      const double x = sys_.matter().calcSystemMassCenterLocationInGround(sf)[0] - x0_;
      const double v = sys_.matter().calcSystemMassCenterVelocityInGround(sf)[0];
      recorder_.endAtTimeLimit(sf.getTime(), x, v);
      if (recorder_.rowCount() == 0 || sf.getTime() > recorder_.lastRowTime() + tol)
        recordRow(sf, sf.getTime(), {sf.getTime(), 0.0, 0, wheel_[0], wheel_[1], held_command_Pa_});
    }
    rec_.extra_summary["pitch_peak_deg"] = pitch_peak_rad_ * kRadToDeg;
    rec_.extra_summary["strut_stroke_peak_m"] = {{"main", stroke_peak_m_[0]}, {"nose", stroke_peak_m_[1]}};
    if (sc_.initial.touchdown) rec_.extra_summary["spin_up_drag_peak_N"] = spin_up_drag_peak_N_;
  }

 private:
  struct TickInfo {
    double t, tau;
    size_t control_ix;              // in the recorder's held samples
    WheelSubmodelState main, nose;  // at t, before the sub-model advanced past it
    double command_Pa;              // held after the sample
  };

  void checkFinite(const State& s) const {
    const SimTK::Vector& y = s.getY();
    bool ok = true;
    for (int i = 0; i < y.size(); ++i) ok = ok && std::isfinite(y[i]);
    for (const WheelSubmodelState& w : wheel_)
      ok = ok && std::isfinite(w.omega_radps) && std::isfinite(w.kappa) && std::isfinite(w.pressure_Pa);
    if (!ok) {
      std::ostringstream m;
      m << "the multibody model's state became non-finite at t = " << s.getTime() << " s";
      throw SimulationError(m.str());
    }
  }

  Snapshot snapshot(const State& s) const {
    Snapshot a;
    a.t = s.getTime();
    const SimTK::SimbodyMatterSubsystem& matter = sys_.matter();
    a.cg_x = matter.calcSystemMassCenterLocationInGround(s)[0] - x0_;
    a.cg_v = matter.calcSystemMassCenterVelocityInGround(s)[0];
    a.cg_a = matter.calcSystemMassCenterAccelerationInGround(s)[0];
    a.pitch = sys_.getPitch(s);
    a.pitch_rate = sys_.getPitchRate(s);
    a.pitch_acc = sys_.fuselage().getOneUDot(s, 0);
    for (Leg leg : {Leg::Main, Leg::Nose}) {
      const int l = int(leg);
      const SimTK::MobilizedBody::Pin& w = sys_.wheel(leg);
      const SimTK::Vec3& p = w.getBodyOriginLocation(s);
      const SimTK::Vec3& v = w.getBodyOriginVelocity(s);
      const SimTK::Vec3& acc = w.getBodyOriginAcceleration(s);
      a.hub_x[l] = p[0];
      a.hub_v[l] = v[0];
      a.hub_a[l] = acc[0];
      const TireParams& tp = sys_.lumpedTire(leg);
      a.radius[l] = std::min(p[1], tp.free_radius_m);
      a.load[l] = calcTireRadialForce(tp, p[1], v[1]).load_N;
      // dFz/dt along the motion (one-sided difference of the radial law along (height, vertical speed)).
      const double eps = 1e-6;
      a.load_rate[l] = (calcTireRadialForce(tp, p[1] + eps * v[1], v[1] + eps * acc[1]).load_N - a.load[l]) / eps;
      a.stroke[l] = sys_.oleo(leg).getStroke(s);
      a.stroke_rate[l] = sys_.oleo(leg).getStrokeRate(s);
    }
    return a;
  }

  /// Ticks in the macro step that starts at A: k, or one while a tire is off the ground or its load changes
  /// faster than the linear extrapolation can follow (more than load_change x weight over k periods), or a
  /// wheel slides deep (|slip| > deep_slip: spin-up, skids), where the friction changes within milliseconds.
  [[nodiscard]] int macroTicks(const Snapshot& A) const {
    const double H = k_ * h_;
    for (Leg leg : {Leg::Main, Leg::Nose}) {
      const int l = int(leg);
      if (A.load[l] <= 0.0) return 1;
      if (std::abs(A.load_rate[l]) * H > sc_.multibody.macro_load_change * weight_N_) return 1;
      const double omega_g = wheel_[l].omega_radps - A.pitch_rate;
      if (std::abs(kinematicSlip(A.hub_v[l], omega_g, A.radius[l])) > sc_.multibody.macro_deep_slip) return 1;
    }
    return k_;
  }

  void setInputs(const Snapshot& A) {
    for (int l = 0; l < 2; ++l) {
      WheelSubmodelInputs& in = inputs_[l];
      in.hub_speed_mps = A.hub_v[l];
      in.hub_accel_mps2 = A.hub_a[l];
      in.load_N = A.load[l];
      in.load_rate_Nps = A.load_rate[l];
      in.pitch_rate_radps = A.pitch_rate;
      in.pitch_accel_radps2 = A.pitch_acc;
      in.radius_m = A.radius[l];
      hub_x0_[l] = A.hub_x[l];
    }
    t0_ = A.t;
  }

  [[nodiscard]] double loadAt(const Snapshot& A, Leg leg, double tau) const {
    return std::max(A.load[int(leg)] + A.load_rate[int(leg)] * tau, 0.0);
  }
  [[nodiscard]] double hubSpeedAt(Leg leg, double tau) const {
    return inputs_[int(leg)].hub_speed_mps + inputs_[int(leg)].hub_accel_mps2 * tau;
  }
  [[nodiscard]] double hubXAt(Leg leg, double tau) const {
    const WheelSubmodelInputs& in = inputs_[int(leg)];
    return hub_x0_[int(leg)] + in.hub_speed_mps * tau + 0.5 * in.hub_accel_mps2 * tau * tau;
  }
  [[nodiscard]] double groundOmega(Leg leg, double tau) const {
    const WheelSubmodelInputs& in = inputs_[int(leg)];
    return wheel_[int(leg)].omega_radps - (in.pitch_rate_radps + in.pitch_accel_radps2 * tau);
  }
  [[nodiscard]] double kinematicSlipAt(Leg leg, double tau) const {
    return kinematicSlip(hubSpeedAt(leg, tau), groundOmega(leg, tau), inputs_[int(leg)].radius_m);
  }
  [[nodiscard]] double forceSlip(Leg leg, double tau) const {
    if (!sc_.multibody.tire_relaxation) return kinematicSlipAt(leg, tau);
    const double kappa = wheel_[int(leg)].kappa;
    const WheelSubmodelInputs& in = inputs_[int(leg)];
    return relaxedTireSlip(params_[int(leg)].tire_law, kappa, frictionAt(leg, kappa, tau), in.friction_slope,
                           hubSpeedAt(leg, tau), groundOmega(leg, tau), in.radius_m)
        .force_slip;
  }
  [[nodiscard]] double frictionAt(Leg leg, double slip, double tau) const {
    return sc_.runway.segmentAt(sys_.runwayX(hubXAt(leg, tau)), t0_ + tau).tire.mu(slip);
  }

  PlantTruth truthAt(const Snapshot& A, double t, double tau) const {
    PlantTruth tr;
    tr.t_s = t;
    tr.wheel_x_m = sys_.runwayX(hubXAt(Leg::Main, tau));
    tr.speed_mps = hubSpeedAt(Leg::Main, tau);
    tr.wheel_omega_radps = groundOmega(Leg::Main, tau);
    tr.rolling_radius_m = inputs_[0].radius_m;
    tr.main_load_per_wheel_N = loadAt(A, Leg::Main, tau) / sys_.legCount();
    tr.slip = kinematicSlipAt(Leg::Main, tau);
    tr.brake_pressure_Pa = wheel_[0].pressure_Pa;
    tr.force_slip = forceSlip(Leg::Main, tau);
    tr.friction_coefficient = frictionAt(Leg::Main, tr.force_slip, tau);
    tr.nose_wheel_omega_radps = groundOmega(Leg::Nose, tau);
    tr.nose_wheel_radius_m = inputs_[1].radius_m;
    tr.runway = &sc_.runway;
    return tr;
  }

  /// Both wheels over one controller period from tau (the valve's command changes split the period).
  void advanceWheels(double t0, double tau, WheelSubmodelIntegrals acc[2]) {
    const double tol = 1e-9 * h_;
    double a = tau;
    const double b = tau + h_;
    while (a < b - tol) {
      const double t = t0 + a;
      const double cmd = valve_.delayedAt(t + tol);
      const double next = valve_.nextChangeAfter(t + tol);
      const double e = std::min(b, next - t0);
      const int steps = std::max(1, int(std::ceil((e - a) / h_ * n_sub_ - 1e-6)));
      inputs_[0].valve_command_Pa = cmd;
      for (Leg leg : {Leg::Main, Leg::Nose}) {
        const int l = int(leg);
        auto mu = [this, leg](double slip, double at) { return frictionAt(leg, slip, at); };
        // Below the tire's blend speed the friction follows the kinematic slip, which is stiff (M4): more steps.
        const PacejkaCoefficients& tire = sc_.runway.segmentAt(sys_.runwayX(hubXAt(leg, a)), t0 + a).tire;
        inputs_[l].friction_slope = tire.B * tire.C * tire.D;
        const int n = stableWheelSubsteps(params_[l], inputs_[l], wheel_[l], tire.mu(wheel_[l].kappa), a, e - a, steps);
        advanceWheelSubmodel(params_[l], inputs_[l], mu, wheel_[l], acc[l], a, (e - a) / n, n);
      }
      a = e;
    }
  }

  const TickInfo& nearestTick(double t) const {
    const TickInfo* best = &ticks_.front();
    for (const TickInfo& ti : ticks_)
      if (ti.t <= t + 1e-9 * h_) best = &ti;
    return *best;
  }

  void recordRow(const State& s, double t, const TickInfo& ti, double x = NAN, double v = NAN) {
    sys_.system().realize(s, SimTK::Stage::Velocity);
    const SimTK::SimbodyMatterSubsystem& matter = sys_.matter();
    const double n = sys_.legCount();
    OutputRow row;
    row.t_s = t;
    row.x_m = std::isnan(x) ? matter.calcSystemMassCenterLocationInGround(s)[0] - x0_ : x;
    row.v_mps = std::isnan(v) ? matter.calcSystemMassCenterVelocityInGround(s)[0] : v;
    const SimTK::MobilizedBody::Pin& mw = sys_.wheel(Leg::Main);
    const double hub_v = mw.getBodyOriginVelocity(s)[0];
    const double hub_x = mw.getBodyOriginLocation(s)[0];
    const double pitch_rate = sys_.getPitchRate(s);
    const TireRadialForce main_radial = sys_.tire(Leg::Main).calcRadial(s);
    const TireRadialForce nose_radial = sys_.tire(Leg::Nose).calcRadial(s);
    const double R = std::min(mw.getBodyOriginLocation(s)[1], sys_.lumpedTire(Leg::Main).free_radius_m);
    const double omega_g = ti.main.omega_radps - pitch_rate;
    const double slip = kinematicSlip(hub_v, omega_g, R);
    const RunwaySegment& seg = sc_.runway.segmentAt(sys_.runwayX(hub_x), s.getTime());
    const double force_slip =
        sc_.multibody.tire_relaxation
            ? relaxedTireSlip(params_[0].tire_law, ti.main.kappa, seg.tire.mu(ti.main.kappa),
                              seg.tire.B * seg.tire.C * seg.tire.D, hub_v, omega_g, R)
                  .force_slip
            : slip;
    const double mu = seg.tire.mu(force_slip);
    const WheelSubmodelParams& p = params_[0];
    const double Tb = brakeTorqueOnWheel(ti.main.omega_radps, mu * main_radial.load_N * R, p.bearing_damping_Nms,
                                         brakeTorqueCapacity(p.brake, ti.main.pressure_Pa));
    row.wheel_omega_radps = omega_g;
    row.slip = slip;
    row.mu = mu;
    row.Fz_main_N = main_radial.load_N / n;
    row.Fz_nose_N = nose_radial.load_N;
    row.brake_pressure_Pa = ti.main.pressure_Pa;
    row.brake_torque_Nm = Tb / n;
    row.command_pressure_Pa = ti.command_Pa;
    row.runway = seg.condition;
    row.extra = {sys_.oleo(Leg::Main).getStroke(s),
                 sys_.oleo(Leg::Nose).getStroke(s),
                 sys_.oleo(Leg::Main).calcStrutForce(s).total_N,
                 sys_.oleo(Leg::Nose).calcStrutForce(s).total_N,
                 main_radial.load_N,
                 nose_radial.load_N,
                 sys_.getPitch(s) * kRadToDeg,
                 pitch_rate * kRadToDeg,
                 matter.calcSystemMassCenterLocationInGround(s)[1]};
    recorder_.addRow(row);
  }

  const LandingSetup& sc_;
  LandingSystem& sys_;
  BrakePort& brakes_;
  RunRecord& rec_;
  RunRecorder recorder_;
  CommandDelayLine valve_;
  double h_;
  int k_, n_sub_;
  double weight_N_;
  WheelSubmodelParams params_[2];
  WheelSubmodelState wheel_[2];
  WheelSubmodelInputs inputs_[2];
  double hub_x0_[2] = {0, 0};
  double t0_ = 0.0;
  double x0_ = 0.0;
  TipBackAndLiftOffWatch tip_back_lift_off_{sc_};
  double held_command_Pa_ = 0.0;
  std::vector<TickInfo> ticks_;
  long macro_steps_ = 0;
  double pitch_peak_rad_ = 0.0;
  double stroke_peak_m_[2] = {0.0, 0.0};
  double spin_up_drag_peak_N_ = 0.0;
  double brake_work_J_[2] = {0, 0}, slip_work_J_[2] = {0, 0};
};

}  // namespace

void MultibodyModel::checkStart(const LandingSetup& sc) const {
  if (sc.initial.touchdown) return;  // airborne: no trim
  const LandingSystem sys(sc.aircraft, sc.runway, sc.chute,
                          {true, sc.multibody.tire_relaxation, 0.0, sc.multibody.coupling == "multirate"});
  (void)sys.makeTrimmedState(sc.initial.speed_mps);
}

RunRecord MultibodyModel::run(const LandingSetup& sc, BrakePort& brakes, OutputSink& rows,
                              ControlSink& samples) const {
  const MultibodyOptions& opt = sc.multibody;
  if (opt.coupling == "multirate") return runMultirate(sc, brakes, rows, samples);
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
  RunContext ctx{sc, sys, brakes, rec, RunRecorder(rec, rows, samples), CommandDelayLine(sc.aircraft.brake.delay_s, 0.0)};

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
  sys.setRunwayOrigin(s);  // spec 10: from_m is the main contact's travel since the start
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
  // The time stepper returns at every significant state (and after kStepsBetweenBudgetChecks internal steps)
  // so that the budget is checked; it continues from where it returned, so the trajectory is the same.
  ts.setReportAllSignificantStates(true);
  integ->setInternalStepLimit(kStepsBetweenBudgetChecks);
  ProgressBudget budget = makeBudget(opt);
  withIntegratorErrors(*integ, [&] {
    ts.initialize(s);
    while (!integ->isSimulationOver() && integ->getTime() < sc.end.time_max_s) {
      ts.stepTo(sc.end.time_max_s);
      budget.check(integ->getTime(), integ->getNumStepsAttempted());
    }
  });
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

RunRecord MultibodyModel::runMultirate(const LandingSetup& sc, BrakePort& brakes, OutputSink& rows,
                                       ControlSink& samples) const {
  const double lift_slope =
      sc.initial.touchdown ? touchdownLiftSlope(sc.aircraft, sc.initial.speed_mps, sc.initial.pitch_deg * SimTK::Pi / 180.0,
                                                sc.initial.lift_fraction)
                           : 0.0;
  LandingSystem sys(sc.aircraft, sc.runway, sc.chute, {true, sc.multibody.tire_relaxation, lift_slope, /*multirate=*/true});
  RunRecord rec;
  rec.extra_columns = {"strut_stroke_main_m", "strut_stroke_nose_m", "strut_force_main_gear_N",
                       "strut_force_nose_gear_N", "tire_load_main_gear_N", "tire_load_nose_gear_N",
                       "pitch_deg", "pitch_rate_degps", "cg_height_m"};
  State s = sc.initial.touchdown
                ? sys.makeTouchdownState(sc.initial.speed_mps, sc.initial.sink_rate_mps,
                                         sc.initial.pitch_deg * SimTK::Pi / 180.0, sc.initial.height_m)
                : sys.makeTrimmedState(sc.initial.speed_mps);
  sys.setRunwayOrigin(s);  // spec 10: from_m is the main contact's travel since the start
  MultirateRun(sc, sys, brakes, rec, rows, samples).run(s);
  return rec;
}

}  // namespace lgsim
