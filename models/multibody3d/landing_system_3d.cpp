#include "models/multibody3d/landing_system_3d.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "gear_dynamics/errors.hpp"
#include "models/trim_newton.hpp"
#include "gear_dynamics/oleo_strut.hpp"

namespace lgsim::mb3d {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

LandingSystem3d::LandingSystem3d(const AircraftParams& ac, const Runway& runway, const ChuteSettings& chute,
                                 LandingSystem3dOptions options)
    : ac_(ac), matter_(system_), forces_(system_) {
  ac.validate();
  if (ac.braked_wheels != 2)
    throw InputError("the 3D model has two main legs with one braked wheel each: it needs braked_wheels: 2 (the file "
                     "has " + std::to_string(ac.braked_wheels) + ")");
  const double g = ac.gravity_mps2;
  const double W = ac.weight_N();
  const double a = ac.geometry.main_gear_aft_m, b = ac.geometry.nose_gear_ahead_m, hc = ac.geometry.cg_height_m;
  const double half_track = 0.5 * ac.geometry.main_gear_track_m;
  SimTK::Force::Gravity(forces_, matter_, -SimTK::ZAxis, g);

  // Per leg: its parameters, where its contact is at the gravity-only equilibrium, the load it carries there
  // (each main leg half the main gear's W b / (a + b), the nose W a / (a + b): spec 1, 10).
  const GearLegParams* leg_params[3] = {&ac.gear.main, &ac.gear.main, &ac.gear.nose};
  const double leg_x[3] = {-a, -a, b};
  const double leg_y[3] = {half_track, -half_track, 0.0};
  const double static_load[3] = {0.5 * W * b / (a + b), 0.5 * W * b / (a + b), W * a / (a + b)};

  Vec3 p_O_hub[3];
  double fuselage_mass = ac.mass_kg;
  Vec3 unsprung_moment(0);
  for (int i = 0; i < 3; ++i) {
    LegModel& L = legs_[i];
    const GearLegParams& p = *leg_params[i];
    L.oleo_params = p.strut;
    L.tire_params = p.tire;
    L.wheel_params = p.wheel;
    L.unsprung_kg = p.strut_mass_kg + p.wheel_mass_kg;
    const double hub_height = p.tire.free_radius_m - static_load[i] / p.tire.stiffness_Npm;
    p_O_hub[i] = Vec3(leg_x[i], leg_y[i], hub_height - hc);
    fuselage_mass -= L.unsprung_kg;
    unsprung_moment += L.unsprung_kg * p_O_hub[i];
  }
  if (fuselage_mass <= 0.0) throw InputError("the gear's unsprung masses exceed the aircraft mass (mass_kg)");
  const Vec3 p_O_Fcm = -unsprung_moment / fuselage_mass;  // the whole aircraft's CG at O
  const SimTK::Inertia I_Fcm(ac.roll_inertia_kgm2, ac.pitch_inertia_kgm2, ac.yaw_inertia_kgm2);
  const SimTK::Body::Rigid fuselage_body(
      SimTK::MassProperties(fuselage_mass, p_O_Fcm, I_Fcm.shiftFromMassCenter(-p_O_Fcm, fuselage_mass)));
  fuselage_ = MobilizedBody::Free(matter_.updGround(), Transform(), fuselage_body, Transform());

  // Slider frames: x along the body's +z; pin frames: z along the body's +y (the axle).
  const Rotation x_along_body_z(-SimTK::Pi / 2, SimTK::YAxis);
  const Rotation z_along_body_y(-SimTK::Pi / 2, SimTK::XAxis);
  const RunwaySide sides[3] = {RunwaySide::Left, RunwaySide::Right, RunwaySide::Left};
  for (int i = 0; i < 3; ++i) {
    LegModel& L = legs_[i];
    const bool nose = i == int(Wheel::Nose);
    const double s_static = oleoStaticStroke(L.oleo_params, static_load[i] - L.unsprung_kg * g);
    const Vec3 p_O_extended = p_O_hub[i] - Vec3(0, 0, s_static);
    const GearLegParams& p = *leg_params[i];
    const double m_strut = p.strut_mass_kg, m_wheel = p.wheel_mass_kg, J = L.wheel_params.spin_inertia_kgm2;
    const SimTK::Body::Rigid strut_body(SimTK::MassProperties(m_strut, Vec3(0), SimTK::Inertia(m_strut * 0.01)));
    const SimTK::Body::Rigid wheel_body(SimTK::MassProperties(m_wheel, Vec3(0), SimTK::Inertia(J / 2, J, J / 2)));
    L.strut = MobilizedBody::Slider(fuselage_, Transform(x_along_body_z, p_O_extended), strut_body,
                                    Transform(x_along_body_z));
    L.wheel = MobilizedBody::Pin(L.strut, Transform(z_along_body_y), wheel_body, Transform(z_along_body_y));
    L.strut.setDefaultQ(s_static);

    auto* oleo = new mb::OleoStrutElement(matter_, L.strut, L.oleo_params);
    SimTK::Force::Custom(forces_, oleo);  // the force subsystem owns the element
    L.oleo = oleo;
    const WheelHeading heading =
        !nose ? WheelHeading::Rolling : (options.nose_steered ? WheelHeading::Steered : WheelHeading::Caster);
    RunwayLookup3d lookup{&runway, sides[i], &runway_origin_x_m_, nose};
    auto* tire = new Tire3dElement(matter_, L.wheel, fuselage_, L.tire_params,
                                   nose ? options.nose_lateral : options.main_lateral, heading,
                                   options.tire_relaxation, lookup);
    SimTK::Force::Custom(forces_, tire);
    L.tire = tire;
    auto* wb = new WheelBrake3dElement(matter_, L.wheel, *tire, ac.brake, /*braked=*/!nose,
                                       L.wheel_params.bearing_damping_Nms);
    SimTK::Force::Custom(forces_, wb);
    L.brake = wb;
  }
  auto* air = new Airframe3dElement(matter_, fuselage_, ac_, chute, options.airframe_loads, options.lift_slope_per_rad);
  SimTK::Force::Custom(forces_, air);
  airframe_ = air;
  fuselage_.setDefaultTranslation(Vec3(0.0, 0.0, hc));
  system_.realizeTopology();
}

void LandingSystem3d::setAttitude(State& s, double height_m, double theta_rad, double roll_rad) const {
  // Body-fixed Y then X (heading 0): R = Ry(theta) Rx(roll) (landing_system_3d.hpp).
  const Rotation R = Rotation(theta_rad, SimTK::YAxis) * Rotation(roll_rad, SimTK::XAxis);
  fuselage_.setQToFitRotation(s, R);
  const SimTK::Vector& q = s.getQ();
  const int q0 = int(fuselage_.getFirstQIndex(s));
  fuselage_.setQToFitTranslation(s, Vec3(q[q0 + 4], q[q0 + 5], height_m));
}

double LandingSystem3d::getHeading(const State& s) const {
  return fuselage_.getBodyRotation(s)
      .convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::YAxis, SimTK::XAxis)[0];
}

