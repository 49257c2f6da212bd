#include "scenarios/run/stability_grid.hpp"

#include <algorithm>

#include "controller/adrc_linearisation.hpp"
#include "controller/adrc_torque_linearisation.hpp"
#include "models/ground_loads.hpp"
#include "scenarios/run/robustness_set.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

std::vector<double> stabilitySpeedGrid() {
  std::vector<double> v;
  for (int s = 72; s >= 4; s -= 4) v.push_back(s);
  return v;
}

LoopLinearisation loopLinearisationFor(const ControllerParams& params) {
  if (const auto* g = std::get_if<AdrcParams>(&params))
    return [g = *g](const ControllerContext& ctx, const SlipLoopPoint& p) { return linearisedAdrcLoop(g, ctx, p); };
  if (const auto* g = std::get_if<AdrcTorqueParams>(&params))
    return [g = *g](const ControllerContext& ctx, const SlipLoopPoint& p) { return linearisedAdrcTorqueLoop(g, ctx, p); };
  return {};
}

StabilityReport stabilityGrid(const Scenario& sc, const AdrcParams& gains, const std::vector<double>& speeds,
                              OperatingSlip at) {
  return stabilityGrid(sc, loopLinearisationFor(gains), speeds, at);
}

StabilityReport stabilityGrid(const Scenario& sc, const AdrcTorqueParams& gains, const std::vector<double>& speeds,
                              OperatingSlip at) {
  return stabilityGrid(sc, loopLinearisationFor(gains), speeds, at);
}

StabilityReport stabilityGrid(const Scenario& sc, const LoopLinearisation& loop, const std::vector<double>& speeds,
                              OperatingSlip at) {
  const AircraftParams& ac = sc.setup.aircraft;
  const ControllerContext ctx = sc.brakes.context();
  StabilityReport report;
  for (const char* name : {"dry", "wet", "ice"}) {
    PacejkaCoefficients tire;
    findNamedCondition(name, tire);
    for (double v : speeds) {
      SlipLoopPoint p;
      p.speed_mps = v;
      p.tire = tire;
      p.slip = at == OperatingSlip::Peak ? tire.peakSlip() : slipReferenceAt(ctx, v);
      p.load_N =
          quasiStaticGearLoads(ac, airframeForces(ac, v, sc.setup.chute.enabled), tire.mu(p.slip)).main_per_wheel_N;
      p.radius_m = ac.mainWheel().rolling_radius_m;
      p.inertia_kgm2 = ac.mainWheel().spin_inertia_kgm2;
      p.bearing_damping_Nms = ac.mainWheel().bearing_damping_Nms;
      // The sliding tread (M3a) shortens sigma with the slip; linearised about kappa = lambda = s*, only its value at
      // s* enters, since its derivative multiplies lambda - kappa = 0.
      p.relaxation_length_m =
          ac.mainTire().relaxation_length_m * slidingRelaxationShare(tire.mu(p.slip), p.slip, tire.B * tire.C * tire.D,
                                                                     ac.mainTire().sliding_relaxation_share_min);
      p.carcass_damping_time_s = ac.mainTire().carcass_damping_time_s;
      p.valve = ac.brake;
      p.transducer_lag_s = sc.brakes.sensors.pressure_lag_s;
      p.sensor_latency_s = sc.brakes.sensors.ideal ? 0.0 : sc.brakes.sensors.latency_s;
      p.measurement_radius_m = sc.brakes.sensors.ideal ? 0.0 : ctx.wheel_radius_m;
      StabilityPoint out{name, v, p.load_N, p.slip, 0.0, 0.0, 0.0};
      p.relaxation = true;
      const LinearisedLoop relaxed = loop(ctx, p);
      out.radius_relaxed = relaxed.spectral_radius;
      out.frequency_relaxed_Hz = relaxed.dominant_frequency_Hz;
      p.relaxation = false;
      out.radius_instantaneous = loop(ctx, p).spectral_radius;
      report.delay_samples = relaxed.delay_samples;
      report.worst_radius = std::max({report.worst_radius, out.radius_relaxed, out.radius_instantaneous});
      report.points.push_back(out);
    }
  }
  return report;
}

std::vector<ValveCorner> robustnessValveCorners() {
  const RobustnessSetBounds& b = robustnessSetBounds();
  const double lag_mid = 0.5 * (b.valve_lag_s.lo + b.valve_lag_s.hi);
  std::vector<ValveCorner> corners;
  for (double delay : {b.valve_delay_s.lo, b.valve_delay_s.hi})
    for (double lag : {b.valve_lag_s.lo, lag_mid, b.valve_lag_s.hi})
      for (double kb : {b.torque_gain_scale.lo, b.torque_gain_scale.hi})
        corners.push_back({delay, lag, kb, b.sensor_latency_s.hi});
  return corners;
}

StabilityReport stabilityOverValveCorners(const Scenario& sc, const LoopLinearisation& loop,
                                          const std::vector<double>& speeds, OperatingSlip at,
                                          std::vector<double>* per_corner) {
  StabilityReport report = stabilityGrid(sc, loop, speeds, at);
  if (per_corner != nullptr) per_corner->clear();
  for (const ValveCorner& c : robustnessValveCorners()) {
    Scenario plant = sc;
    BrakeActuatorParams& valve = plant.setup.aircraft.brake;
    valve.delay_s = c.delay_s;
    valve.lag_s = c.lag_s;
    valve.torque_gain_Nm_per_Pa = sc.brakes.nominal_valve.torque_gain_Nm_per_Pa * c.torque_gain_scale;
    plant.brakes.sensors.ideal = false;  // the latency applies; the linearisation has no noise
    plant.brakes.sensors.latency_s = c.sensor_latency_s;
    const double radius = stabilityGrid(plant, loop, speeds, at).worst_radius;
    if (per_corner != nullptr) per_corner->push_back(radius);
    report.worst_radius = std::max(report.worst_radius, radius);
  }
  return report;
}

}  // namespace lgsim
