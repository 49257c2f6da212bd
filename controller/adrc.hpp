// Han's nonlinear ADRC for anti-skid braking: the plant seen as the paper's Eq. 16,
//   lambda_dot = -((1 - lambda)/(Jw omega)) (Psi(lambda) - Tb),  Tb_dot = u,
// i.e. lambda'' = f + b0 u with b0 = r/(Jw v) and f the total disturbance (tire, load, runway, speed).
// Reference: spec section 6 (ADRC) and section 10 (defaults, what the ESO is fed); the paper's Eqs. 17-20.
// The controller's output u is a brake-torque rate, integrated to a torque command Tc (saturated, so the
// integrator cannot wind up) and sent as the pressure Pc = Tc/Kb + P0 (Tc > 0), else 0 (a full release).
#pragma once

#include <array>

#include "controller/adrc_laws.hpp"
#include "controller/controller.hpp"
#include "controller/valve_model.hpp"

namespace lgsim {

/// How b0 (the input gain of lambda'' = f + b0 u) is chosen.
enum class AdrcB0Mode {
  Scheduled,  ///< b0 = r / (Jw v_measured) at every sample (the default)
  Constant,   ///< b0 = r / (Jw v_b0) at a fixed speed v_b0
};

/// How the disturbance estimate is compensated (spec 6 step 4).
enum class AdrcCompensation {
  Canonical,  ///< u = (u0 - z3) / b0: k1, k2 act on the slip acceleration [1/s^2 per fal unit]
  Printed,    ///< the paper's Eq. 20, u = u0 - z3 / b0: k1, k2 act on the torque rate (k_paper = k_canonical / b0)
};

using AdrcEsoFeed = EsoFeed;  // spec 10: (a) saturated command rate, (b) valve-model copy (default); spec 11: (c) measured pressure

/// ADRC parameters. Defaults: spec 10 (h0 = h, r0, delta, alpha1, alpha2, b0 scheduled, ESO fed by the valve
/// copy). Gains (canonical form): the improved PSO on paper_mixed_runway, ice_to_dry and wet, each with
/// instantaneous slip and with the relaxation-length tire, down to 4 m/s, IAE with deep-skid, lock and
/// switch-recovery penalties, log10 search over several decades (the command heads controller/gains/adrc_default.yaml).
/// Tuning with one tire law only gave gains that go unstable below about 12 m/s with the other (the
/// relaxation length adds a lag sigma/v that grows as the aircraft slows), so both are in the tuning set.
struct AdrcParams {
  // Tracking differentiator (Eq. 17).
  double r0 = 100.0;             ///< r0: TD speed factor (slip acceleration limit) [1/s^2], > 0
  double h0_s = 0.001;           ///< h0: TD filter factor [s], > 0 (spec 10: h0 = h)
  // fal shape (Eqs. 18-19).
  double delta = 0.01;           ///< delta: linear zone of fal [-] (slip units), > 0
  double alpha1 = 0.75;          ///< alpha1: fal exponent on the slip error [-], in (0, 2]
  double alpha2 = 1.5;           ///< alpha2: fal exponent on the slip-rate error [-], in (0, 2]
  // ESO (Eq. 18).
  // The five tuned gains are those of controller/gains/adrc_default.yaml, found by the PSO tuning run whose
  // command heads that file (README "Tuning"); tests/test_tuning.cpp checks that the two agree.
  double beta01 = 402.4483835;   ///< beta01 [1/s], > 0
  double beta02 = 49924.9915;   ///< beta02 [1/s^2], > 0
  double beta03 = 320734.8638;   ///< beta03 [1/s^3], > 0
  // NLSEF (Eq. 19); units depend on `compensation`.
  double k1 = 1470.44033;       ///< k1: gain on fal(e1) [1/s^2 canonical | N m/s printed], > 0
  double k2 = 33.03300291;       ///< k2: gain on fal(e2) [1/s canonical | N m printed], >= 0
  // Input gain and compensation (Eq. 20).
  AdrcB0Mode b0_mode = AdrcB0Mode::Scheduled;
  double b0_speed_mps = 40.0;    ///< v_b0: speed at which a constant b0 = r/(Jw v_b0) is taken [m/s], > 0
  AdrcCompensation compensation = AdrcCompensation::Canonical;
  AdrcEsoFeed eso_feed = AdrcEsoFeed::ValveModel;
  // Measurement pre-filter (Han 2009: the TD as a noise-tolerant tracker of a measured signal): the ESO is fed
  // v1 of a second TD that tracks the measured slip, instead of the slip itself. Off by default.
  double measurement_td_h0_s = 0.0;  ///< h0 of the measurement TD [s], >= 0: its filter time; 0: off; below h taken as h
                                     ///< (h is its deadbeat case; below h its linear zone rings, below h/2 it is unstable)
  double measurement_td_r0 = 1e6;    ///< its speed factor (slip acceleration limit) [1/s^2], > 0
  /// v_f: the speed at which h0 is measurement_td_h0_s [m/s], >= 0; 0: h0 constant. Otherwise the filter time
  /// follows the slip noise, which grows as sigma_omega r / v: h0(v) = max(h, measurement_td_h0_s v_f / v).
  double measurement_td_speed_mps = 0.0;
  /// h0 of the measurement TD at the measured speed v [s] (0: the filter is off).
  [[nodiscard]] double measurementFilterTime(double speed_mps, double h_s) const;

