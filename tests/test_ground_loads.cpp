// Quasi-static gear loads (Eqs. 2-3, spec 3) against the closed form.
#include <gtest/gtest.h>

#include "models/aircraft.hpp"
#include "models/ground_loads.hpp"
#include "scenarios/io/aircraft_file.hpp"

namespace lgsim {
namespace {

class GroundLoads : public ::testing::Test {
 protected:
  AircraftParams ac = referenceAircraft();
};

TEST_F(GroundLoads, ReferenceAircraftFileHasSpecSection1Values) {
  EXPECT_DOUBLE_EQ(ac.mass_kg, 15000.0);
  EXPECT_EQ(ac.braked_wheels, 2);
  EXPECT_DOUBLE_EQ(ac.geometry.main_gear_aft_m, 0.6);
  EXPECT_DOUBLE_EQ(ac.geometry.nose_gear_ahead_m, 3.9);
  EXPECT_DOUBLE_EQ(ac.brake.pressure_max_Pa, 10e6);
  EXPECT_DOUBLE_EQ(ac.gear.main.strut.gas_volume_m3, 3.0e-3);
  EXPECT_DOUBLE_EQ(ac.gear.nose.wheel.bearing_damping_Nms, 0.2);
}

TEST_F(GroundLoads, StaticNoseShareIsAOverAPlusB) {
  const AirframeForces none = airframeForces(ac, 0.0, false);
  EXPECT_DOUBLE_EQ(none.lift_N, 0.0);
  // At rest with no braking, thrust still acts; take it out to see the pure static split.
  AircraftParams still = ac;
  still.thrust.at_rest_N = 0.0;
  const GearLoads l = quasiStaticGearLoads(still, airframeForces(still, 0.0, false), 0.0);
  EXPECT_NEAR(l.nose_N / still.weight_N(), 0.6 / 4.5, 1e-12);  // 13.3 %
  EXPECT_NEAR(l.main_per_wheel_N, still.weight_N() * 3.9 / 4.5 / 2, 1e-9);  // about 63.8 kN
  EXPECT_NEAR(l.main_per_wheel_N, 63.8e3, 0.05e3);
}

TEST_F(GroundLoads, LoadsAtSpeedMatchEqs2And3) {
  for (double v : {10.0, 40.0, 72.0}) {
    for (double mu : {0.0, 0.2, 0.8}) {
      const double q = 0.5 * 1.225 * v * v;
      const double Fy = q * 0.25 * 33, Fs = q * 0.55 * 16, T0 = 4000 - 25 * v;
      const double n_fzm = ((15000 * 9.81 - Fy) * 3.9 + Fs * 0.4 - T0 * 0.1) / (0.6 + 3.9 + mu * 1.6);
      const GearLoads l = quasiStaticGearLoads(ac, airframeForces(ac, v, true), mu);
      EXPECT_NEAR(l.main_per_wheel_N, n_fzm / 2, 1e-6) << "v " << v << " mu " << mu;
      EXPECT_NEAR(l.nose_N, 15000 * 9.81 - Fy - n_fzm, 1e-6);
      // Vertical balance: gear loads plus lift carry the weight.
      EXPECT_NEAR(2 * l.main_per_wheel_N + l.nose_N + Fy, ac.weight_N(), 1e-6);
    }
  }
}

TEST_F(GroundLoads, BrakingTransfersLoadToTheNose) {
  const AirframeForces f = airframeForces(ac, 50.0, true);
  EXPECT_GT(quasiStaticGearLoads(ac, f, 0.8).nose_N, quasiStaticGearLoads(ac, f, 0.0).nose_N);
}

TEST_F(GroundLoads, PitchMomentAboutTheCgBalances) {
  // Eq. 3: moments about the CG of the gear loads, the friction at the ground (hc below), chute (hs above)
  // and thrust (ht above) sum to zero.
  const double mu = 0.6, v = 55.0;
  const AirframeForces f = airframeForces(ac, v, true);
  const GearLoads l = quasiStaticGearLoads(ac, f, mu);
  // Upward loads: the nose gear ahead pitches the nose up, the mains aft pitch it down. Forces along the
  // runway: friction backwards hc below the CG pitches nose down, the chute's pull hs above pitches nose up,
  // thrust forwards ht above pitches nose down.
  const double nose_up = l.nose_N * ac.geometry.nose_gear_ahead_m + f.chute_N * ac.geometry.chute_line_above_cg_m;
  const double nose_down =
      ac.braked_wheels * l.main_per_wheel_N * (ac.geometry.main_gear_aft_m + mu * ac.geometry.cg_height_m) +
      f.thrust_N * ac.geometry.thrust_line_above_cg_m;
  EXPECT_NEAR(nose_down, nose_up, 1e-6 * nose_up);
}

}  // namespace
}  // namespace lgsim
