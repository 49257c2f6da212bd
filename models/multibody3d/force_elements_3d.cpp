#include "models/multibody3d/force_elements_3d.hpp"

#include <algorithm>
#include <cmath>

#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/wheel_brake.hpp"
#include "models/ground_loads.hpp"

namespace lgsim::mb3d {

using SimTK::State;
using SimTK::Vec3;

namespace {
const Vec3 kUp(0, 0, 1);

/// v on the runway plane, normalised; `fallback` when it has (almost) no length there.
Vec3 horizontalUnit(const Vec3& v, const Vec3& fallback) {
  const Vec3 p(v[0], v[1], 0.0);
  const double n = p.norm();
  return n > 1e-9 ? p / n : fallback;
}
}  // namespace

// ---------------------------------------------------------------------------------------------- tire
double Tire3dElement::getSteerAngle(const State& s) const {
  return SimTK::Value<double>::downcast(matter_.getDiscreteVariable(s, steer_ix_)).get();
}

void Tire3dElement::setSteerAngle(State& s, double delta_rad) const {
  SimTK::Value<double>::updDowncast(matter_.updDiscreteVariable(s, steer_ix_)).upd() = delta_rad;
}

TireContact3d Tire3dElement::calcContact(const State& s) const {
  TireContact3d c;
  const Vec3& p_GH = wheel_.getBodyOriginLocation(s);
  const Vec3& v_GH = wheel_.getBodyOriginVelocity(s);
  const Vec3& w_GW = wheel_.getBodyAngularVelocity(s);
  const Vec3 axle = wheel_.getBodyRotation(s).y();
  // The fuselage's heading: its X axis on the runway plane (the wheels' fallback and the steered nose's datum).
  const Vec3 fuselage_heading = horizontalUnit(fuselage_.getBodyRotation(s).x(), Vec3(1, 0, 0));
  switch (heading_) {
    case WheelHeading::Rolling: c.heading = horizontalUnit(SimTK::cross(axle, kUp), fuselage_heading); break;
    case WheelHeading::Caster: c.heading = horizontalUnit(v_GH, fuselage_heading); break;
    case WheelHeading::Steered: {
      const double d = getSteerAngle(s);
      const Vec3& f = fuselage_heading;
      c.heading = Vec3(f[0] * std::cos(d) - f[1] * std::sin(d), f[0] * std::sin(d) + f[1] * std::cos(d), 0.0);
      break;
    }
  }
  c.lateral = SimTK::cross(kUp, c.heading);
  c.hub = p_GH;
  c.runway_x_m = p_GH[0] - *lookup_.origin_x_m;
  c.hub_height_m = p_GH[2];
  c.loaded_radius_m = std::min(c.hub_height_m, radial_.free_radius_m);
  c.radial = calcTireRadialForce(radial_, c.hub_height_m, v_GH[2]);
  c.heading_speed_mps = ~v_GH * c.heading;
  c.lateral_speed_mps = ~v_GH * c.lateral;
  c.omega_radps = ~w_GW * axle;
  if (heading_ == WheelHeading::Rolling) {
    // A main wheel: the contact kinematics exactly (header comment). The wheel's material point at C moves at
    // v_C = v_H + w_W x (-R Z): along h at v_h - R (w_W . l), along l at v_l + R (w_W . h).
    c.omega_radps = ~w_GW * c.lateral;
    c.lateral_speed_mps += std::min(p_GH[2], radial_.free_radius_m) * (~w_GW * c.heading);
  }
  c.slip = kinematicSlip(c.heading_speed_mps, c.omega_radps, c.loaded_radius_m);
  c.slip_angle_rad = heading_ == WheelHeading::Caster ? 0.0 : slipAngle(c.lateral_speed_mps, c.heading_speed_mps);
  c.segment = &lookup_.runway->segmentAt(c.runway_x_m, s.getTime(), lookup_.side);
  if (lookup_.centreline) {
    const RunwaySegment& right = lookup_.runway->segmentAt(c.runway_x_m, s.getTime(), RunwaySide::Right);
    if (right.tire.D < c.segment->tire.D) c.segment = &right;
  }
  const PacejkaCoefficients& tire = c.segment->tire;
  c.force_slip = c.slip;
  c.force_slip_angle_rad = c.slip_angle_rad;
  if (relaxation_) {
    // The tire's travel over the runway is at the hub's whole speed |v_H| on the plane: it sets the low-speed hand-over
    // to the kinematic slip (tire_slip.hpp, relaxedSlipWeight) and the lateral relaxation's rate, so that a wheel
    // sliding sideways (a ground loop, v_h -> 0 at a high speed) keeps its relaxed states instead of the kinematic
    // slip, whose rate R^2 Fz mu' / (J max(|v_h|, 1)) reaches 5e4 1/s there. On a straight roll |v_H| = |v_h|: the
    // planar model's law exactly.
    const double travel_speed = std::hypot(c.heading_speed_mps, c.lateral_speed_mps);
    RelaxedSlipLaw law = radial_.relaxedSlipLaw();
    const double blend_speed = law.blend_speed_mps;
    law.blend_speed_mps = 0.0;  // the hand-over below, at the travel speed
    const double kappa = getRelaxedSlip(s);
    const RelaxedSlip relaxed = relaxedTireSlip(law, kappa, tire.mu(kappa), tire.B * tire.C * tire.D,
                                                c.heading_speed_mps, c.omega_radps, c.loaded_radius_m);
    c.force_slip = relaxedForceSlip(relaxed.force_slip, c.slip, travel_speed, blend_speed);
    c.kappa_rate = relaxed.kappa_rate;
    if (heading_ != WheelHeading::Caster && lateral_.relaxation_length_m > 0.0) {
      c.force_slip_angle_rad = getRelaxedSlipAngle(s);
      c.alpha_rate = relaxedSlipAngleRate(c.force_slip_angle_rad, c.slip_angle_rad, travel_speed,
                                          lateral_.relaxation_length_m);
    }
  }
  const double Fz = c.radial.load_N;
  // A castering wheel carries no side force (spec 12): its slip angle is zero by construction.
  const CombinedSlipForce f = combinedSlipForce(c.force_slip, std::tan(c.force_slip_angle_rad), Fz, tire, lateral_);
  c.Fx_N = f.Fx_N;
  c.Fy_N = f.Fy_N;
  c.mu = Fz > 0.0 ? std::hypot(f.Fx_N, f.Fy_N) / Fz : 0.0;
  c.drive_torque_Nm = -c.Fx_N * c.loaded_radius_m;
  c.slide_power_W = -(c.Fx_N * (c.heading_speed_mps - c.omega_radps * c.loaded_radius_m) + c.Fy_N * c.lateral_speed_mps);
  return c;
}

void Tire3dElement::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<Vec3>&,
                              SimTK::Vector& mobility_forces) const {
  const TireContact3d c = calcContact(s);
  if (c.radial.load_N <= 0.0) return;
  const Vec3 p_GC(c.hub[0], c.hub[1], 0.0);  // the contact point on the runway plane, below the hub
  const Vec3 F = c.Fx_N * c.heading + c.Fy_N * c.lateral + c.radial.load_N * kUp;
  wheel_.applyForceToBodyPoint(s, wheel_.findStationAtGroundPoint(s, p_GC), F, body_forces);
  if (heading_ == WheelHeading::Rolling) return;
  // The swivelled nose wheel: its spin gets -Fx R about the axle exactly (header comment); the pin carries the
  // difference to the strut.
  const Vec3 axle = wheel_.getBodyRotation(s).y();
  const double axle_moment = ~SimTK::cross(p_GC - c.hub, F) * axle;
  wheel_.applyOneMobilityForce(s, 0, c.drive_torque_Nm - axle_moment, mobility_forces);
}

