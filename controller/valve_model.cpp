#include "controller/valve_model.hpp"

#include <algorithm>
#include <cmath>

namespace lgsim {

int valveCopySubsteps(const BrakeActuatorParams& valve, double h_s) {
  return std::max(1, static_cast<int>(std::ceil(h_s / (valve.lag_s / 20.0))));
}

double valveCopyLagFactor(const BrakeActuatorParams& valve, double h_s) {
  const int n = valveCopySubsteps(valve, h_s);
  return std::pow(1.0 - h_s / (n * valve.lag_s), n);
}

ValveModelCopy::ValveModelCopy(BrakeActuatorParams valve) : valve_(valve), delay_line_(valve.delay_s, 0.0) {}

void ValveModelCopy::reset(double /*t_s*/) {
  delay_line_ = CommandDelayLine(valve_.delay_s, 0.0);
  pressure_Pa_ = 0.0;
}

double ValveModelCopy::applyAndAdvance(double t_s, double command_Pa, double h_s) {
  delay_line_.issue(t_s, command_Pa);
  const double torque_before = torque();
  // Explicit Euler in sub-steps well below the lag (15 ms): the copy need not be exact, only close.
  const int substeps = valveCopySubsteps(valve_, h_s);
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

namespace lgsim {

const char* toString(EsoFeed f) {
  switch (f) {
    case EsoFeed::ValveModel: return "valve_model";
    case EsoFeed::MeasuredPressure: return "measured_pressure";
    case EsoFeed::SaturatedRate: break;
  }
  return "saturated_rate";
}

void TorqueRateOutput::primeMeasuredPressure(double measured_pressure_Pa) {
  measured_torque_Nm_ = brakeTorqueCapacity(brake_, measured_pressure_Pa);
}

double TorqueRateOutput::measuredRate(double measured_pressure_Pa, double h_s) {
  const double torque = brakeTorqueCapacity(brake_, measured_pressure_Pa);
  const double rate = (torque - measured_torque_Nm_) / h_s;
  measured_torque_Nm_ = torque;
  return rate;
}

TorqueRateOutput::TorqueRateOutput(BrakeActuatorParams brake, EsoFeed feed)
    : brake_(brake), feed_(feed), valve_copy_(brake) {}

void TorqueRateOutput::reset(double t_s) {
  valve_copy_.reset(t_s);
  torque_command_Nm_ = 0.0;
  torque_ceiling_Nm_ = 0.0;
  t_s_ = t_s;
  measured_torque_Nm_ = 0.0;
}

double TorqueRateOutput::command(double t_s, double torque_rate_Nm_s, double pilot_pressure_Pa, double h_s) {
  t_s_ = t_s;
  torque_ceiling_Nm_ = brakeTorqueCapacity(brake_, std::min(pilot_pressure_Pa, brake_.pressure_max_Pa));
  const double next = std::clamp(torque_command_Nm_ + h_s * torque_rate_Nm_s, 0.0, torque_ceiling_Nm_);
  return brakePressureForTorque(brake_, next);
}

double TorqueRateOutput::applied(double applied_Pa, double h_s) {
  const double applied_torque = std::min(brakeTorqueCapacity(brake_, applied_Pa), torque_ceiling_Nm_);
  // (c) reads its rate from the pressure sensor at the next sample (measuredRate); here it gets (a)'s, unused.
  const double rate = feed_ == EsoFeed::ValveModel ? valve_copy_.applyAndAdvance(t_s_, applied_Pa, h_s)  // (b)
                                                   : (applied_torque - torque_command_Nm_) / h_s;      // spec 10 (a)
  torque_command_Nm_ = applied_torque;
  return rate;
}

}  // namespace lgsim
