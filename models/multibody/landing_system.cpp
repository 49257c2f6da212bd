#include "models/multibody/landing_system.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/errors.hpp"
#include "models/trim_newton.hpp"

namespace lgsim::mb {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;


LandingSystem::LandingSystem(const AircraftParams& ac, const Runway& runway, const ChuteSettings& chute,
                             LandingSystemOptions options)
    : ac_(ac), matter_(system_), forces_(system_) {
  ac.validate();  // a set-up built in code is checked as strictly as one read from a file
  const double n = ac.braked_wheels;  // the lumped main leg stands for n legs (one braked wheel each)
  const double g = ac.gravity_mps2;
  const double W = ac.weight_N();
  const double a = ac.geometry.main_gear_aft_m, b = ac.geometry.nose_gear_ahead_m, hc = ac.geometry.cg_height_m;
  SimTK::Force::Gravity(forces_, matter_, -SimTK::YAxis, g);

  const GearLegParams* leg_params[2] = {&ac.gear.main, &ac.gear.nose};
  const double leg_count[2] = {n, 1.0};
  const double leg_x[2] = {-a, b};
  // Gravity-only static loads at zero pitch put the whole aircraft's CG a ahead of the main contact
  // and b behind the nose contact: the nose carries W a / (a + b) (spec 1, 10).
  const double static_load[2] = {W * b / (a + b), W * a / (a + b)};

  Vec3 p_O_hub[2];  // hub positions in the fuselage frame at that equilibrium
  double fuselage_mass = ac.mass_kg;
  Vec3 unsprung_moment(0);
  for (int i = 0; i < 2; ++i) {
    LegModel& L = legs_[i];
    const GearLegParams& p = *leg_params[i];
    // The planar model's lumped main leg stands for n legs in parallel: each law's parameters scale.
    L.oleo_params = p.strut.lumped(leg_count[i]);
    L.tire_params = p.tire.lumped(leg_count[i]);
    L.unsprung_kg = leg_count[i] * (p.strut_mass_kg + p.wheel_mass_kg);
    const double hub_height = p.tire.free_radius_m - static_load[i] / L.tire_params.stiffness_Npm;
    p_O_hub[i] = Vec3(leg_x[i], hub_height - hc, 0);
    fuselage_mass -= L.unsprung_kg;
    unsprung_moment += L.unsprung_kg * p_O_hub[i];
  }
  if (fuselage_mass <= 0.0) throw InputError("the gear's unsprung masses exceed the aircraft mass (mass_kg)");
  // The fuselage's own mass centre sits where the whole aircraft's CG ends up at O.
  const Vec3 p_O_Fcm = -unsprung_moment / fuselage_mass;
  const SimTK::Inertia I_Fcm(ac.pitch_inertia_kgm2);  // only the Z (pitch) component matters in the plane
  const SimTK::Body::Rigid fuselage_body(
      SimTK::MassProperties(fuselage_mass, p_O_Fcm, I_Fcm.shiftFromMassCenter(-p_O_Fcm, fuselage_mass)));
  fuselage_ = MobilizedBody::Planar(matter_.updGround(), Transform(), fuselage_body, Transform());

  // Slider frames: x along the fuselage's +Y (a strut without rake, spec 10); pin frames: z along -Z.
  const Rotation x_along_body_y(SimTK::Pi / 2, SimTK::ZAxis);
  const Rotation z_along_minus_z(SimTK::Pi, SimTK::XAxis);
  for (int i = 0; i < 2; ++i) {
    LegModel& L = legs_[i];
    const GearLegParams& p = *leg_params[i];
    const double k = leg_count[i];
    // Static stroke from the gas law at the strut's share of the load (the tire carries the unsprung weight too).
    const double strut_load = static_load[i] - L.unsprung_kg * g;
    const double s_static = oleoStaticStroke(L.oleo_params, strut_load);
    const Vec3 p_O_extended = p_O_hub[i] - Vec3(0, s_static, 0);

    const WheelParams wheel = p.wheel.lumped(k);
    L.wheel_params = wheel;
    const double m_strut = k * p.strut_mass_kg, m_wheel = k * p.wheel_mass_kg, J = wheel.spin_inertia_kgm2;
    const SimTK::Body::Rigid strut_body(SimTK::MassProperties(m_strut, Vec3(0), SimTK::Inertia(m_strut * 0.01)));
    const SimTK::Body::Rigid wheel_body(SimTK::MassProperties(m_wheel, Vec3(0), SimTK::Inertia(J / 2, J / 2, J)));
    L.strut = MobilizedBody::Slider(fuselage_, Transform(x_along_body_y, p_O_extended), strut_body,
                                    Transform(x_along_body_y));
    L.wheel = MobilizedBody::Pin(L.strut, Transform(z_along_minus_z), wheel_body, Transform(z_along_minus_z));
    L.strut.setDefaultQ(s_static);

    auto* oleo = new OleoStrutElement(matter_, L.strut, L.oleo_params);
    L.oleo_ix = SimTK::Force::Custom(forces_, oleo).getForceIndex();  // the force subsystem owns the element
    L.oleo = oleo;
    auto* tire = new TireElement(matter_, L.wheel, L.tire_params, options.tire_relaxation, runway,
                                 runway_frame_, options.multirate);
    L.tire_ix = SimTK::Force::Custom(forces_, tire).getForceIndex();
    L.tire = tire;
    BrakeActuatorParams brake = ac.brake;
    brake.torque_gain_Nm_per_Pa *= k;  // n brakes on the lumped wheel, one command channel
    L.brake_params = brake;
    auto* wb = new WheelBrakeElement(matter_, L.wheel, *tire, brake, /*braked=*/i == int(Leg::Main),
                                     wheel.bearing_damping_Nms, options.multirate);
    L.brake_ix = SimTK::Force::Custom(forces_, wb).getForceIndex();
    L.brake = wb;
  }
  auto* air =
      new AirframeLoadsElement(matter_, fuselage_, ac_, chute, options.airframe_loads, options.lift_slope_per_rad);
  airframe_ix_ = SimTK::Force::Custom(forces_, air).getForceIndex();
  airframe_ = air;

  fuselage_.setDefaultQ(Vec3(0.0, 0.0, hc));
  system_.realizeTopology();
}

LegReadout LandingSystem::readLeg(const State& s, Leg leg) const {
  const LegModel& L = legs_[int(leg)];
  LegReadout r;
  r.stroke_m = L.oleo->getStroke(s);
  r.stroke_rate_mps = L.oleo->getStrokeRate(s);
  r.strut = L.oleo->calcStrutForce(s);
  r.tire = L.tire->calcContact(s);
  r.brake_torque_Nm = L.brake->calcBrakeTorque(s);
  r.pressure_Pa = L.brake->getPressure(s);
  return r;
}

void LandingSystem::setRunwayOrigin(const State& s) {
  system_.realize(s, SimTK::Stage::Position);
  runway_frame_.origin_x_m = legs_[int(Leg::Main)].wheel.getBodyOriginLocation(s)[0];
}

double LandingSystem::calcMechanicalEnergy(const State& s) const { return system_.calcEnergy(s); }

double LandingSystem::getDissipatedWork(const State& s) const {
  double w = 0.0;
  for (const LegModel& L : legs_)
    w += L.oleo->getDissipatedWork(s) + L.tire->getDissipatedWork(s) + L.brake->getDissipatedWork(s);
  return w;
}

void LandingSystem::setWheelsRollingFree(State& s) const {
  system_.realize(s, SimTK::Stage::Velocity);
  // Free rolling: the wheel's rate in ground times R equals the hub speed, and kappa = 0. The pin's
  // rate is relative to the strut, which turns with the fuselage: omega_ground = u_pin - pitch rate.
  // (Hub velocities do not depend on the pins' rates: read them all before setting any.)
  double u_pin[2];
  for (int i = 0; i < 2; ++i) {
    const LegModel& L = legs_[i];
    const double R = std::min(L.wheel.getBodyOriginLocation(s)[1], L.tire_params.free_radius_m);
    u_pin[i] = L.wheel.getBodyOriginVelocity(s)[0] / R + getPitchRate(s);
  }
  for (int i = 0; i < 2; ++i) {
    legs_[i].wheel.setOneU(s, 0, u_pin[i]);
    legs_[i].tire->setRelaxedSlip(s, 0.0);
    // Multirate: the strut carries the bearing's reaction the monolithic brake element applies (unbraked).
    legs_[i].brake->setHeldStrutTorque(s, legs_[i].wheel_params.bearing_damping_Nms * u_pin[i]);
  }
  system_.realize(s, SimTK::Stage::Velocity);
}

State LandingSystem::makeTrimmedState(double speed_mps) const {
  State s = system_.getDefaultState();
  s.setTime(0.0);
  fuselage_.setOneU(s, 1, speed_mps);
  // Unknowns: height, pitch, main stroke, nose stroke. Residual: their accelerations (quasi-static trim).
  auto apply = [&](const Eigen::Vector4d& z) {
    fuselage_.setOneQ(s, 2, z[0]);
    fuselage_.setOneQ(s, 0, z[1]);
    legs_[0].strut.setOneQ(s, 0, z[2]);
    legs_[1].strut.setOneQ(s, 0, z[3]);
  };
  auto residual = [&](const Eigen::Vector4d& z) {
    apply(z);
    setWheelsRollingFree(s);
    system_.realize(s, SimTK::Stage::Acceleration);
    return Eigen::Vector4d(fuselage_.getOneUDot(s, 2), fuselage_.getOneUDot(s, 0), legs_[0].strut.getOneUDot(s, 0),
                           legs_[1].strut.getOneUDot(s, 0));
  };
  Eigen::Vector4d z(getHeight(s), getPitch(s), legs_[0].strut.getOneQ(s, 0), legs_[1].strut.getOneQ(s, 0));
  const TrimNewtonResult<4> trim = solveTrim<4>(residual, z);
  if (trim.residual_norm <= kTrimConvergedNorm) return s;
  // From far away Newton can stall on the nose strut's extension stop; followed in speed from rest, the trim either
  // reaches the target speed or shows where the quasi-static equilibrium is lost.
  const TrimContinuation<4> path = continueTrimInSpeed<4>([&](double v) { fuselage_.setOneU(s, 1, v); }, residual, z,
                                                          speed_mps, kTrimConvergedNorm);
  if (!path.converged) throw InputError(trimLostMessage("multibody", ac_, speed_mps, path));
  return s;
}

State LandingSystem::makeTouchdownState(double speed_mps, double sink_rate_mps, double pitch_rad,
                                        double clearance_m) const {
  State s = system_.getDefaultState();
  s.setTime(0.0);
  // Struts hang on their extension stops (oleoHangingStroke).
  for (const LegModel& L : legs_) {
    L.strut.setOneQ(s, 0, oleoHangingStroke(L.oleo_params));
    L.wheel.setOneU(s, 0, 0.0);
  }
  fuselage_.setOneQ(s, 0, pitch_rad);
  fuselage_.setOneQ(s, 1, 0.0);
  fuselage_.setOneQ(s, 2, 0.0);
  system_.realize(s, SimTK::Stage::Position);
  const double main_hub_at_zero_height = legs_[0].wheel.getBodyOriginLocation(s)[1];
  fuselage_.setOneQ(s, 2, legs_[0].tire_params.free_radius_m + clearance_m - main_hub_at_zero_height);
  fuselage_.setOneU(s, 0, 0.0);
  fuselage_.setOneU(s, 1, speed_mps);
  fuselage_.setOneU(s, 2, -sink_rate_mps);
  system_.realize(s, SimTK::Stage::Velocity);
  // A wheel that does not turn: the relaxed slip sits at the kinematic one.
  const double slip[2] = {legs_[0].tire->calcContact(s).slip, legs_[1].tire->calcContact(s).slip};
  for (int i = 0; i < 2; ++i) legs_[i].tire->setRelaxedSlip(s, slip[i]);
  system_.realize(s, SimTK::Stage::Velocity);
  return s;
}

}  // namespace lgsim::mb
