#include "models/multibody/force_elements.hpp"

#include <algorithm>
#include <cmath>

#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/wheel_brake.hpp"
#include "models/ground_loads.hpp"

namespace lgsim::mb {

using SimTK::State;
using SimTK::Vec3;

// ---------------------------------------------------------------------------------------------- oleo
void OleoStrutElement::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<Vec3>&,
                                 SimTK::Vector& mobility_forces) const {
  // The strut force pushes the wheel away from the fuselage: against the stroke coordinate.
  strut_.applyOneMobilityForce(s, 0, -calcStrutForce(s).total_N, mobility_forces);
}

SimTK::Real OleoStrutElement::calcPotentialEnergy(const State& s) const {
  return oleoStrutPotentialEnergy(params_, getStroke(s));
}

void OleoStrutElement::realizeTopology(State& s) const { work_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0)); }

void OleoStrutElement::realizeAcceleration(const State& s) const {
  matter_.updZDot(s)[work_ix_] = calcStrutForce(s).dissipated_W;
}

// ---------------------------------------------------------------------------------------------- tire
TireContact TireElement::calcContact(const State& s) const {
  TireContact c;
  const Vec3& p_GH = wheel_.getBodyOriginLocation(s);
  const Vec3& v_GH = wheel_.getBodyOriginVelocity(s);
  const Vec3& w_GW = wheel_.getBodyAngularVelocity(s);
  c.hub_x_m = p_GH[0];
  c.runway_x_m = frame_.at(c.hub_x_m);
  c.hub_height_m = p_GH[1];
  c.hub_speed_mps = v_GH[0];
  c.omega_radps = -w_GW[2];  // rolling forwards turns the wheel clockwise about +Z
  c.loaded_radius_m = std::min(c.hub_height_m, radial_.free_radius_m);
  c.radial = calcTireRadialForce(radial_, c.hub_height_m, v_GH[1]);
  c.slip = kinematicSlip(c.hub_speed_mps, c.omega_radps, c.loaded_radius_m);
  const PacejkaCoefficients& tire = runway_.segmentAt(c.runway_x_m, s.getTime()).tire;
  c.force_slip = c.slip;
  if (relaxation_) {
    const double kappa = getRelaxedSlip(s);
    const RelaxedSlip relaxed = relaxedTireSlip(radial_.relaxedSlipLaw(), kappa, tire.mu(kappa), tire.B * tire.C * tire.D,
                                                c.hub_speed_mps, c.omega_radps, c.loaded_radius_m);
    c.force_slip = relaxed.force_slip;
    c.kappa_rate = relaxed.kappa_rate;
  }
  c.mu = tire.mu(c.force_slip);
  c.longitudinal_N = -c.mu * c.radial.load_N;
  c.drive_torque_Nm = -c.longitudinal_N * c.loaded_radius_m;
  // The contact's material point is R below the hub: v_GC.x = v_GH.x + (w x p_HC).x = v - omega R.
  c.slip_speed_mps = c.hub_speed_mps - c.omega_radps * c.loaded_radius_m;
  return c;
}

double TireElement::getHeldFriction(const State& s) const {
  return SimTK::Value<double>::downcast(matter_.getDiscreteVariable(s, mu_ix_)).get();
}

void TireElement::setHeldFriction(State& s, double mu) const {
  SimTK::Value<double>::updDowncast(matter_.updDiscreteVariable(s, mu_ix_)).upd() = mu;
}

void TireElement::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<Vec3>&,
                            SimTK::Vector&) const {
  if (multirate_) {
    // Both components at the hub: the tire force's moment about the axle is the sub-model's (class comment).
    const TireRadialForce radial = calcRadial(s);
    if (radial.load_N <= 0.0) return;
    wheel_.applyForceToBodyPoint(s, Vec3(0), Vec3(-getHeldFriction(s) * radial.load_N, radial.load_N, 0.0), body_forces);
    return;
  }
  const TireContact c = calcContact(s);
  if (c.radial.load_N <= 0.0) return;
  const Vec3 p_GC(c.hub_x_m, 0.0, 0.0);  // contact point on the runway plane, below the hub
  const Vec3 p_WC = wheel_.findStationAtGroundPoint(s, p_GC);
  wheel_.applyForceToBodyPoint(s, p_WC, Vec3(c.longitudinal_N, c.radial.load_N, 0.0), body_forces);
}

SimTK::Real TireElement::calcPotentialEnergy(const State& s) const {
  return tireRadialPotentialEnergy(radial_, wheel_.getBodyOriginLocation(s)[1]);
}

void TireElement::realizeTopology(State& s) const {
  kappa_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0));
  work_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0));
  mu_ix_ = matter_.allocateDiscreteVariable(s, SimTK::Stage::Dynamics, new SimTK::Value<double>(0.0));
}

void TireElement::realizeAcceleration(const State& s) const {
  if (multirate_) {
    // The slip state belongs to the sub-model; the work is the radial damping plus the power the held
    // longitudinal force takes from the articulated bodies (handed to the wheel sub-model).
    const TireRadialForce radial = calcRadial(s);
    SimTK::Vector& zdot = matter_.updZDot(s);
    zdot[kappa_ix_] = 0.0;
    const double Fx = radial.load_N > 0.0 ? -getHeldFriction(s) * radial.load_N : 0.0;
    zdot[work_ix_] = radial.dissipated_W - Fx * wheel_.getBodyOriginVelocity(s)[0];
    return;
  }
  const TireContact c = calcContact(s);
  SimTK::Vector& zdot = matter_.updZDot(s);
  // Relaxation-length slip (spec 2); without relaxation the state is left constant.
  zdot[kappa_ix_] = c.kappa_rate;  // 0 without relaxation: the state is left constant
  // Radial damping plus the friction's power at the sliding contact point (-Fx v_GC.x >= 0 when braking).
  zdot[work_ix_] = c.radial.dissipated_W - c.longitudinal_N * c.slip_speed_mps;
}

