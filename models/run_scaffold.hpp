// What both landing-roll models do the same way around their equations: sample the brake port and hand the
// control sample on, note the brake application, add output rows, and end the run where the speed crosses
// the end speed (interpolated between two samples). One definition, so the two models' records agree.
#pragma once

#include <cstddef>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "gear_dynamics/errors.hpp"

#include "models/brake_port.hpp"
#include "models/control_sink.hpp"
#include "models/landing_setup.hpp"
#include "models/output_sink.hpp"
#include "models/run_record.hpp"

namespace lgsim {

/// Where the end speed was crossed between two samples (t0, x0, v0) and (t1, x1, v1), v0 > v_end >= v1:
/// linear interpolation in speed (the samples are at most one control period apart).
struct EndCrossing {
  double t_s = 0.0;
  double x_m = 0.0;
};
[[nodiscard]] inline EndCrossing interpolateEndCrossing(double t0, double x0, double v0, double t1, double x1, double v1,
                                                        double v_end) {
  const double frac = (v0 - v_end) / (v0 - v1);
  return {t0 + frac * (t1 - t0), x0 + frac * (x1 - x0)};
}

/// How far above where it started a multibody run's CG may rise before the aircraft counts as lifted off [m]. Twice
/// the highest touchdown start (initial.height_m <= 5 m): a landing's bounce or float stays well below it (the
/// shipped touchdowns do not rise at all; a float at lift_fraction 1.1 without sink rate balloons 4.2 m and lands),
/// while an aircraft its touchdown lift carries away climbs on (lift_fraction 1.5 without sink rate: 100 m in 10 s).
/// It also lies above where a chute out while airborne pitches the aircraft past its tip-back angle (7.5 m up,
/// touchdown_dry without sink rate), which the tip-back check reports.
inline constexpr double kLiftOffRise_m = 10.0;

/// Watches a multibody run for an aircraft that leaves the landing the model can represent, and fails the run
/// naming the cause. Both multibody models check with it at each controller sample (the planar multirate coupling:
/// each macro step's start), so that the conditions and the messages are the same in all of them.
///  - Tip-back: nose up past the tip-back angle (GeometryParams::tipBackPitchRad) the aircraft sits back onto its
///    tail. Neither model has tail or fuselage contact with the runway, so it cannot go on, and what happened next
///    is not a landing it could report; braking pitches the nose down, so the cause is the set-up.
///  - Lift-off: the CG more than kLiftOffRise_m above its start. Neither model has a pilot or an aerodynamic
///    pitching moment, so its flight is not an aircraft's; left to run, the aircraft dives back onto the runway
///    (lift_fraction 1.5 without sink rate: nose first at 41 m/s after 14.7 s) and the run fails on whatever that
///    impact breaks (a braked-wheel slip above 1.1), a message that says nothing of the cause.
/// Two checks rather than one: the 3D model checks its roll-over between them (its roll angle is meaningless near
/// 90 deg of pitch, and a roll-over ends the run rather than failing it).
class TipBackAndLiftOffWatch {
 public:
  explicit TipBackAndLiftOffWatch(const LandingSetup& setup) : setup_(setup) {}

  /// The fuselage's pitch at t_s [rad], nose up positive. Throws SimulationError past the tip-back angle.
  void checkTipBack(double t_s, double pitch_rad) const {
    if (pitch_rad > setup_.aircraft.geometry.tipBackPitchRad()) throw tipBackError(t_s, pitch_rad);
  }

  /// The CG's height above the runway at t_s and whether any tire carries load. The first call sets the start.
  /// Throws SimulationError once the CG has risen kLiftOffRise_m.
  void checkLiftOff(double t_s, double cg_height_m, bool any_wheel_loaded) {
    if (!started_) {
      started_ = true;
      start_height_m_ = cg_height_m;
    }
    if (any_wheel_loaded) last_loaded_t_s_ = t_s;
    if (cg_height_m - start_height_m_ > kLiftOffRise_m) throw liftOffError(t_s, cg_height_m);
  }

 private:
  [[nodiscard]] SimulationError tipBackError(double t_s, double pitch_rad) const {
    constexpr double kDeg = 180.0 / std::numbers::pi;
    std::ostringstream m;
    m << "the aircraft pitched nose up past its tip-back angle at t = " << t_s << " s: pitch " << pitch_rad * kDeg
      << " deg > atan(a / hc) = " << setup_.aircraft.geometry.tipBackPitchRad() * kDeg
      << " deg (geometry.main_gear_aft_m, cg_height_m), the conventional tip-back angle, and the model has no tail "
         "contact; likely a chute out while the aircraft is airborne (chute.deploy_time_s) or touchdown lift that "
         "holds it off the runway (initial.lift_fraction, sink_rate_mps)";
    return SimulationError(m.str());
  }

