// Linear ADRC (Gao's bandwidth parametrisation) for anti-skid braking: the same plant view as the ADRC,
// lambda'' = f + b0 u with u the brake-torque rate and b0 = r/(Jw v) (paper Eq. 16), but a linear ESO and
// a linear PD law, each placed by one bandwidth.
// Reference: Z. Gao, "Scaling and bandwidth-parameterization based controller tuning", ACC 2003;
// spec section 6 (plant, output stage) and section 10 (what the ESO is fed).
//   ESO:  e = y - z1; z1 += h (z2 + l1 e); z2 += h (z3 + l2 e + b0 u); z3 += h (l3 e),
//         l1 = 3 wo, l2 = 3 wo^2, l3 = wo^3 (observer poles all at -wo);
//   law:  u0 = kp (lambda_ref - z1) - kd z2, kp = wc^2, kd = 2 wc (loop poles at -wc);  u = (u0 - z3)/b0.
#pragma once

#include "controller/controller.hpp"
#include "controller/valve_model.hpp"

namespace lgsim {

/// A linear third-order ESO for y'' = f + b0 u (explicit Euler), observer poles all at -wo.
struct LinearEso {
  double z1 = 0.0, z2 = 0.0, z3 = 0.0;
  /// One sample of length h [s]: measurement y, input as seen through its gain (b0 u), bandwidth wo [rad/s].
  void step(double y, double b0_times_u, double observer_bandwidth_radps, double h);
};

/// u0 = wc^2 (reference - z1) - 2 wc z2: the PD law with both loop poles at -wc.
[[nodiscard]] double linearAdrcLaw(double reference, const LinearEso& z, double controller_bandwidth_radps);

/// Defaults: a grid over wo in 100..600 and wc in 20..70 rad/s on the five reduced-model scenarios; wo = 400,
/// wc = 50 met every issue-4 target (the mixed runway needs wo >= 250 and wc >= 35 to avoid deep skids).
struct LadrcParams {
  double observer_bandwidth_radps = 400.0;   ///< wo: ESO bandwidth [rad/s], > 0
  double controller_bandwidth_radps = 50.0;  ///< wc: loop bandwidth [rad/s], > 0
  bool b0_scheduled = true;                  ///< b0 = r/(Jw v_measured); false: r/(Jw b0_speed)
  double b0_speed_mps = 40.0;                ///< speed of a constant b0 [m/s], > 0
  EsoFeed eso_feed = EsoFeed::ValveModel;    ///< spec 10
  void validate() const;
};

/// `ladrc`: linear ADRC on slip, output a brake-torque rate (the same output stage as `adrc`).
class LinearAdrcController final : public Controller {
 public:
  LinearAdrcController(LadrcParams p, ControllerContext ctx);
  [[nodiscard]] std::string type() const override { return "ladrc"; }
  void reset(const ControllerInput& first) override;
  [[nodiscard]] double update(const ControllerInput& in) override;
  void onCommandApplied(double applied_Pa) override;

 private:
  LadrcParams p_;
  ControllerContext ctx_;
  LinearEso eso_;
  TorqueRateOutput output_;
  double y_ = 0.0;   // the slip measured at this sample, for the ESO step after the command
  double b0_ = 0.0;
  double pressure_rate_ = 0.0;  // feed (c): the measured torque rate over the last sample [N m/s]
};

}  // namespace lgsim
