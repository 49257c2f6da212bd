#include "controller/valve_model.hpp"

#include <algorithm>
#include <cmath>

namespace lgsim {

ValveModelCopy::ValveModelCopy(BrakeActuatorParams valve) : valve_(valve), delay_line_(valve.delay_s, 0.0) {}

void ValveModelCopy::reset(double /*t_s*/) {
  delay_line_ = CommandDelayLine(valve_.delay_s, 0.0);
  pressure_Pa_ = 0.0;
}

double ValveModelCopy::applyAndAdvance(double t_s, double command_Pa, double h_s) {
  delay_line_.issue(t_s, command_Pa);
  const double torque_before = torque();
  // Explicit Euler in sub-steps well below the lag (15 ms): the copy need not be exact, only close.
  const int substeps = std::max(1, static_cast<int>(std::ceil(h_s / (valve_.lag_s / 20.0))));
  const double dt = h_s / substeps;
  double t = t_s;
  for (int i = 0; i < substeps; ++i) {
    const double command = delay_line_.delayedAt(t + 1e-12);
    pressure_Pa_ += dt * brakePressureRate(valve_, command, pressure_Pa_);
    pressure_Pa_ = std::clamp(pressure_Pa_, 0.0, valve_.pressure_max_Pa);
    t += dt;
  }
  return (torque() - torque_before) / h_s;
}

}  // namespace lgsim
