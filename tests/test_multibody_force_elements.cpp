// The multibody force elements (models/multibody/force_elements.hpp) against hand computations of the
// pure laws at random states (spec 1, 2, 4, 5, 10), in the manner of Simbody's TestForces: build the
// landing system, set positions, velocities and z-states (relaxed slip, brake pressure) at random, and
// compare what one element alone applies (Force::calcForceContribution) with the law written out here.
// Kinematic inputs (hub position and velocity, wheel spin) are read from Simbody; the laws are not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "models/ground_loads.hpp"
#include "models/multibody/landing_system.hpp"
#include "scenarios/io/aircraft_file.hpp"

namespace lgsim {
namespace {

using mb::Leg;
using SimTK::SpatialVec;
using SimTK::Vec3;

constexpr int kStates = 100;
constexpr double kWetFrom_m = 300.0, kIceFrom_m = 450.0, kChuteOut_s = 0.5;

// Spec 2's table, written out again so that the test does not read the runway's own lookup.
PacejkaCoefficients conditionAt(double x_m) {
  if (x_m < kWetFrom_m) return {14.0326, 1.5344, 0.8};
  if (x_m < kIceFrom_m) return {8.2098, 2.0192, 0.4};
  return {7.201788, 2.0875, 0.2};
}
double pacejkaMu(const PacejkaCoefficients& c, double slip) { return c.D * std::sin(c.C * std::atan(c.B * slip)); }

struct Fixture {
  AircraftParams ac = referenceAircraft();
  Runway runway{{RunwaySegment{0.0, "dry", {14.0326, 1.5344, 0.8}}, RunwaySegment{kWetFrom_m, "wet", {8.2098, 2.0192, 0.4}},
                 RunwaySegment{kIceFrom_m, "ice", {7.201788, 2.0875, 0.2}}},
                false};
  ChuteSettings chute{true, kChuteOut_s};
  double lift_slope = touchdownLiftSlope(ac, 72.0, 6.0 * std::numbers::pi / 180.0, 1.0);
  mb::LandingSystem sys{ac, runway, chute, {true, true, lift_slope}};
  std::mt19937 rng{20261213};

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

  /// A random state around the gear's working range: some tires airborne, some lifting off (radial
  /// damping pulling below zero), wheels at rest relative to their struts in a fifth of the states.
  SimTK::State randomState() {
    SimTK::State s = sys.defaultState();
    fillRandomState(s);
    sys.system().realize(s, SimTK::Stage::Acceleration);
    return s;
  }

  /// A random state whose main tire is lifting off: deflected by less than 2 mm and rising at 3 m/s, so
  /// that the radial damping outweighs the spring and the clamp Fz >= 0 acts.
  SimTK::State liftingOffState() {
    SimTK::State s = sys.defaultState();
    fillRandomState(s);
    sys.system().realize(s, SimTK::Stage::Position);
    const double hub = sys.wheel(Leg::Main).getBodyOriginLocation(s)[1];
    const double deflection = uniform(0.0, 2e-3);
    sys.fuselage().setOneQ(s, 2, sys.getHeight(s) + sys.lumpedTire(Leg::Main).free_radius_m - deflection - hub);
    sys.fuselage().setOneU(s, 0, 0.0);
    sys.fuselage().setOneU(s, 2, 3.0);
    sys.strut(Leg::Main).setOneU(s, 0, 0.0);
    sys.system().realize(s, SimTK::Stage::Acceleration);
    return s;
  }

  void fillRandomState(SimTK::State& s) {
    s.setTime(uniform(0.0, 2.0 * kChuteOut_s));
    const auto& fus = sys.fuselage();
    fus.setOneQ(s, 0, uniform(-0.08, 0.15));            // pitch [rad]
    fus.setOneQ(s, 1, uniform(0.0, 700.0));             // x: every runway segment
    fus.setOneQ(s, 2, ac.geometry.cg_height_m + uniform(-0.1, 0.15));
    fus.setOneU(s, 0, uniform(-0.5, 0.5));
    fus.setOneU(s, 1, uniform(0.2, 80.0));              // braking domain: rolling forwards
    fus.setOneU(s, 2, uniform(-3.0, 3.0));
    for (Leg leg : {Leg::Main, Leg::Nose}) {
      sys.strut(leg).setOneQ(s, 0, uniform(0.0, sys.lumpedOleo(leg).stroke_max_m));
      sys.strut(leg).setOneU(s, 0, uniform(-2.0, 2.0));
      const bool at_rest = uniform(0.0, 1.0) < 0.2;
      sys.wheel(leg).setOneU(s, 0, at_rest ? 0.0 : uniform(1.0, 250.0));
      sys.tire(leg).setRelaxedSlip(s, uniform(0.0, 1.0));
    }
    sys.brake(Leg::Main).setPressure(s, uniform(0.0, ac.brake.pressure_max_Pa));
    sys.brake(Leg::Main).setValveCommand(s, uniform(0.0, ac.brake.pressure_max_Pa));
  }

