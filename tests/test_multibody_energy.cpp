// Energy balance of the multibody model (spec 5): a drop and roll with brakes off and no aero.
// Without dampers, kinetic plus potential energy is conserved up to the tire friction's work at the
// sliding contact (the only non-conservative element left, integrated by the tire element); with
// dampers on, energy plus every element's integrated dissipation is conserved.
#include <gtest/gtest.h>

#include "models/multibody/landing_system.hpp"
#include "scenarios/io/aircraft_file.hpp"

namespace lgsim {
namespace {

using mb::Leg;

void removeDamping(GearLegParams& g) {
  g.strut.orifice_compression_N_per_mps2 = g.strut.orifice_rebound_N_per_mps2 = g.strut.linear_damping_Nspm = 0.0;
  g.tire.damping_Nspm = 0.0;
  g.strut.end_stop_damping_Nspm = 0.0;
  g.wheel.bearing_damping_Nms = 0.0;
}

struct DropResult {
  double e0, e1, dissipated, energy_scale;
};

DropResult dropAndRoll(const AircraftParams& ac, double accuracy) {
  const Runway runway({RunwaySegment{0.0, "dry", PacejkaCoefficients{14.0326, 1.5344, 0.8}}}, false);
  mb::LandingSystem sys(ac, runway, ChuteSettings{}, {/*airframe_loads=*/false, /*tire_relaxation=*/true});
  SimTK::State s = sys.makeTrimmedState(20.0);
  // Drop from 0.15 m above the equilibrium height with a sink rate: the gear strokes and rebounds.
  sys.system().realize(s, SimTK::Stage::Position);
  const int kHeight = 2;
  s.updQ()[kHeight] += 0.15;
  s.updU()[kHeight] = -1.0;
  sys.system().realize(s, SimTK::Stage::Acceleration);
  DropResult r;
  r.e0 = sys.calcMechanicalEnergy(s);
  SimTK::RungeKuttaMersonIntegrator integ(sys.system());
  integ.setAccuracy(accuracy);
  SimTK::TimeStepper ts(sys.system(), integ);
  ts.initialize(s);
  ts.stepTo(1.0);
  const SimTK::State& sf = integ.getState();
  sys.system().realize(sf, SimTK::Stage::Acceleration);
  r.e1 = sys.calcMechanicalEnergy(sf);
  r.dissipated = sys.getDissipatedWork(sf);
  // Relative to the energy that moves: kinetic energy at 20 m/s plus the drop.
  r.energy_scale = 0.5 * ac.mass_kg * 20.0 * 20.0 + ac.weight_N() * 0.15;
  return r;
}

TEST(MultibodyEnergy, WithoutDampersEnergyIsConservedUpToTireSlipWork) {
  AircraftParams ac = referenceAircraft();
  removeDamping(ac.gear.main);
  removeDamping(ac.gear.nose);
  const DropResult r = dropAndRoll(ac, 1e-7);
  EXPECT_NEAR(r.e1 + r.dissipated, r.e0, 1e-4 * r.energy_scale);
  EXPECT_GE(r.dissipated, 0.0);
}

TEST(MultibodyEnergy, WithDampersEnergyPlusDissipationIsConserved) {
  const AircraftParams ac = referenceAircraft();
  const DropResult r = dropAndRoll(ac, 1e-7);
  EXPECT_GT(r.dissipated, 1e3);  // the dampers did work
  EXPECT_NEAR(r.e1 + r.dissipated, r.e0, 1e-4 * r.energy_scale);
}

}  // namespace
}  // namespace lgsim
