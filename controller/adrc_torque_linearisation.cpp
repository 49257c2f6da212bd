#include "controller/adrc_torque_linearisation.hpp"

#include <cmath>

#include "gear_dynamics/errors.hpp"

namespace lgsim {

LinearisedLoop linearisedAdrcTorqueLoop(const AdrcTorqueParams& g, const ControllerContext& ctx,
                                        const SlipLoopPoint& p) {
  const double h = ctx.sample_time_s;
  const EsoFeed feed = g.eso_feed;
  const LoopPlant plant = loopPlant(p, feed, h);
  const DiscreteWheelSlipPlant& discrete = plant.discrete;
  const int np = plant.states;
  const int im = plant.read_pressure;  // Pm (or P itself)

  const int nd = static_cast<int>(std::lround(p.valve.delay_s / h));    // plant delay states
  const int nc = static_cast<int>(std::lround(ctx.brake.delay_s / h));  // the valve copy's delay states
  // Layout: plant | delay line (newest first) | v1 v2 | z1 z2 | (a) the last applied torque, (b) the copy's pressure
  //         and its delay line, (c) nothing (the reading is the plant's transducer state) | the measured slip's
//         latency line.
  const int o_d = np, o_td = o_d + nd, o_z = o_td + 2, o_f = o_z + 2;
  const SlipMeasurementDelay latency{
      o_f + (feed == EsoFeed::SaturatedRate ? 1 : feed == EsoFeed::ValveModel ? 1 + nc : 0),
      latencySamples(p.sensor_latency_s, h)};
  const int n = latency.offset + latency.samples;

  const double v = p.speed_mps;
  const double measurement_radius = p.measurement_radius_m > 0.0 ? p.measurement_radius_m : p.radius_m;
  const double b0 = adrcTorqueB0(ctx, v);
  const double Kb = ctx.brake.torque_gain_Nm_per_Pa;  // the controller's nominal gain
  const Eigen::Matrix2d TD = linearisedTrackingDifferentiator(h, g.h0_s);
  const double beta02 = g.beta02 * falSlope(0.5, g.delta);
  const double k1 = g.k1 * falSlope(g.alpha1, g.delta), k2 = g.k2 * falSlope(g.alpha2, g.delta);
  const double copy_phi = valveCopyLagFactor(ctx.brake, h);  // the copy's lag over one sample, as it integrates it

  auto step = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
    const double slip_now = -measurement_radius / v * x(0);  // the slip as read, as old as the sensor's latency
    latency.shift(x, slip_now, y);
    const double slip = latency.measured(x, slip_now);
    // correct()
    const double e = x(o_z) - slip;
    const double z2_before = x(o_z + 1);
    const double z1 = x(o_z) - h * g.beta01 * e;
    const double z2 = x(o_z + 1) - h * beta02 * e;
    const Eigen::Vector2d vtd = TD * Eigen::Vector2d(x(o_td), x(o_td + 1));
    // The torque acting now.
    const double torque_now = feed == EsoFeed::ValveModel         ? Kb * x(o_f)
                              : feed == EsoFeed::MeasuredPressure ? Kb * x(im)
                                                                  : x(o_f);
    const double u0 = k1 * (vtd(0) - z1) + k2 * (vtd(1) - (z2 + b0 * torque_now));
    const double torque = (u0 - z2) / b0;
    const double Pc = torque / Kb;  // Pc = Tb / Kb + P0: the offset drops out of the deviation
    // predict(): the torque the ESO is told acts over the coming sample.
    double torque_fed = feed == EsoFeed::MeasuredPressure ? torque_now : torque;
    if (feed == EsoFeed::ValveModel) {
      const double copy_at_valve = nc == 0 ? Pc : x(o_f + nc);
      const double P_next = copy_phi * x(o_f) + (1.0 - copy_phi) * copy_at_valve;
      torque_fed = Kb * 0.5 * (P_next + x(o_f));  // the end value less half the change
      y(o_f) = P_next;
      if (nc > 0) {
        y(o_f + 1) = Pc;
        for (int j = 2; j <= nc; ++j) y(o_f + j) = x(o_f + j - 1);
      }
    } else if (feed == EsoFeed::SaturatedRate) {
      y(o_f) = torque;
    }
    y(o_z) = z1 + h * (z2_before + b0 * torque_fed);
    y(o_z + 1) = z2;
    y(o_td) = vtd(0);
    y(o_td + 1) = vtd(1);
    // Plant over [t_k, t_k + h) with the delayed command.
    const double at_valve = nd == 0 ? Pc : x(o_d + nd - 1);
    y.head(np) = discrete.Phi * x.head(np) + discrete.Gamma * at_valve;
    if (nd > 0) {
      y(o_d) = Pc;
      for (int j = 1; j < nd; ++j) y(o_d + j) = x(o_d + j - 1);
    }
    return y;
  };
  LinearisedLoop out = loopFromMap(n, h, step);
  out.delay_samples = nd;
  return out;
}

}  // namespace lgsim