  struct Contribution {
    SimTK::Vector_<SpatialVec> body;
    SimTK::Vector mobility;
  };
  Contribution contributionOf(const SimTK::Force& force, const SimTK::State& s) const {
    Contribution c;
    SimTK::Vector_<Vec3> particles;
    force.calcForceContribution(s, c.body, particles, c.mobility);
    return c;
  }
};

/// Spec 1, 10: the radial spring-damper of one (lumped) tire, only pushing.
struct HandTire {
  double h = 0, R = 0, omega = 0, v = 0, Fz = 0, mu = 0, Fx = 0;
  double sliding_share = 1;  ///< sigma_eff / sigma of the sliding tread at the relaxed slip (M3a)
};
HandTire handTire(Fixture& f, const SimTK::State& s, Leg leg) {
  const TireParams& p = f.sys.lumpedTire(leg);
  const Vec3 p_GH = f.sys.wheel(leg).getBodyOriginLocation(s);
  const Vec3 v_GH = f.sys.wheel(leg).getBodyOriginVelocity(s);
  HandTire t;
  t.h = p_GH[1];
  t.v = v_GH[0];
  t.omega = -f.sys.wheel(leg).getBodyAngularVelocity(s)[2];
  t.R = std::min(t.h, p.free_radius_m);
  const double deflection = p.free_radius_m - t.h;
  t.Fz = deflection > 0.0 ? std::max(p.stiffness_Npm * deflection - p.damping_Nspm * v_GH[1], 0.0) : 0.0;
  // mu at the relaxation tire's force slip (tire_slip.hpp: the relaxed slip, handed to the kinematic one below v_b)
  const PacejkaCoefficients c = conditionAt(p_GH[0]);
  const double kappa = f.sys.tire(leg).getRelaxedSlip(s);
  // M3a by hand: the secant slip stiffness over the initial one, mu(kappa) / (kappa B C D), within [s_min, 1].
  if (kappa > 1e-9)
    t.sliding_share = std::clamp(pacejkaMu(c, kappa) / (kappa * c.B * c.C * c.D), p.sliding_relaxation_share_min, 1.0);
  const double force_slip = relaxedTireSlip(p.relaxedSlipLaw(), kappa, pacejkaMu(c, kappa), c.B * c.C * c.D, t.v,
                                            t.omega, t.R).force_slip;
  t.mu = pacejkaMu(c, force_slip);
  t.Fx = -t.mu * t.Fz;
  return t;
}

double relativeTolerance(double scale) { return 1e-9 * std::max(scale, 1.0); }

TEST(MultibodyForceElements, TireAppliesRadialLoadAndPacejkaForceAtTheContactPoint) {
  Fixture f;
  int in_contact = 0, airborne = 0, lifting_off = 0;
  for (int k = 0; k < kStates + kStates / 10; ++k) {
    const SimTK::State s = k < kStates ? f.randomState() : f.liftingOffState();
    for (Leg leg : {Leg::Main, Leg::Nose}) {
      const HandTire t = handTire(f, s, leg);
      const auto c = f.contributionOf(f.sys.tireForce(leg), s);
      const SimTK::MobilizedBodyIndex wheel = f.sys.wheel(leg).getMobilizedBodyIndex();
      const Vec3 force = c.body[wheel][1], moment_about_hub = c.body[wheel][0];
      const double scale = std::abs(t.Fz);
      EXPECT_GE(force[1], 0.0) << "the tire only pushes";
      EXPECT_NEAR(force[1], t.Fz, relativeTolerance(scale)) << "state " << k;
      EXPECT_NEAR(force[0], t.Fx, relativeTolerance(scale)) << "state " << k;
      EXPECT_NEAR(force[2], 0.0, 1e-12);
      // Applied at the contact point C, h below the hub on the runway: moment about the hub
      // p_HC x F = (0, -h, 0) x (Fx, Fz, 0) = (0, 0, h Fx); about C itself none.
      EXPECT_NEAR(moment_about_hub[2], t.h * t.Fx, relativeTolerance(scale)) << "state " << k;
      const Vec3 moment_about_contact = moment_about_hub + Vec3(0, t.h, 0) % force;
      EXPECT_NEAR(moment_about_contact.norm(), 0.0, relativeTolerance(scale));
      // The reaction -F at C acts on the runway (Ground); no other body of the aircraft is loaded by it.
      for (SimTK::MobilizedBodyIndex b(1); b < f.sys.matter().getNumBodies(); ++b)
        if (b != wheel) EXPECT_EQ(c.body[b].norm(), 0.0) << "body " << int(b);
      EXPECT_EQ(c.mobility.norm(), 0.0);
      // Relaxation-length slip with the sliding tread and the carcass damper (spec 2's M3 with M3a and M3c,
      // docs/model.md 3.4): (sigma_eff + tau_c V) kappa_dot = v - omega R - V kappa, V = max(|v|, 1).
      const TireParams& tire = leg == Leg::Main ? f.ac.gear.main.tire : f.ac.gear.nose.tire;
      const double V = std::max(std::abs(t.v), 1.0);
      const double kappa = f.sys.tire(leg).getRelaxedSlip(s);
      const double kappa_dot = (t.v - t.omega * t.R - V * kappa) /
                               (tire.relaxation_length_m * t.sliding_share + tire.carcass_damping_time_s * V);
      EXPECT_NEAR(f.sys.tire(leg).getRelaxedSlipRate(s), kappa_dot, 1e-9 * std::max(std::abs(kappa_dot), 1.0));

      const TireParams& p = f.sys.lumpedTire(leg);
      if (t.h >= p.free_radius_m) ++airborne;
      else if (t.Fz == 0.0) ++lifting_off;
      else ++in_contact;
    }
  }
  // The random states cover each branch of the law.
  EXPECT_GT(in_contact, 40);
  EXPECT_GT(airborne, 5);
  EXPECT_GT(lifting_off, kStates / 20);
}

TEST(MultibodyForceElements, BrakeTorquesAreEqualAndOppositeAndHoldAStoppedWheel) {
  Fixture f;
  int held = 0, spinning = 0;
  for (int k = 0; k < kStates; ++k) {
    const SimTK::State s = f.randomState();
    for (Leg leg : {Leg::Main, Leg::Nose}) {
      const bool braked = leg == Leg::Main;
      const GearLegParams& g = braked ? f.ac.gear.main : f.ac.gear.nose;
      const double legs = braked ? f.ac.braked_wheels : 1.0;
      const double Bw = legs * g.wheel.bearing_damping_Nms;
      const double P = braked ? f.sys.brake(leg).getPressure(s) : 0.0;
      // Spec 4: Tb_capacity = Kb max(P - P0, 0), n brakes on the lumped wheel.
      const double capacity =
          braked ? legs * f.ac.brake.torque_gain_Nm_per_Pa * std::max(P - f.ac.brake.return_pressure_Pa, 0.0) : 0.0;
      const double omega = f.sys.wheel(leg).getOneU(s, 0);  // relative to the strut
      const HandTire t = handTire(f, s, leg);
      const double drive = -t.Fx * t.R;  // the tire's torque about the axle, spinning the wheel forwards
      // Spec 4, 10: a spinning wheel feels the full capacity; a stopped one is held while the torque
      // that would turn it is within the capacity (stiction), else the capacity acts.
      double Tb = capacity;
      if (omega <= 0.0) Tb = std::min(drive - Bw * omega, capacity);
      const double expected_mobility = -(Tb + Bw * omega);

      const auto c = f.contributionOf(f.sys.brakeForce(leg), s);
      for (SimTK::MobilizedBodyIndex b(0); b < f.sys.matter().getNumBodies(); ++b) EXPECT_EQ(c.body[b].norm(), 0.0);
      const SimTK::MobilizedBodyIndex wheel_ix = f.sys.wheel(leg).getMobilizedBodyIndex();
      const SimTK::MobilizedBodyIndex strut_ix = f.sys.strut(leg).getMobilizedBodyIndex();
      // Equal and opposite torques about the pin axis (ground -Z) on wheel and strut: their generalized
      // forces J^T F must equal what the element applied.
      SimTK::Vector_<SpatialVec> torques(f.sys.matter().getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
      torques[wheel_ix][0] = Vec3(0, 0, -expected_mobility);
      torques[strut_ix][0] = Vec3(0, 0, expected_mobility);
      SimTK::Vector generalized;
      f.sys.matter().multiplyBySystemJacobianTranspose(s, torques, generalized);
      const double scale = std::max(std::abs(expected_mobility), 1.0);
      for (int i = 0; i < generalized.size(); ++i)
        EXPECT_NEAR(c.mobility[i], generalized[i], 1e-9 * scale) << "state " << k << " mobility " << i;
      EXPECT_NEAR(f.sys.brake(leg).calcBrakeTorque(s), Tb, 1e-9 * scale);

      // The wheel's net spin torque from tire, brake and bearing.
      const double net = drive + expected_mobility;
      if (omega <= 0.0) {
        EXPECT_GE(net, -1e-9 * scale) << "the brake never drives a stopped wheel backwards";
        if (drive - Bw * omega <= capacity) {
          EXPECT_NEAR(net, 0.0, 1e-9 * scale) << "a stopped wheel within the capacity stays stopped";
          ++held;
        }
      } else {
        EXPECT_NEAR(-expected_mobility, capacity + Bw * omega, 1e-9 * scale) << "full capacity retards a spinning wheel";
        ++spinning;
      }
    }
  }
  EXPECT_GT(held, 5);
  EXPECT_GT(spinning, 100);
}

TEST(MultibodyForceElements, AirframeLoadsActAtTheCgChuteLineAndThrustLine) {
  Fixture f;
  const AircraftParams& ac = f.ac;
  int chute_out = 0, nose_up = 0;
  for (int k = 0; k < kStates; ++k) {
    const SimTK::State s = f.randomState();
    const double theta = f.sys.getPitch(s), v = f.sys.getSpeed(s);
    const double q = 0.5 * ac.air_density_kgpm3 * v * v;
    const double drag = q * ac.aero.drag_coefficient * ac.aero.reference_area_m2;
    const double lift = q * ac.aero.reference_area_m2 * (ac.aero.lift_coefficient + f.lift_slope * std::max(theta, 0.0));
    const bool out = s.getTime() >= kChuteOut_s;
    const double chute = out ? q * ac.chute.drag_coefficient * ac.chute.area_m2 : 0.0;
    const double thrust = ac.thrust.at_rest_N + ac.thrust.slope_N_per_mps * v;
    // Drag back along the runway and lift up through the CG; chute back along the runway at the body
    // point hs above the CG, r = hs (-sin theta, cos theta); thrust along body x, (cos, sin) theta, at ht.
    const Vec3 force(-drag - chute + thrust * std::cos(theta), lift + thrust * std::sin(theta), 0.0);
    // Moments about the CG: hs cos(theta) Fs (the chute lifts the nose) and -ht T (thrust pushes it down).
    const double moment = ac.geometry.chute_line_above_cg_m * std::cos(theta) * chute - ac.geometry.thrust_line_above_cg_m * thrust;

    const auto c = f.contributionOf(f.sys.airframeForce(), s);
    const SimTK::MobilizedBodyIndex fus = f.sys.fuselage().getMobilizedBodyIndex();
    const double scale = std::max(force.norm(), 1.0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(c.body[fus][1][i], force[i], 1e-9 * scale) << "state " << k;
    EXPECT_NEAR(c.body[fus][0][2], moment, 1e-9 * scale) << "state " << k;
    EXPECT_NEAR(c.body[fus][0][0], 0.0, 1e-12);
    EXPECT_NEAR(c.body[fus][0][1], 0.0, 1e-12);
    for (SimTK::MobilizedBodyIndex b(1); b < f.sys.matter().getNumBodies(); ++b)
      if (b != fus) EXPECT_EQ(c.body[b].norm(), 0.0);
    chute_out += out;
    nose_up += theta > 0.0;
  }
  EXPECT_GT(chute_out, 20);
  EXPECT_GT(nose_up, 20);
  EXPECT_LT(nose_up, kStates - 20);
}

TEST(MultibodyForceElements, TouchdownLiftSlopePutsTheWeightOnTheWingAtTheTouchdownAttitude) {
  const AircraftParams ac = referenceAircraft();
  const double v = 72.0, theta = 6.0 * std::numbers::pi / 180.0;
  const double slope = touchdownLiftSlope(ac, v, theta, 1.0);
  const double q_S = 0.5 * ac.air_density_kgpm3 * v * v * ac.aero.reference_area_m2;
  EXPECT_NEAR(q_S * (ac.aero.lift_coefficient + slope * theta), ac.weight_N(), 1e-9 * ac.weight_N());
  // The ground-roll lift fraction gives no slope; a lift below it cannot be reached nose-up.
  EXPECT_NEAR(touchdownLiftSlope(ac, v, theta, q_S * ac.aero.lift_coefficient / ac.weight_N()), 0.0, 1e-9);
  EXPECT_THROW((void)touchdownLiftSlope(ac, v, theta, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace lgsim
