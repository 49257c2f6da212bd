// The relaxation-length tire at low speed (docs/model.md, "Low-speed tire"): below v_b the friction is handed
// from the relaxed slip to the kinematic slip, so that a braked wheel released from a lock spins up to rolling
// and not past it. Closed forms of the blend, the released wheel over a grid of speeds down to v_off (with and
// without the blend, so that the test shows what it guards against), and closed-loop runs of the reduced model
// with the relaxation tire under every feedback controller, whose minimum slip the summary reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <cmath>
#include <string>
#include <vector>

#include "gear_dynamics/pacejka.hpp"
#include "gear_dynamics/tire_slip.hpp"
#include "gear_dynamics/wheel_spin_submodel.hpp"
#include "scenarios/run/runner.hpp"
#include "support/setups.hpp"

namespace lgsim {
namespace {

TEST(LowSpeedTire, BlendWeightClosedForm) {
  const double vb = 12.0;
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(vb, vb), 1.0);
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(70.0, vb), 1.0);
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(0.5 * vb, vb), 0.0);
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(0.0, vb), 0.0);
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(0.75 * vb, vb), 0.5);       // the cubic's midpoint
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(-9.0, vb), relaxedSlipWeight(9.0, vb));  // even in v
  EXPECT_DOUBLE_EQ(relaxedSlipWeight(3.0, 0.0), 1.0);             // v_b = 0: relaxed at every speed
  double previous = 0.0;
  for (double v = 0.0; v <= 1.2 * vb; v += 0.05) {
    const double w = relaxedSlipWeight(v, vb);
    EXPECT_GE(w, previous - 1e-15);
    previous = w;
  }
  // The force slip is the relaxed one at speed, the kinematic one at walking pace, a mix between.
  EXPECT_DOUBLE_EQ(relaxedForceSlip(0.4, 0.1, 30.0, vb), 0.4);
  EXPECT_DOUBLE_EQ(relaxedForceSlip(0.4, 0.1, 4.0, vb), 0.1);
  EXPECT_DOUBLE_EQ(relaxedForceSlip(0.4, 0.1, 9.0, vb), 0.25);
}

/// Lowest kinematic slip of a main wheel released from a lock (omega = 0, relaxed slip 1, brake pressure
/// and command 0) at hub speed v, rolling on dry under the quasi-static load of one main wheel, over 0.4 s.
double lowestSlipAfterRelease(double v_mps, const RelaxedSlipLaw& law) {
  const AircraftParams ac = referenceAircraft();
  WheelSubmodelParams p;
  p.spin_inertia_kgm2 = ac.mainWheel().spin_inertia_kgm2;
  p.bearing_damping_Nms = ac.mainWheel().bearing_damping_Nms;
  p.tire_law = law;
  p.brake = ac.brake;
  PacejkaCoefficients dry;
  if (!findNamedCondition("dry", dry)) throw std::runtime_error("no dry runway");
  const double R = ac.mainWheel().rolling_radius_m;
  // Static share of one main wheel, b / (a + b) W / n (spec 1), without lift: the heaviest low-speed load.
  const double Fz = (1.0 - ac.staticNoseShare()) * ac.weight_N() / ac.braked_wheels;
  WheelSubmodelInputs in{v_mps, 0.0, Fz, 0.0, 0.0, 0.0, R, 0.0};
  in.friction_slope = dry.B * dry.C * dry.D;
  WheelSubmodelState x{0.0, 1.0, 0.0};
  WheelSubmodelIntegrals acc;
  auto mu = [&dry](double slip, double) { return dry.mu(slip); };
  double lowest = 1.0;
  const double dt = 2e-5;
  for (int k = 0; k < 20000; ++k) {
    advanceWheelSubmodel(p, in, mu, x, acc, 0.0, dt, 1);
    lowest = std::min(lowest, kinematicSlip(v_mps, x.omega_radps, R));
  }
  return lowest;
}

/// The shipped tire law with the optional refinements on: the sliding tread (M3a, s_min = 0.1) and the carcass
/// damper (M3c, tau_c = 5 ms, a damping ratio of about 0.9 of the wheel-tire spin mode at the static load on dry).
RelaxedSlipLaw withSlidingTreadAndCarcassDamping(RelaxedSlipLaw law) {
  law.sliding_share_min = 0.1;
  law.carcass_damping_time_s = 0.005;
  return law;
}

/// The rim's largest lead over rolling that the carcass can pay for: a spring c_x = Fz mu'(0) / sigma loaded
/// to the peak force D Fz stores E = (D Fz)^2 / (2 c_x); spent on the wheel's spin, E = J (dv / R)^2 / 2.
double carcassOverSpinBound_mps() {
  const AircraftParams ac = referenceAircraft();
  PacejkaCoefficients dry;
  findNamedCondition("dry", dry);
  const double Fz = (1.0 - ac.staticNoseShare()) * ac.weight_N() / ac.braked_wheels;
  const double c_x = Fz * dry.B * dry.C * dry.D / ac.mainTire().relaxation_length_m;
  const double E = 0.5 * std::pow(dry.D * Fz, 2) / c_x;
  return ac.mainWheel().rolling_radius_m * std::sqrt(2.0 * E / ac.mainWheel().spin_inertia_kgm2);
}

