// PID on slip (spec 6, baselines): the command pressure from the slip error e = lambda_ref - lambda,
//   Pc = Kp e + Ki integral(e) - Kd lambda_dot   (derivative on the measurement, no kick at the start),
// with the integrator clamped to [0, pilot] and frozen while the output saturates (no windup).
#pragma once

#include "controller/controller.hpp"

namespace lgsim {

struct PidParams {
  double kp_Pa = 2.0e7;        ///< Kp: pressure per unit slip error [Pa], >= 0
  double ki_Pa_per_s = 4.0e8;  ///< Ki [Pa/s], >= 0
  double kd_Pa_s = 2.0e4;      ///< Kd: on the slip rate [Pa s], >= 0
  void validate() const;
};

class PidController final : public Controller {
 public:
  PidController(PidParams p, ControllerContext ctx);
  [[nodiscard]] std::string type() const override { return "pid"; }
  void reset(const ControllerInput& first) override;
  [[nodiscard]] double update(const ControllerInput& in) override;

 private:
  PidParams p_;
  ControllerContext ctx_;
  double integral_Pa_ = 0.0;
  double previous_slip_ = 0.0;
};

}  // namespace lgsim
