// Single-gear drop test (spec 1, 5; 14 CFR 25.473 / 25.723: a limit sink rate of 3.05 m/s with the
// wing lift equal to the weight): one main leg's share of the aircraft's mass on one oleo strut and
// tire, 2 degrees of freedom (sprung-mass height, stroke). A small Simbody system built with the
// project's OleoStrutElement and TireElement is checked against the same 2-DOF equations of motion
// written out here and integrated by a fixed-step RK4:
//   M y_s'' = -M g + L + F(s, s_dot),  m y_u'' = -m g - F(s, s_dot) + Fz(y_u, y_u_dot),  s = y_u - y_s + L0,
// with F the oleo law and Fz the tire's radial law (both pure laws, tested on their own in
// test_oleo_strut.cpp) and the lift L = M g.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "models/multibody/force_elements.hpp"
#include "scenarios/io/aircraft_file.hpp"

namespace lgsim {
namespace {

using SimTK::Vec3;

constexpr double kSinkRate_mps = 3.05;  // 14 CFR 25.473 limit sink rate
constexpr double kStrutLength_m = 1.0;  // sprung-mass origin to the strut's fully extended hub [m]
constexpr double kDuration_s = 0.4;     // the first compression and the rebound

struct DropSetup {
  OleoStrutParams oleo;
  TireParams tire;
  double sprung_kg = 0.0, unsprung_kg = 0.0, g = 9.81;
  double sigma_m = 0.25;
  // Initial state: the strut hangs on its extension stop (preload held by the stop spring), the tire
  // just touches the runway, everything sinks at the limit sink rate.
  double s0 = 0.0;
  [[nodiscard]] double initialSprungHeight() const { return tire.free_radius_m + kStrutLength_m - s0; }
};

DropSetup mainLegDrop() {
  const AircraftParams ac = referenceAircraft();
  const GearLegParams& p = ac.gear.main;
  DropSetup d;
  d.oleo = p.strut;  // one leg's strut and tire, as the aircraft file gives them (not lumped)
  d.tire = p.tire;
  d.unsprung_kg = p.strut_mass_kg + p.wheel_mass_kg;
  // One main leg's static share of the aircraft, W b / ((a + b) n), less its unsprung mass.
  const double leg_share_kg = ac.mass_kg * ac.geometry.nose_gear_ahead_m /
                              (ac.geometry.main_gear_aft_m + ac.geometry.nose_gear_ahead_m) / ac.braked_wheels;
  d.sprung_kg = leg_share_kg - d.unsprung_kg;
  d.g = ac.gravity_mps2;
  d.sigma_m = p.tire.relaxation_length_m;
  d.s0 = -oleoGasForce(d.oleo, 0.0) / d.oleo.end_stop_stiffness_Npm;
  return d;
}

struct Peaks {
  double stroke_m = 0.0, strut_force_N = 0.0, tire_load_N = 0.0;
  void update(const DropSetup& d, double s, double s_dot, double hub_height, double hub_rate) {
    stroke_m = std::max(stroke_m, s);
    strut_force_N = std::max(strut_force_N, calcOleoStrutForce(d.oleo, s, s_dot).total_N);
    tire_load_N = std::max(tire_load_N, calcTireRadialForce(d.tire, hub_height, hub_rate).load_N);
  }
};

// ----------------------------------------------------------------------------- the hand-written model
using DropState = std::array<double, 4>;  // y_s, y_s_dot, s, s_dot

DropState dropRates(const DropSetup& d, const DropState& x) {
  const double y_u = x[0] - kStrutLength_m + x[2], y_u_dot = x[1] + x[3];
  const double F = calcOleoStrutForce(d.oleo, x[2], x[3]).total_N;
  const double Fz = calcTireRadialForce(d.tire, y_u, y_u_dot).load_N;
  const double lift = d.sprung_kg * d.g;
  const double a_s = (-d.sprung_kg * d.g + lift + F) / d.sprung_kg;
  const double a_u = (-d.unsprung_kg * d.g - F + Fz) / d.unsprung_kg;
  return {x[1], a_s, x[3], a_u - a_s};
}

Peaks integrateByHand(const DropSetup& d, double h) {
  DropState x = {d.initialSprungHeight(), -kSinkRate_mps, d.s0, 0.0};
  Peaks peaks;
  const auto add = [](const DropState& a, const DropState& k, double f) {
    DropState r;
    for (int i = 0; i < 4; ++i) r[i] = a[i] + f * k[i];
    return r;
  };
  const int steps = static_cast<int>(std::round(kDuration_s / h));
  for (int n = 0; n < steps; ++n) {
    const DropState k1 = dropRates(d, x);
    const DropState k2 = dropRates(d, add(x, k1, h / 2));
    const DropState k3 = dropRates(d, add(x, k2, h / 2));
    const DropState k4 = dropRates(d, add(x, k3, h));
    for (int i = 0; i < 4; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    peaks.update(d, x[2], x[3], x[0] - kStrutLength_m + x[2], x[1] + x[3]);
  }
  return peaks;
}

// --------------------------------------------------------------------------------- the Simbody model
/// The wing's lift on the sprung mass: a constant upward force equal to its weight.
class LiftEqualsWeight final : public SimTK::Force::Custom::Implementation {
 public:
  LiftEqualsWeight(const SimTK::MobilizedBody& body, double lift_N) : body_(body), lift_N_(lift_N) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces, SimTK::Vector_<Vec3>&,
                 SimTK::Vector&) const override {
    body_.applyBodyForce(s, SimTK::SpatialVec(Vec3(0), Vec3(0, lift_N_, 0)), body_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  SimTK::MobilizedBody body_;
  double lift_N_;
};

Peaks integrateWithSimbody(const DropSetup& d, double accuracy, double sample_s) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, d.g);
  const SimTK::Rotation x_along_y(SimTK::Pi / 2, SimTK::ZAxis);
  const SimTK::Body::Rigid sprung_body(SimTK::MassProperties(d.sprung_kg, Vec3(0), SimTK::Inertia(1.0)));
  const SimTK::Body::Rigid unsprung_body(SimTK::MassProperties(d.unsprung_kg, Vec3(0), SimTK::Inertia(1.0)));
  // Sprung mass: height above the runway. Strut: q = stroke along the sprung body's +Y (compressing).
  SimTK::MobilizedBody::Slider sprung(matter.updGround(), SimTK::Transform(x_along_y), sprung_body,
                                      SimTK::Transform(x_along_y));
  SimTK::MobilizedBody::Slider strut(sprung, SimTK::Transform(x_along_y, Vec3(0, -kStrutLength_m, 0)), unsprung_body,
                                     SimTK::Transform(x_along_y));
  const Runway runway({RunwaySegment{0.0, "dry", PacejkaCoefficients{14.0326, 1.5344, 0.8}}}, false);
  // The force subsystem owns the elements. The tire rolls nowhere (no horizontal motion): only its
  // radial force acts, as in the 2-DOF equations.
  SimTK::Force::Custom(forces, new mb::OleoStrutElement(matter, strut, d.oleo));
  const mb::RunwayFrame frame;  // the runway from X = 0 (the wheel does not roll)
  SimTK::Force::Custom(forces, new mb::TireElement(matter, strut, d.tire, true, runway, frame));
  SimTK::Force::Custom(forces, new LiftEqualsWeight(sprung, d.sprung_kg * d.g));
  system.realizeTopology();

  SimTK::State s = system.getDefaultState();
  sprung.setOneQ(s, 0, d.initialSprungHeight());
  sprung.setOneU(s, 0, -kSinkRate_mps);
  strut.setOneQ(s, 0, d.s0);
  strut.setOneU(s, 0, 0.0);
  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(accuracy);
  SimTK::TimeStepper ts(system, integ);
  ts.initialize(s);
  Peaks peaks;
  const int samples = static_cast<int>(std::round(kDuration_s / sample_s));
  for (int n = 1; n <= samples; ++n) {
    ts.stepTo(n * sample_s);
    const SimTK::State& x = integ.getState();
    const double y_u = sprung.getOneQ(x, 0) - kStrutLength_m + strut.getOneQ(x, 0);
    peaks.update(d, strut.getOneQ(x, 0), strut.getOneU(x, 0), y_u, sprung.getOneU(x, 0) + strut.getOneU(x, 0));
  }
  return peaks;
}

TEST(GearDrop, PeakStrokeAndStrutForceMatchAHandIntegrationOfTheTwoDofEquations) {
  const DropSetup d = mainLegDrop();
  // RK4 at 10 us: its error, ~h^4 times the fastest mode (the unsprung mass on the tire and the strut
  // damping, ~150-400 1/s) to the fourth power, is far below 1e-6 of the peaks; halving h confirms it.
  const Peaks hand = integrateByHand(d, 1e-5);
  const Peaks hand_half = integrateByHand(d, 0.5e-5);
  EXPECT_NEAR(hand.stroke_m, hand_half.stroke_m, 1e-7);
  EXPECT_NEAR(hand.strut_force_N, hand_half.strut_force_N, 1e-6 * hand.strut_force_N);

  // Simbody at accuracy 1e-9, sampled every 0.1 ms. The peaks of both are maxima over samples: at a peak the
  // rate is zero, so a sample within dt of it misses by at most 1/2 |x_ddot| dt^2 (stroke: ~1/2 x 500 m/s^2
  // x (1e-4 s)^2 = 2.5e-6 m; strut force: ~1/2 x 5e8 N/s^2 x 1e-8 s^2 = 2.5 N). Tolerances: 1e-5 m on the
  // stroke and 1e-4 of the peak force (about 10 N).
  const Peaks mb = integrateWithSimbody(d, 1e-9, 1e-4);
  EXPECT_NEAR(mb.stroke_m, hand.stroke_m, 1e-5);
  EXPECT_NEAR(mb.strut_force_N, hand.strut_force_N, 1e-4 * hand.strut_force_N);
  EXPECT_NEAR(mb.tire_load_N, hand.tire_load_N, 1e-4 * hand.tire_load_N);

  // With lift equal to weight the leg absorbs the sink energy within its stroke (25.473): no bottoming.
  EXPECT_LT(hand.stroke_m, d.oleo.stroke_max_m);
}

}  // namespace
}  // namespace lgsim