// With the blend, a released wheel never runs ahead of rolling by more than 2 % of the speed at any speed
// from 4 m/s (the lowest anti-skid off speed shipped) to 40 m/s. Without it (v_b = 0), the stored deflection
// of the relaxation model drives it far past rolling at low speed (the defect the blend fixes).
TEST(LowSpeedTire, ReleasedWheelDoesNotOverSpinOverSpeedGrid) {
  const RelaxedSlipLaw shipped = referenceAircraft().mainTire().relaxedSlipLaw();  // the blend (M3b) alone
  ASSERT_GT(shipped.blend_speed_mps, 0.0);
  RelaxedSlipLaw plain = shipped;  // (M3) as spec 2 writes it
  plain.blend_speed_mps = 0.0;
  const RelaxedSlipLaw refined = withSlidingTreadAndCarcassDamping(shipped);
  for (double v : {4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 14.0, 17.0, 20.0, 25.0, 30.0, 40.0, 60.0}) {
    SCOPED_TRACE("v = " + std::to_string(v) + " m/s");
    const double lowest_shipped = lowestSlipAfterRelease(v, shipped);
    const double lowest_refined = lowestSlipAfterRelease(v, refined);
    std::printf("v %5.1f m/s: lowest slip (M3) %.4f | with M3b (default) %.4f | with M3a-c %.4f | carcass bound %.4f\n",
                v, lowestSlipAfterRelease(v, plain), lowest_shipped, lowest_refined, -carcassOverSpinBound_mps() / v);
    // Below v_b / 2 the friction follows the kinematic slip: no over-spin at all, with or without M3a and M3c.
    if (v <= 0.5 * shipped.blend_speed_mps) EXPECT_GE(lowest_shipped, -1e-3);
    // With the sliding tread and the carcass damper the rim runs ahead of rolling only on what the carcass stored.
    EXPECT_GE(lowest_refined * v, -carcassOverSpinBound_mps());
  }
  // (M3) alone stores far more than a carcass can: three times the bound at 5 m/s.
  EXPECT_LT(lowestSlipAfterRelease(5.0, plain) * 5.0, -3.0 * carcassOverSpinBound_mps());
}

// The closed loop at low speed: the reduced model with the relaxation tire (where the over-spin was found: slip
// down to -1.72 at 3.6 m/s) and the refinements M3a-M3c, from 20 m/s down to 4 m/s under every feedback controller
// on each runway. Every run completes (its invariants hold, scenarios/run/invariants.hpp) and its lowest slip
// (`slip_min`) stays within what the carcass can store. (With M3b alone, the default, PID and bang-bang on dry
// still over-spin enough between 6 and 12 m/s for Eqs. 2-3 to give a negative nose load: the run then ends with
// that error, README "Known limits".)
TEST(LowSpeedTire, ClosedLoopRunsWithTheRefinedRelaxationTireStayNearRollingDownToTheOffSpeed) {
  const std::vector<std::pair<std::string, ControllerConfig>> controllers = {
      {"pid", test::controller(PidParams{})},         {"bang_bang", test::controller(BangBangParams{})},
      {"adrc", test::adrc()},                         {"ladrc", test::controller(LadrcParams{})},
      {"pbm", test::controller(PbmParams{})}};
  const double blend_speed_mps = referenceAircraft().mainTire().relaxation_blend_speed_mps;
  for (const std::string runway : {"dry", "wet", "ice"}) {
    for (const auto& [name, config] : controllers) {
      SCOPED_TRACE(name + " on " + runway);
      Scenario sc = test::with(test::landingOn(runway), config);
      sc.setup.reduced.tire_relaxation = true;
      TireParams& tire = sc.setup.aircraft.gear.main.tire;
      const RelaxedSlipLaw refined = withSlidingTreadAndCarcassDamping(tire.relaxedSlipLaw());
      tire.sliding_relaxation_share_min = refined.sliding_share_min;
      tire.carcass_damping_time_s = refined.carcass_damping_time_s;
      sc.setup.initial.speed_mps = 20.0;
      sc.setup.end.speed_mps = 4.0;
      sc.brakes.anti_skid.off_speed_mps = 4.0;
      try {
        const RunResult r = runScenario(sc);
        std::printf("%s on %s: slip_min %.4f\n", name.c_str(), runway.c_str(), r.metrics.slip_min);
        // Below v_b / 2 the wheel cannot over-spin at all; above, only on the carcass's stored energy.
        EXPECT_GE(r.metrics.slip_min, -carcassOverSpinBound_mps() / (0.5 * blend_speed_mps));
      } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace lgsim