double LandingSystem3d::getPitch(const State& s) const {
  return -fuselage_.getBodyRotation(s)
              .convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::YAxis,
                                                     SimTK::XAxis)[1];
}

double LandingSystem3d::getRoll(const State& s) const {
  return fuselage_.getBodyRotation(s)
      .convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::YAxis, SimTK::XAxis)[2];
}

double LandingSystem3d::getPitchRate(const State& s) const {
  return -(~fuselage_.getBodyAngularVelocity(s) * fuselage_.getBodyRotation(s).y());
}

LegReadout3d LandingSystem3d::readLeg(const State& s, Wheel w) const {
  const LegModel& L = legs_[int(w)];
  LegReadout3d r;
  r.stroke_m = L.oleo->getStroke(s);
  r.stroke_rate_mps = L.oleo->getStrokeRate(s);
  r.strut = L.oleo->calcStrutForce(s);
  r.tire = L.tire->calcContact(s);
  r.brake_torque_Nm = L.brake->calcBrakeTorque(s);
  r.pressure_Pa = L.brake->getPressure(s);
  return r;
}

void LandingSystem3d::setRunwayOrigin(const State& s) {
  system_.realize(s, SimTK::Stage::Position);
  runway_origin_x_m_ = legs_[int(Wheel::Left)].wheel.getBodyOriginLocation(s)[0];
}

double LandingSystem3d::getDissipatedWork(const State& s) const {
  double w = 0.0;
  for (const LegModel& L : legs_)
    w += L.oleo->getDissipatedWork(s) + L.tire->getDissipatedWork(s) + L.brake->getDissipatedWork(s);
  return w;
}