  [[nodiscard]] SimulationError liftOffError(double t_s, double cg_height_m) const {
    const InitialConditions& in = setup_.initial;
    const bool lift_above_weight = in.touchdown && in.lift_fraction > 1.0;
    const bool chute = setup_.chute.outAt(t_s);
    std::ostringstream m;
    m << "the aircraft lifted off instead of landing: at t = " << t_s << " s its CG is " << cg_height_m - start_height_m_
      << " m above where it started, with no load on any wheel ";
    if (last_loaded_t_s_ < 0.0)
      m << "since the start (it never touched the runway)";
    else
      m << "since t = " << last_loaded_t_s_ << " s";
    if (lift_above_weight)
      m << "; the touchdown lift, initial.lift_fraction = " << in.lift_fraction << " of the weight, exceeds the "
        << "weight and the sink rate (initial.sink_rate_mps = " << in.sink_rate_mps << " m/s) did not bring the wheels "
        << "onto the runway first";
    if (chute)
      m << (lift_above_weight ? ", and the chute" : "; the chute") << " (out from t = " << setup_.chute.deploy_time_s
        << " s, chute.deploy_time_s) pitches it nose up into more lift";
    if (!lift_above_weight && !chute)
      m << "; check initial.lift_fraction, initial.sink_rate_mps and the aircraft's lift and thrust";
    m << ". The model has no pilot and no aerodynamic pitching moment: the flight that follows is not an aircraft's";
    return SimulationError(m.str());
  }

  const LandingSetup& setup_;
  bool started_ = false;
  double start_height_m_ = 0.0;
  double last_loaded_t_s_ = -1.0;
};

/// Fills a RunRecord as a model runs.
class RunRecorder {
 public:
  /// The rows go to `rows`, the control samples to `samples` (the record keeps how the run ended).
  RunRecorder(RunRecord& record, OutputSink& rows, ControlSink& samples) : rec_(record), rows_(rows), samples_(samples) {}

  /// From now on the samples are held until flushSamples(), so that the model can still correct them (the multirate
  /// coupling interpolates the plant's values inside a macro step); otherwise each is handed on at once.
  void holdSamples() { hold_ = true; }
  [[nodiscard]] std::size_t heldSampleCount() const { return held_.size(); }
  [[nodiscard]] ControlSample& heldSample(std::size_t i) { return held_.at(i).sample; }
  /// Hands the held samples on, in order (the brake application before its sample, channel 0's before the other
  /// channels' of the same time).
  void flushSamples() {
    std::size_t next_other = 0;
    for (const Held& h : held_) {
      if (h.brake_applied) samples_.brakeApplied(h.sample.t_s);
      samples_.sample(h.sample);
      for (std::size_t i = 0; i < h.other_channel_count; ++i)
        samples_.channelSample(static_cast<int>(i) + 1, held_other_channels_[next_other++]);
    }
    // clear() keeps the capacity: after the first samples a run holds and hands on without allocating.
    held_.clear();
    held_other_channels_.clear();
  }

  /// The pilot's pressure the port gets at a sample at t (LandingSetup::pilotPressureAt): the ramp starts at the
  /// brake application, the first sample at which the port is armed (t = 0 on the ground, after spin-up at
  /// touchdown); until then, and at that sample, it is the ramp's start (0 for a ramp, the full value for a step).
  [[nodiscard]] double pilotPressure(const LandingSetup& setup, double t_s) const {
    return setup.pilotPressureAt(was_armed_ ? t_s - rec_.t_brake_s : 0.0);
  }
  /// The port's reset before the first sample, with the pilot's pressure at its start.
  void resetPort(BrakePort& port, const PlantTruth& truth, const LandingSetup& setup, bool wheels_rolling) {
    port.reset(truth, pilotPressure(setup, truth.t_s), wheels_rolling);
  }