  /// Throws FieldRangeError naming the field.
  void validate() const;

  /// The five gains the PSO tunes (spec 7), in its order (k1, k2, beta01, beta02, beta03).
  [[nodiscard]] std::array<double, 5> gains() const { return {k1, k2, beta01, beta02, beta03}; }
  /// A copy with the five tuned gains replaced.
  [[nodiscard]] AdrcParams withGains(const std::array<double, 5>& g) const;
};

/// The TD and fal shape both ADRC forms share (adrc, adrc_torque): r0 > 0, h0 in (0, 1] s, delta in (0, 1],
/// alpha1 and alpha2 in (0, 2]. Throws FieldRangeError naming the field.
void validateAdrcShape(double r0, double h0_s, double delta, double alpha1, double alpha2);

[[nodiscard]] const char* toString(AdrcB0Mode m);
[[nodiscard]] const char* toString(AdrcCompensation c);

/// `adrc`: Han's ADRC (TD + ESO + NLSEF + compensation) on slip, output a brake-torque rate.
class AdrcController final : public Controller {
 public:
  /// Usable without any YAML (e.g. by the PSO): params are validated here.
  AdrcController(AdrcParams params, ControllerContext ctx);
  [[nodiscard]] std::string type() const override { return "adrc"; }
  void reset(const ControllerInput& first) override;
  [[nodiscard]] double update(const ControllerInput& in) override;
  void onCommandApplied(double applied_Pa) override;

  [[nodiscard]] const AdrcParams& params() const { return p_; }
  [[nodiscard]] const adrc::ExtendedStateObserver& observer() const { return eso_; }
  [[nodiscard]] const adrc::TrackingDifferentiator& differentiator() const { return td_; }
  [[nodiscard]] const adrc::TrackingDifferentiator& measurementFilter() const { return measurement_td_; }
  [[nodiscard]] double torqueCommand() const { return output_.torqueCommand(); }

 private:
  [[nodiscard]] double inputGain(double measured_speed_mps) const;

  AdrcParams p_;
  ControllerContext ctx_;
  adrc::TrackingDifferentiator td_;
  adrc::ExtendedStateObserver eso_;
  adrc::TrackingDifferentiator measurement_td_;  // the measured slip's pre-filter (measurement_td_h0_s > 0)
  TorqueRateOutput output_;          // Tc: the integrated, saturated torque command
  double eso_input_rate_ = 0.0;      // torque rate over the last sample, as the ESO is fed it [N m/s]
  double b0_ = 0.0;                  // b0 at the last sample
};

}  // namespace lgsim