void LandingSystem3d::setWheelsRollingFree(State& s) const {
  system_.realize(s, SimTK::Stage::Velocity);
  // Free rolling: the wheel's spin in ground times R is the hub's speed along its heading; the pin's rate is relative
  // to the strut, which turns with the fuselage. (Hub velocities do not depend on the pins' rates.)
  double u_pin[3];
  for (int i = 0; i < 3; ++i) {
    const LegModel& L = legs_[i];
    const TireContact3d c = L.tire->calcContact(s);
    const Vec3 axle = L.wheel.getBodyRotation(s).y();
    const double strut_rate = ~L.strut.getBodyAngularVelocity(s) * axle;
    u_pin[i] = c.heading_speed_mps / c.loaded_radius_m - strut_rate;
  }
  for (int i = 0; i < 3; ++i) {
    legs_[i].wheel.setOneU(s, 0, u_pin[i]);
    legs_[i].tire->setRelaxedSlip(s, 0.0);
    legs_[i].tire->setRelaxedSlipAngle(s, 0.0);
  }
  system_.realize(s, SimTK::Stage::Velocity);
}

State LandingSystem3d::makeTrimmedState(double speed_mps) const {
  State s = system_.getDefaultState();
  s.setTime(0.0);
  fuselage_.setUToFitLinearVelocity(s, Vec3(speed_mps, 0, 0));
  fuselage_.setUToFitAngularVelocity(s, Vec3(0));
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  // Unknowns: height, theta, roll, the three strokes. Residual: their accelerations (quasi-static trim).
  auto apply = [&](const Vec6& z) {
    setAttitude(s, z[0], z[1], z[2]);
    for (int i = 0; i < 3; ++i) legs_[i].strut.setOneQ(s, 0, z[3 + i]);
  };
  auto residual = [&](const Vec6& z) {
    apply(z);
    setWheelsRollingFree(s);
    system_.realize(s, SimTK::Stage::Acceleration);
    Vec6 r;
    r << fuselage_.getOneUDot(s, 5), fuselage_.getOneUDot(s, 1), fuselage_.getOneUDot(s, 0),
        legs_[0].strut.getOneUDot(s, 0), legs_[1].strut.getOneUDot(s, 0), legs_[2].strut.getOneUDot(s, 0);
    return r;
  };
  Vec6 z;
  z << ac_.geometry.cg_height_m, 0.0, 0.0, legs_[0].strut.getOneQ(s, 0), legs_[1].strut.getOneQ(s, 0),
      legs_[2].strut.getOneQ(s, 0);
  const TrimNewtonResult<6> trim = solveTrim<6>(residual, z);
  if (trim.residual_norm <= kTrimConvergedNorm) return s;
  // As in the planar model: followed in speed from rest, the trim reaches the target or shows where it is lost.
  const TrimContinuation<6> path = continueTrimInSpeed<6>(
      [&](double v) { fuselage_.setUToFitLinearVelocity(s, Vec3(v, 0, 0)); }, residual, z, speed_mps, kTrimConvergedNorm);
  if (!path.converged) throw InputError(trimLostMessage("multibody3d", ac_, speed_mps, path));
  return s;
}

State LandingSystem3d::makeTouchdownState(double speed_mps, double sink_rate_mps, double pitch_rad,
                                          double clearance_m) const {
  State s = system_.getDefaultState();
  s.setTime(0.0);
  for (const LegModel& L : legs_) {
    L.strut.setOneQ(s, 0, oleoHangingStroke(L.oleo_params));
    L.wheel.setOneU(s, 0, 0.0);
  }
  // theta is nose-down positive (landing_system_3d.hpp): a nose-up pitch is theta = -pitch.
  setAttitude(s, 0.0, -pitch_rad, 0.0);
  system_.realize(s, SimTK::Stage::Position);
  // Both main hubs are at one height (wings level): put them R0 + clearance above the runway.
  const double main_hub_at_zero_height = legs_[int(Wheel::Left)].wheel.getBodyOriginLocation(s)[2];
  setAttitude(s, legs_[int(Wheel::Left)].tire_params.free_radius_m + clearance_m - main_hub_at_zero_height, -pitch_rad,
              0.0);
  fuselage_.setUToFitLinearVelocity(s, Vec3(speed_mps, 0.0, -sink_rate_mps));
  fuselage_.setUToFitAngularVelocity(s, Vec3(0));
  system_.realize(s, SimTK::Stage::Velocity);
  // A wheel that does not turn: the relaxed slip sits at the kinematic one (1 for a main wheel), the relaxed slip
  // angle at the kinematic one (0: no lateral velocity).
  double slip[3], slip_angle[3];
  for (int i = 0; i < 3; ++i) {
    const TireContact3d c = legs_[i].tire->calcContact(s);
    slip[i] = c.slip;
    slip_angle[i] = c.slip_angle_rad;
  }
  for (int i = 0; i < 3; ++i) {
    legs_[i].tire->setRelaxedSlip(s, slip[i]);
    legs_[i].tire->setRelaxedSlipAngle(s, slip_angle[i]);
  }
  system_.realize(s, SimTK::Stage::Velocity);
  return s;
}

}  // namespace lgsim::mb3d
