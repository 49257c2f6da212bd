// The sampled closed loop of the ADRC with the torque as its input (controller/adrc_torque.hpp) linearised about a
// braking operating point: the same plant, valve, delay line and exact zero-order-hold discretisation as the paper
// form's (controller/adrc_linearisation.hpp), and the controller's update (controller/adrc_torque.cpp) with fal in
// its linear zone (|e| <= delta: fal(e, alpha, delta) = e / delta^(1 - alpha)) and fhan near the origin, written in
// the same order as the code:
//   correct: e = z1 - y; z1 -= h beta01 e; z2 -= h beta02' e                (beta02' = beta02 / delta^0.5)
//   law:     e1 = v1 - z1, e2 = v2 - (z2 + b0 T_now), Tb = (k1' e1 + k2' e2 - z2) / b0
//   predict: z1 += h (z2 before the correction + b0 T_fed)
// with T_now and T_fed the feed's torques (spec 10 (a), (b), (c) for a torque: the last applied command and this
// one; the valve copy's torque at t_k and its mean over the sample; the measured pressure's torque, held).
// b0 = r / (Jw v) at the held speed, sensors without noise (their latency kept), no saturation (deviations about an interior equilibrium).
#pragma once

#include "controller/adrc_linearisation.hpp"
#include "controller/adrc_torque.hpp"

namespace lgsim {

[[nodiscard]] LinearisedLoop linearisedAdrcTorqueLoop(const AdrcTorqueParams& gains, const ControllerContext& ctx,
                                                      const SlipLoopPoint& point);

}  // namespace lgsim