SimTK::Real Tire3dElement::calcPotentialEnergy(const State& s) const {
  return tireRadialPotentialEnergy(radial_, wheel_.getBodyOriginLocation(s)[2]);
}

void Tire3dElement::realizeTopology(State& s) const {
  kappa_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0));
  alpha_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0));
  work_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0));
  steer_ix_ = matter_.allocateDiscreteVariable(s, SimTK::Stage::Dynamics, new SimTK::Value<double>(0.0));
}

void Tire3dElement::realizeAcceleration(const State& s) const {
  const TireContact3d c = calcContact(s);
  SimTK::Vector& zdot = matter_.updZDot(s);
  zdot[kappa_ix_] = c.kappa_rate;
  zdot[alpha_ix_] = c.alpha_rate;
  zdot[work_ix_] = c.radial.dissipated_W + c.slide_power_W;
}

// --------------------------------------------------------------------------------------------- brake
double WheelBrake3dElement::getValveCommand(const State& s) const {
  return SimTK::Value<double>::downcast(matter_.getDiscreteVariable(s, valve_ix_)).get();
}

void WheelBrake3dElement::setValveCommand(State& s, double command_Pa) const {
  SimTK::Value<double>::updDowncast(matter_.updDiscreteVariable(s, valve_ix_)).upd() = command_Pa;
}