  /// One sample of the brake port at `truth` (the model's true state) with the aircraft at (x, v), the CG's
  /// distance and speed: returns the command to hold; records the control sample and the brake application.
  double samplePort(BrakePort& port, const PlantTruth& truth, const LandingSetup& setup, double x_m, double v_mps,
                    double Fz_nose_N) {
    const double command = port.sample(truth, pilotPressure(setup, truth.t_s));
    ControlSample c = controlSample(port, truth, x_m, v_mps, Fz_nose_N, command);
    const bool applied = noteArmed(port, truth.t_s, x_m);
    held_.push_back({c, applied, 0});
    if (!hold_) flushSamples();
    return command;
  }
  /// resetPort for a port with several channels: truths[i] is channel i's wheel (BrakePort::resetChannels).
  void resetPortChannels(BrakePort& port, const std::vector<PlantTruth>& truths, const LandingSetup& setup,
                         bool wheels_rolling) {
    port.resetChannels(truths, pilotPressure(setup, truths.at(0).t_s), wheels_rolling);
  }
  /// samplePort for every channel (BrakePort::sampleChannels): one command per channel, each channel's control
  /// sample handed to the ControlSink (channel 0 as samplePort does, the others through channelSample after it).
  std::vector<double> samplePortChannels(BrakePort& port, const std::vector<PlantTruth>& truths,
                                         const LandingSetup& setup, double x_m, double v_mps, double Fz_nose_N) {
    const double t = truths.at(0).t_s;
    std::vector<double> commands = port.sampleChannels(truths, pilotPressure(setup, t));
    if (commands.size() != truths.size())
      throw SimulationError("the brake port returned " + std::to_string(commands.size()) + " commands for " +
                            std::to_string(truths.size()) + " channels");
    const bool applied = noteArmed(port, t, x_m);
    const std::size_t other_channels = truths.size() - 1;
    held_.push_back({controlSample(port, truths.at(0), x_m, v_mps, Fz_nose_N, commands[0]), applied, other_channels});
    for (std::size_t i = 1; i < truths.size(); ++i)
      held_other_channels_.push_back(controlSample(port, truths[i], x_m, v_mps, Fz_nose_N, commands[i]));
    if (!hold_) flushSamples();
    return commands;
  }
  /// One time-series row; the first one is preceded by the record's extra_columns (set before it).
  void addRow(const OutputRow& row) {
    if (row_count_ == 0) rows_.columns(rec_.extra_columns);
    rows_.row(row);
    ++row_count_;
    last_row_t_s_ = row.t_s;
  }
  [[nodiscard]] long rowCount() const { return row_count_; }
  [[nodiscard]] double lastRowTime() const { return last_row_t_s_; }
  /// The run ended at the end speed (time and distance of the crossing).
  void endAtSpeed(const EndCrossing& at, double v_end_mps) { end(EndReason::EndSpeed, at.t_s, at.x_m, v_end_mps); }
  void endAtTimeLimit(double t_s, double x_m, double v_mps) { end(EndReason::TimeLimit, t_s, x_m, v_mps); }
  void endAtRollOver(double t_s, double x_m, double v_mps) { end(EndReason::RolledOver, t_s, x_m, v_mps); }

 private:
  static ControlSample controlSample(const BrakePort& port, const PlantTruth& truth, double x_m, double v_mps,
                                     double Fz_nose_N, double command) {
    return ControlSample{truth.t_s, x_m, v_mps, truth.slip, truth.main_load_per_wheel_N, Fz_nose_N, port.isBraking(v_mps),
                         truth.wheel_x_m,
                         truth.speed_mps,
                         truth.wheel_omega_radps,
                         truth.rolling_radius_m,
                         truth.force_slip,
                         truth.friction_coefficient,
                         truth.brake_pressure_Pa,
                         command};
  }
  /// Notes the brake application; true at the sample where it happens.
  bool noteArmed(const BrakePort& port, double t_s, double x_m) {
    const bool applied = !was_armed_ && port.isArmed();
    if (applied) {
      rec_.t_brake_s = t_s;
      rec_.x_brake_m = x_m;
    }
    was_armed_ = port.isArmed();
    return applied;
  }
  void end(EndReason why, double t, double x, double v) {
    flushSamples();
    rec_.end_reason = why;
    rec_.t_end_s = t;
    rec_.x_end_m = x;
    rec_.v_end_mps = v;
  }
  struct Held {
    ControlSample sample;
    bool brake_applied = false;  ///< the brake was applied at this sample
    /// Its channels 1, 2, ... (a port with several), the next ones in held_other_channels_.
    std::size_t other_channel_count = 0;
  };
  RunRecord& rec_;
  OutputSink& rows_;
  ControlSink& samples_;
  std::vector<Held> held_;
  /// The held samples' channels 1, 2, ..., one after the other in held_'s order: one vector for them all rather than
  /// one per sample, so that its storage is reused from sample to sample.
  std::vector<ControlSample> held_other_channels_;
  bool hold_ = false;
  long row_count_ = 0;
  double last_row_t_s_ = 0.0;
  bool was_armed_ = false;
};

}  // namespace lgsim
