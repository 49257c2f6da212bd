// How the commands of several anti-skid channels (one per braked wheel) become the pressures sent to the valves:
// independent, paired low-select, or independent with a limited build-up of the difference between the wheels.
// Reference: spec 12 ("one channel per braked wheel (independent), or paired low-select"); the yaw-limited mode is
// the yaw-moment build-up delay of car anti-lock systems (Giermomentaufbauverzoegerung, GMA; Robert Bosch GmbH,
// Automotive Handbook, "Brake systems" / "Antilock braking system": on split friction the pressure of the wheel on
// the grippy side is raised more slowly than it could be, so that the yaw moment from the unequal braking forces
// builds slowly enough for the driver to counter-steer; it costs some stopping distance).
#pragma once

#include <string>
#include <vector>

namespace lgsim {

/// The scenario key `anti_skid.channels`.
enum class ChannelMode {
  Independent,  ///< each wheel gets its own channel's command (spec 12's default)
  LowSelect,    ///< every wheel gets the lowest command of all channels (spec 12's paired low-select)
  YawLimited,   ///< independent, but a wheel's excess over the lowest command may only grow at a limited rate
};

/// "independent", "low_select", "yaw_limited", in the order of ChannelMode.
[[nodiscard]] const std::vector<std::string>& channelModeNames();
[[nodiscard]] const std::string& channelModeName(ChannelMode mode);

struct ChannelCombinerParams {
  ChannelMode mode = ChannelMode::Independent;
  /// yaw_limited: how fast a wheel's pressure may rise above the lowest channel's [Pa/s], > 0.
  /// Default 5 MPa/s. A difference of dP makes a yaw moment of (t/2) Kb dP / r = 1.2 m x 2 000 N m/MPa / 0.35 m
  /// = 6.9 kN m per MPa (while each wheel holds its slip its tire force follows its brake torque), so the moment grows
  /// at most at 34 kN m/s (a yaw acceleration growing by 0.25 rad/s^2 each second over Izz = 1.4e5 kg m^2). The
  /// steady difference itself is far below the metered 10 MPa: at lambda = 0.1 with the loads of Eqs. 2-3 (chute
  /// out, 72 -> 7 m/s) dP = r Fzm (mu_left - mu_right) / Kb is 4.8-5.7 MPa on dry/ice (33-39 kN m) and 3.1-3.7 MPa
  /// on dry/wet (21-25 kN m). At 5 MPa/s the limiter is therefore done after about 1 s (0.6-0.7 s on dry/wet), a
  /// pilot's reaction time (the nose steering's full travel, 10 deg at 20 deg/s, takes 0.5 s): it delays the nearly
  /// full moment by about a second rather than halving it; 2.5 MPa/s would give half the dry/ice moment at 1 s. A
  /// starting point for the study of spec 12 (the 3D model's study is measured with it), not a tuned figure.
  double yaw_limit_rate_Pa_per_s = 5e6;
  /// Throws FieldRangeError naming the field.
  void validate() const;
};

/// The combiner's law, sampled at the anti-skid's period h. It holds one state per channel: the excess E_i of the
/// pressure it applied to wheel i over the lowest command of that sample (yaw_limited only).
///   independent:  P_i = p_i
///   low_select:   P_i = min_j p_j
///   yaw_limited:  E_i = min(p_i - min_j p_j, E_i,prev + rate h),  P_i = min_j p_j + E_i
/// so the lowest wheel gets its own command (never raised), a difference may fall at once (to the commands' own, or
/// to zero when the sides swap: the new low side's excess is 0) and grows by at most rate h per sample.
class ChannelCombiner {
 public:
  ChannelCombiner(ChannelCombinerParams params, double sample_time_s, int channels);
  /// Fresh state: no excess on any channel (a difference builds up from brake application).
  void reset();
  /// The pressures to send to the valves for this sample's per-channel commands `commands` (after each channel's
  /// anti-skid logic) [Pa]; one per channel.
  [[nodiscard]] std::vector<double> combine(const std::vector<double>& commands);
  [[nodiscard]] const ChannelCombinerParams& params() const { return params_; }

 private:
  ChannelCombinerParams params_;
  double sample_time_s_;
  std::vector<double> excess_Pa_;  // E_i of the last sample
};

}  // namespace lgsim