// --------------------------------------------------------------------------------------------- brake
double WheelBrakeElement::getValveCommand(const State& s) const {
  return SimTK::Value<double>::downcast(matter_.getDiscreteVariable(s, valve_ix_)).get();
}

void WheelBrakeElement::setValveCommand(State& s, double command_Pa) const {
  SimTK::Value<double>::updDowncast(matter_.updDiscreteVariable(s, valve_ix_)).upd() = command_Pa;
}

double WheelBrakeElement::calcBrakeTorque(const State& s) const {
  const double capacity = braked_ ? brakeTorqueCapacity(brake_, getPressure(s)) : 0.0;
  const double omega = getRelativeOmega(s);
  // Stiction (spec 4, 10): the drive torque the brake must hold is the tire's torque about the axle.
  return brakeTorqueOnWheel(omega, tire_.calcContact(s).drive_torque_Nm, bearing_, capacity);
}

double WheelBrakeElement::getHeldStrutTorque(const State& s) const {
  return SimTK::Value<double>::downcast(matter_.getDiscreteVariable(s, torque_ix_)).get();
}

void WheelBrakeElement::setHeldStrutTorque(State& s, double torque_Nm) const {
  SimTK::Value<double>::updDowncast(matter_.updDiscreteVariable(s, torque_ix_)).upd() = torque_Nm;
}

void WheelBrakeElement::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<Vec3>&,
                                  SimTK::Vector& mobility_forces) const {
  if (multirate_) {
    // The reaction of a torque retarding the wheel (about ground -Z, see landing_system.hpp) turns the strut
    // about -Z: torque -T Z on the strut.
    wheel_.getParentMobilizedBody().applyBodyTorque(s, Vec3(0, 0, -getHeldStrutTorque(s)), body_forces);
    return;
  }
  const double omega = getRelativeOmega(s);
  // Brake and bearing retard the wheel's rotation relative to the strut; the pin carries the reaction.
  wheel_.applyOneMobilityForce(s, 0, -(calcBrakeTorque(s) + bearing_ * omega), mobility_forces);
}

void WheelBrakeElement::realizeTopology(State& s) const {
  if (braked_) pressure_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0));
  work_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0));
  valve_ix_ = matter_.allocateDiscreteVariable(s, SimTK::Stage::Dynamics, new SimTK::Value<double>(0.0));
  torque_ix_ = matter_.allocateDiscreteVariable(s, SimTK::Stage::Dynamics, new SimTK::Value<double>(0.0));
}

void WheelBrakeElement::realizeAcceleration(const State& s) const {
  SimTK::Vector& zdot = matter_.updZDot(s);
  if (multirate_) {
    // Pressure in the sub-model; the work is the held torque's power on the strut (taken out of the bodies).
    if (braked_) zdot[pressure_ix_] = 0.0;
    zdot[work_ix_] = getHeldStrutTorque(s) * wheel_.getParentMobilizedBody().getBodyAngularVelocity(s)[2];
    return;
  }
  if (braked_) zdot[pressure_ix_] = brakePressureRate(brake_, getValveCommand(s), getPressure(s));
  const double omega = getRelativeOmega(s);
  zdot[work_ix_] = (calcBrakeTorque(s) + bearing_ * omega) * omega;
}

// ------------------------------------------------------------------------------------------ airframe
AirframeLoadsElement::Loads AirframeLoadsElement::calcLoads(const State& s) const {
  Loads l;
  if (!enabled_) return l;
  const double v = fuselage_.getBodyOriginVelocity(s)[0];
  const AirframeForces f = airframeForces(ac_, v, chute_.outAt(s.getTime()));
  const SimTK::Rotation& R_GB = fuselage_.getBodyRotation(s);
  // The lift at the pitch: Cy(theta) q S (class comment).
  const double pitch = std::atan2(R_GB.x()[1], R_GB.x()[0]);
  l.drag_lift = Vec3(-f.drag_N, liftAtPitch(ac_, v, lift_slope_per_rad_, pitch), 0.0);
  l.chute = Vec3(-f.chute_N, 0.0, 0.0);
  l.thrust = f.thrust_N * R_GB.x();
  const Vec3 v_chute = fuselage_.findStationVelocityInGround(s, Vec3(0, ac_.geometry.chute_line_above_cg_m, 0));
  const Vec3 v_thrust = fuselage_.findStationVelocityInGround(s, Vec3(0, ac_.geometry.thrust_line_above_cg_m, 0));
  l.power_W = ~l.drag_lift * fuselage_.getBodyOriginVelocity(s) + ~l.chute * v_chute + ~l.thrust * v_thrust;
  return l;
}

void AirframeLoadsElement::calcForce(const State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                     SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
  if (!enabled_) return;
  const Loads l = calcLoads(s);
  fuselage_.applyForceToBodyPoint(s, Vec3(0), l.drag_lift, body_forces);
  fuselage_.applyForceToBodyPoint(s, Vec3(0, ac_.geometry.chute_line_above_cg_m, 0), l.chute, body_forces);
  fuselage_.applyForceToBodyPoint(s, Vec3(0, ac_.geometry.thrust_line_above_cg_m, 0), l.thrust, body_forces);
}

void AirframeLoadsElement::realizeTopology(State& s) const { work_ix_ = matter_.allocateZ(s, SimTK::Vector(1, 0.0)); }

void AirframeLoadsElement::realizeAcceleration(const State& s) const { matter_.updZDot(s)[work_ix_] = calcLoads(s).power_W; }

}  // namespace lgsim::mb