double WheelBrake3dElement::calcBrakeTorque(const State& s) const {
  const double capacity = braked_ ? brakeTorqueCapacity(brake_, getPressure(s)) : 0.0;
  return brakeTorqueOnWheel(getRelativeOmega(s), tire_.calcContact(s).drive_torque_Nm, bearing_, capacity);
}

void WheelBrake3dElement::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<Vec3>&,
                                    SimTK::Vector& mobility_forces) const {
  const double omega = getRelativeOmega(s);
  wheel_.applyOneMobilityForce(s, 0, -(calcBrakeTorque(s) + bearing_ * omega), mobility_forces);
}

void WheelBrake3dElement::realizeTopology(State& s) const {
  if (braked_) pressure_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0));
  work_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0));
  valve_ix_ = matter_.allocateDiscreteVariable(s, SimTK::Stage::Dynamics, new SimTK::Value<double>(0.0));
}

void WheelBrake3dElement::realizeAcceleration(const State& s) const {
  SimTK::Vector& zdot = matter_.updZDot(s);
  if (braked_) zdot[pressure_ix_] = brakePressureRate(brake_, getValveCommand(s), getPressure(s));
  const double omega = getRelativeOmega(s);
  zdot[work_ix_] = (calcBrakeTorque(s) + bearing_ * omega) * omega;
}

// ------------------------------------------------------------------------------------------ airframe
Airframe3dElement::Loads Airframe3dElement::calcLoads(const State& s) const {
  Loads l;
  if (!enabled_) return l;
  const Vec3& v_O = fuselage_.getBodyOriginVelocity(s);
  const double v = std::hypot(v_O[0], v_O[1]);
  const Vec3 along = horizontalUnit(v_O, horizontalUnit(fuselage_.getBodyRotation(s).x(), Vec3(1, 0, 0)));
  const AirframeForces f = airframeForces(ac_, v, chute_.outAt(s.getTime()));
  // The lift at the pitch: Cy(theta) q S (class comment).
  const Vec3 body_x = fuselage_.getBodyRotation(s).x();
  const double pitch = std::atan2(body_x[2], std::hypot(body_x[0], body_x[1]));
  l.drag_lift = -f.drag_N * along + liftAtPitch(ac_, v, lift_slope_per_rad_, pitch) * kUp;
  l.chute = -f.chute_N * along;
  l.thrust = f.thrust_N * fuselage_.getBodyRotation(s).x();
  const Vec3 v_chute = fuselage_.findStationVelocityInGround(s, Vec3(0, 0, ac_.geometry.chute_line_above_cg_m));
  const Vec3 v_thrust = fuselage_.findStationVelocityInGround(s, Vec3(0, 0, ac_.geometry.thrust_line_above_cg_m));
  l.power_W = ~l.drag_lift * v_O + ~l.chute * v_chute + ~l.thrust * v_thrust;
  return l;
}

void Airframe3dElement::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<Vec3>&,
                                  SimTK::Vector&) const {
  if (!enabled_) return;
  const Loads l = calcLoads(s);
  fuselage_.applyForceToBodyPoint(s, Vec3(0), l.drag_lift, body_forces);
  fuselage_.applyForceToBodyPoint(s, Vec3(0, 0, ac_.geometry.chute_line_above_cg_m), l.chute, body_forces);
  fuselage_.applyForceToBodyPoint(s, Vec3(0, 0, ac_.geometry.thrust_line_above_cg_m), l.thrust, body_forces);
}

void Airframe3dElement::realizeTopology(State& s) const { work_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0)); }

void Airframe3dElement::realizeAcceleration(const State& s) const { matter_.updZDot(s)[work_ix_] = calcLoads(s).power_W; }

}  // namespace lgsim::mb3d
