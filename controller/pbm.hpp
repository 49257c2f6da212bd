// PD + PBM (pressure-bias modulation), the industry's classic anti-skid (spec 6, baselines).
// The slip-velocity error e = v - omega r - lambda_ref v (positive when the wheel slips more than wanted)
// drives a fast PD release; a slow bias integrator is pulled down while the wheel skids (e > 0) and
// creeps back up between skids; the command is min(pilot, bias) - PD term.
// Reference: the classic Mark II-IV style PBM anti-skid as described in the anti-skid literature
// (e.g. the PBM baseline of Tanner's NASA TP-1627, 1980); the parameters here are the project's own.
#pragma once

#include "controller/controller.hpp"

namespace lgsim {

struct PbmParams {
  double kp_Pa_per_mps = 1.5e6;       ///< Kp: release per m/s of slip-velocity error [Pa/(m/s)], >= 0
  double kd_Pa_s_per_mps = 2.0e4;     ///< Kd: release per m/s^2 of its rate [Pa s/(m/s)], >= 0
  double bias_drop_Pa_per_m = 4.0e6;  ///< pull-down of the bias per metre of skid (integral of e > 0) [Pa/m], >= 0
  double bias_creep_Pa_s = 4.0e6;     ///< creep-up rate of the bias between skids (e <= 0) [Pa/s], >= 0
  double initial_bias_fraction = 0.5; ///< bias at the start, as a fraction of the pilot's pressure [-], in [0, 1]
  void validate() const;
};

class PbmController final : public Controller {
 public:
  PbmController(PbmParams p, ControllerContext ctx);
  [[nodiscard]] std::string type() const override { return "pbm"; }
  void reset(const ControllerInput& first) override;
  [[nodiscard]] double update(const ControllerInput& in) override;
  void onCommandApplied(double applied_Pa) override;

 private:
  PbmParams p_;
  ControllerContext ctx_;
  double bias_Pa_ = 0.0;
  double previous_error_mps_ = 0.0;
  double pilot_Pa_ = 0.0;
  bool anti_skid_overridden_ = false;
};

}  // namespace lgsim
