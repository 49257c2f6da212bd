// Han's ADRC with the brake torque itself as the input: the first line of the paper's Eq. 16,
//   lambda_dot = -((1 - lambda)/(Jw omega)) (Psi(lambda) - Tb) = b0 Tb + f,   b0 = r/(Jw v) (omega r = v (1 - lambda)),
// taken as a first-order plant. A second-order ESO estimates f, which holds the tire's torque (-b0 Psi): a drop in
// friction shows in z2 within the observer's time and the command drops with it, where the paper's form (adrc.hpp,
// the torque rate as the input) can only ramp the torque down at the rate its gains allow (README, "How much of the
// causal bound a reacting controller keeps": that form releases like a controller 10-15 ms late).
//   TD (Eq. 17) on lambda_ref: v1, v2;
//   ESO: e = z1 - y; z1 += h (z2 - beta01 e + b0 Tb_fed); z2 += h (-beta02 fal(e, 0.5, delta)), split: the
//        correction by y at t_k before the law, the prediction with the torque over [t_k, t_k+1] after it;
//   law: e1 = v1 - z1, e2 = v2 - (z2 + b0 Tb_now) (the estimated slip rate), u0 = k1 fal(e1, alpha1, delta)
//        + k2 fal(e2, alpha2, delta); Tb = (u0 - z2) / b0, saturated to [0, Kb (pilot - P0)], sent as
//        Pc = Tb/Kb + P0 (Tb > 0), else 0.
// Tb_fed, what the ESO is told acts over the coming sample (spec 10's options, for a torque): (a) the applied command,
// (b) the internal valve copy's mean torque over it (the default), (c) the torque of the latest measured pressure;
// Tb_now is the same option's torque at t_k. With (a), k2 closes a loop from one command to the next (e2 holds the
// last command) whose gain k2 fal'(e2) can pass 1 at the slip rates of a friction step; (b) and (c) see a command
// only through the valve's delay. The tuned sets use (b) and (c).
#pragma once

#include "controller/adrc.hpp"
#include "controller/adrc_laws.hpp"
#include "controller/controller.hpp"
#include "controller/valve_model.hpp"

namespace lgsim {

/// Defaults: the TD and fal shape of spec 10; the four gains are those of controller/gains/adrc_torque.yaml, found by
/// the tuning run whose command heads that file (`lgsim tune --controller adrc_torque`, the locked-wheel protection
/// off, 16 robust plants; tests/test_adrc_torque.cpp checks that the two agree). The tuning's first guesses were an
/// observer near 300 rad/s (beta01 600, beta02 9000) and a slip loop near 30 rad/s (k1 10, k2 0).
struct AdrcTorqueParams {
  double r0 = 100.0;      ///< r0: TD speed factor [1/s^2], > 0
  double h0_s = 0.001;    ///< h0: TD filter factor [s], > 0
  double delta = 0.01;    ///< delta: linear zone of fal [-], > 0
  double alpha1 = 0.75;   ///< alpha1: fal exponent on the slip error [-], in (0, 2]
  double alpha2 = 1.5;    ///< alpha2: fal exponent on the slip-rate error [-], in (0, 2]
  double beta01 = 391.38150518113508;   ///< beta01 [1/s], > 0
  double beta02 = 27206.299056350595;   ///< beta02 [1/s^2 per fal(0.5) unit], > 0
  double k1 = 43.523842939903538;       ///< k1: gain on fal(e1) [1/s per fal unit], > 0
  double k2 = 0.30454915622918605;      ///< k2: gain on fal(e2) [-], >= 0
  EsoFeed eso_feed = EsoFeed::ValveModel;
  /// The observer's surprise as a release (off at 0): while the measured wheel speed is below what the ESO predicted
  /// for this sample by more than this, command a full release [rad/s], >= 0. A friction step shows there first: at
  /// the mixed runway's dry-to-wet step the wheel falls about 2 rad/s behind the prediction within a sample (the
  /// lost tire torque, some 7 kN m over Jw 3.6 kg m^2), ten times the wheel-speed noise of spec 11 (0.2 rad/s), while
  /// the law itself needs the observer's few milliseconds to see the new torque in z2.
  double release_innovation_radps = 0.0;
  /// The same surprise in slip (off at 0): release only while the measured slip is also more than this above the
  /// ESO's prediction z1 [-], >= 0. A threshold in rad/s is a slip threshold r X / v that shrinks as the speed rises
  /// (1.5 rad/s is 0.008 slip at 63 m/s), where re-application against a valve that differs from the copy makes the
  /// prediction lag; in slip the threshold stays the size of a friction step's signature at every speed, while the
  /// rad/s one keeps it above the wheel-speed noise at low speed. With both set, both must be exceeded.
  double release_innovation_slip = 0.0;
  /// Throws FieldRangeError naming the field.
  void validate() const;
};

/// b0 = r / (Jw v) at the measured ground speed v (floored at the slip speed floor): lambda = 1 - omega r / v gives
/// lambda_dot = b0 Tb + f (Eq. 16, first line) [1 / (N m s)].
[[nodiscard]] double adrcTorqueB0(const ControllerContext& ctx, double ground_speed_mps);

/// `adrc_torque`: the ADRC of the first-order plant view, output a brake torque (see the top of this file).
class AdrcTorqueController final : public Controller {
 public:
  AdrcTorqueController(AdrcTorqueParams params, ControllerContext ctx);
  [[nodiscard]] std::string type() const override { return "adrc_torque"; }
  void reset(const ControllerInput& first) override;
  [[nodiscard]] double update(const ControllerInput& in) override;
  void onCommandApplied(double applied_Pa) override;

  [[nodiscard]] const adrc::FirstOrderEso& observer() const { return eso_; }
  /// Samples at which the innovation release commanded the release (release_innovation_radps or _slip > 0).
  [[nodiscard]] long innovationReleases() const { return innovation_releases_; }
  /// `innovation_releases` in the run's summary: the count above (0 with the release off).
  [[nodiscard]] std::vector<BrakePortCounter> counters() const override {
    return {{"innovation_releases", innovation_releases_}};
  }

 private:
  AdrcTorqueParams p_;
  ControllerContext ctx_;
  adrc::TrackingDifferentiator td_;
  adrc::FirstOrderEso eso_;
  ValveModelCopy valve_copy_;       // feed (b)
  double applied_torque_Nm_ = 0.0;   // the last command applied, as a torque [N m]
  double measured_torque_Nm_ = 0.0;  // feed (c): the torque of the latest pressure reading [N m]
  double b0_ = 0.0;                  // b0 at the last sample
  double torque_ceiling_Nm_ = 0.0;  // Kb (pilot - P0) at the last sample [N m]
  double t_s_ = 0.0;                // the last sample's time
  long innovation_releases_ = 0;
  bool innovation_armed_ = false;   // the measured slip has reached the reference since reset
};

}  // namespace lgsim
