// The multibody model's starting state (spec 10): static equilibrium and the trim at speed.
#include <gtest/gtest.h>

#include "gear_dynamics/oleo_strut.hpp"
#include "models/ground_loads.hpp"
#include "models/multibody/landing_system.hpp"
#include "scenarios/io/aircraft_file.hpp"

namespace lgsim {
namespace {

using mb::Leg;

struct Fixture {
  AircraftParams ac = referenceAircraft();
  Runway runway{{RunwaySegment{0.0, "dry", PacejkaCoefficients{14.0326, 1.5344, 0.8}}}, false};
  ChuteSettings chute;
};

TEST(MultibodyEquilibrium, AtRestTiresCarryTheWeightWithTheStaticNoseShare) {
  Fixture f;
  // At rest and without the residual thrust (airframe loads off): gravity and the gear alone.
  mb::LandingSystem sys(f.ac, f.runway, f.chute, {/*airframe_loads=*/false, /*tire_relaxation=*/true});
  SimTK::State s = sys.makeTrimmedState(0.0);
  sys.system().realize(s, SimTK::Stage::Acceleration);
  const mb::LegReadout main = sys.readLeg(s, Leg::Main), nose = sys.readLeg(s, Leg::Nose);
  const double W = f.ac.weight_N();
  const double total = main.tire.radial.load_N + nose.tire.radial.load_N;
  EXPECT_NEAR(total, W, 1e-3 * W);
  EXPECT_NEAR(nose.tire.radial.load_N / total, f.ac.staticNoseShare(), 0.005);
  // Each strut carries its tire's load less the unsprung weight below it, by the gas law alone.
  for (Leg leg : {Leg::Main, Leg::Nose}) {
    const mb::LegReadout r = sys.readLeg(s, leg);
    const double strut_load = r.tire.radial.load_N - sys.unsprungMass(leg) * f.ac.gravity_mps2;
    EXPECT_NEAR(r.stroke_m, oleoStaticStroke(sys.lumpedOleo(leg), strut_load), 1e-6);
  }
  const SimTK::Vector& udot = s.getUDot();
  for (int i = 0; i < udot.size(); ++i) EXPECT_NEAR(udot[i], 0.0, 1e-6) << "mobility " << i;
}

TEST(MultibodyEquilibrium, TrimAtLandingSpeedMatchesEqs2And3WithLiftAndChute) {
  Fixture f;
  mb::LandingSystem sys(f.ac, f.runway, f.chute);
  SimTK::State s = sys.makeTrimmedState(72.0);
  sys.system().realize(s, SimTK::Stage::Acceleration);
  const mb::LegReadout main = sys.readLeg(s, Leg::Main), nose = sys.readLeg(s, Leg::Nose);
  const GearLoads loads = quasiStaticGearLoads(f.ac, airframeForces(f.ac, 72.0, true), 0.0);
  // Eqs. 2-3 put every inertial force through the CG; the unsprung masses' decelerating forces act
  // below it, a small legitimate difference: 1 %.
  EXPECT_NEAR(main.tire.radial.load_N / f.ac.braked_wheels, loads.main_per_wheel_N, 0.01 * loads.main_per_wheel_N);
  EXPECT_NEAR(nose.tire.radial.load_N, loads.nose_N, 0.01 * loads.nose_N + 0.002 * f.ac.weight_N());
  // Spec 10: strokes about 0.146 m (main) and 0.096 m (nose).
  EXPECT_NEAR(main.stroke_m, 0.146, 0.005);
  EXPECT_NEAR(nose.stroke_m, 0.096, 0.005);
  // Heave, pitch and strokes at rest; wheels rolling free (no slip, no tire force).
  EXPECT_NEAR(s.getUDot()[0], 0.0, 1e-6);
  EXPECT_NEAR(s.getUDot()[2], 0.0, 1e-6);
  EXPECT_NEAR(main.tire.slip, 0.0, 1e-12);
  EXPECT_NEAR(main.tire.longitudinal_N, 0.0, 1e-9);
}

}  // namespace
}  // namespace lgsim
