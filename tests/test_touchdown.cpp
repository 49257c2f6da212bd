// The multibody touchdown (spec 5, 10; the set-up of scenarios/touchdown_dry.yaml, built in code in
// tests/support/setups.hpp): a 3.05 m/s sink at 6 deg nose-up with the wing carrying the weight (14 CFR 25.473,
// initial.lift_fraction = 1), the wheels not turning, the anti-skid's touchdown protection holding the brakes
// until spin-up, then the oracle brakes on dry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>

#include "gear_dynamics/errors.hpp"
#include "models/ground_loads.hpp"
#include "models/run_scaffold.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/scenario.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

struct Touchdown {
  Scenario sc = test::touchdown(test::uniformRunway("dry"), "touchdown_dry");  // the oracle after spin-up
  RunResult r = runScenarioKeepingSamples(sc);

  [[nodiscard]] std::size_t column(const std::string& name) const {
    const auto& cols = r.record.extra_columns;
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  }
  /// First controller sample with the main tire loaded [s].
  [[nodiscard]] double mainContactTime() const {
    for (const ControlSample& c : r.record.control)
      if (c.Fz_main_N > 0.0) return c.t_s;
    return -1.0;
  }
  [[nodiscard]] double noseContactTime() const {
    for (const ControlSample& c : r.record.control)
      if (c.Fz_nose_N > 0.0) return c.t_s;
    return -1.0;
  }
};

const Touchdown& touchdown() {
  static const Touchdown t;  // one run shared by the tests below
  return t;
}

TEST(Touchdown, MainWheelsSpinUpInTheTimeTheirFrictionTorqueAllows) {
  const Touchdown& td = touchdown();
  const AircraftParams& ac = td.sc.setup.aircraft;
  const double t_contact = td.mainContactTime();
  ASSERT_GE(t_contact, 0.0);
  // Free rolling: the same criterion that arms the brakes, omega R >= 0.9 v, i.e. slip <= 0.1.
  double t_spun = -1.0, load_sum = 0.0, v_spun = 0.0;
  int n = 0;
  for (const ControlSample& c : td.r.record.control) {
    if (c.t_s < t_contact) continue;
    if (c.slip <= 1.0 - td.sc.brakes.anti_skid.spin_up_fraction) {
      t_spun = c.t_s;
      v_spun = c.v_mps;
      break;
    }
    load_sum += c.Fz_main_N;
    ++n;
  }
  ASSERT_GT(t_spun, t_contact);
  const double spin_up_s = t_spun - t_contact;
  const double mean_load_N = load_sum / n;  // per wheel, over the spin-up
  // J omega_dot = mu Fz R - Bw omega with mu <= D and R <= R0: omega R reaches 0.9 v no sooner than
  // 0.9 J v / (D R0^2 Fz). The tire needs a relaxation length to build its force and mu falls beyond
  // the peak slip (0.596 locked on dry), so the spin-up takes longer, but of the same order: within 3x.
  const double J = ac.gear.main.wheel.spin_inertia_kgm2, R0 = ac.gear.main.tire.free_radius_m, D = 0.8;
  const double bound_s = 0.9 * J * v_spun / (D * R0 * R0 * mean_load_N);
  EXPECT_GE(spin_up_s, bound_s);
  EXPECT_LE(spin_up_s, 3.0 * bound_s);
  // The brakes arm at the end of the spin-up, by the anti-skid's own test omega r >= 0.9 v with the nominal
  // radius r = 0.35 m (the tire's loaded radius under the touchdown load is a little smaller, so arming
  // may come a sample or two before the kinematic slip reaches 0.1).
  EXPECT_GE(td.r.record.t_brake_s, t_contact + 0.8 * spin_up_s);
  EXPECT_LE(td.r.record.t_brake_s, t_spun + 1e-3);
  std::cout << "touchdown: main contact at " << t_contact << " s, spin-up " << spin_up_s << " s (bound " << bound_s
            << " s, mean load " << mean_load_N << " N per wheel), brakes armed at " << td.r.record.t_brake_s
            << " s, spin-up drag peak " << td.r.record.extra_summary.at("spin_up_drag_peak_N").get<double>()
            << " N (lumped)\n";
}

TEST(Touchdown, BrakesStayOffUntilSpinUpAndCauseNoDeepSkid) {
  const Touchdown& td = touchdown();
  EXPECT_GT(td.r.record.t_brake_s, td.mainContactTime());
  for (const OutputRow& row : td.r.record.rows) {
    if (row.t_s >= td.r.record.t_brake_s) break;
    EXPECT_EQ(row.brake_pressure_Pa, 0.0) << "t = " << row.t_s;
    EXPECT_EQ(row.command_pressure_Pa, 0.0) << "t = " << row.t_s;
  }
  EXPECT_EQ(td.r.metrics.deep_skid_count, 0);
  EXPECT_FALSE(td.r.metrics.wheel_locked);
  EXPECT_TRUE(td.r.metrics.stopped);
}

TEST(Touchdown, NoStrutBottomsOutAtTheLimitSinkRate) {
  const Touchdown& td = touchdown();
  const AircraftParams& ac = td.sc.setup.aircraft;
  const auto& peaks = td.r.record.extra_summary.at("strut_stroke_peak_m");
  EXPECT_LT(peaks.at("main").get<double>(), ac.gear.main.strut.stroke_max_m);
  EXPECT_LT(peaks.at("nose").get<double>(), ac.gear.nose.strut.stroke_max_m);
  std::cout << "peak strokes: main " << peaks.at("main").get<double>() << " m, nose " << peaks.at("nose").get<double>()
            << " m; peak main load " << td.r.metrics.main_load_peak_N << " N per wheel\n";
}

// After derotation the nose carries the braking load transfer of Eqs. 2-3 (spec 3). The multibody
// fuselage brakes nose down (about 2.3 deg) and rides at hc' ~ 1.64 m, which moves the contacts hc' theta
// forward relative to the CG (test_multibody_vs_reduced.cpp explains the same shift): Eqs. 2-3 are taken
// with that measured geometry, a + hc' theta, b - hc' theta, hc', at each output row's speed and main-tire
// friction, and averaged over 4 s from 1.5 s after the nose touches (the pitch-heave modes ring at
// 0.6-1.5 Hz, so 4 s spans several of their periods).
TEST(Touchdown, NoseLoadAfterDerotationIsTheBrakingLoadTransferOfEqs2And3) {
  const Touchdown& td = touchdown();
  const double t_nose = td.noseContactTime();
  ASSERT_GE(t_nose, 0.0);
  const double t0 = t_nose + 1.5, t1 = t0 + 4.0;
  const std::size_t i_pitch = td.column("pitch_deg"), i_height = td.column("cg_height_m");
  double pitch_sum = 0.0, height_sum = 0.0;
  int n = 0;
  for (const OutputRow& row : td.r.record.rows) {
    if (row.t_s < t0 || row.t_s >= t1) continue;
    pitch_sum += row.extra[i_pitch];
    height_sum += row.extra[i_height];
    ++n;
  }
  ASSERT_GT(n, 300);
  const double theta = -pitch_sum / n * std::numbers::pi / 180.0;  // nose down positive [rad]
  const double hc = height_sum / n;
  EXPECT_GT(theta, 0.0);
  AircraftParams attitude = td.sc.setup.aircraft;
  attitude.geometry.main_gear_aft_m += hc * theta;
  attitude.geometry.nose_gear_ahead_m -= hc * theta;
  attitude.geometry.cg_height_m = hc;
  double model_sum = 0.0, eqs_sum = 0.0, eqs_nominal_sum = 0.0;
  for (const OutputRow& row : td.r.record.rows) {
    if (row.t_s < t0 || row.t_s >= t1) continue;
    const AirframeForces f = airframeForces(td.sc.setup.aircraft, row.v_mps, td.sc.setup.chute.outAt(row.t_s));
    model_sum += row.Fz_nose_N;
    eqs_sum += quasiStaticGearLoads(attitude, f, row.mu).nose_N;
    eqs_nominal_sum += quasiStaticGearLoads(td.sc.setup.aircraft, f, row.mu).nose_N;
  }
  EXPECT_NEAR(model_sum / eqs_sum, 1.0, 0.05);
  std::cout << "nose load " << t0 << "-" << t1 << " s: model / Eqs. 2-3 at the braking attitude " << model_sum / eqs_sum
            << ", at the nominal geometry " << model_sum / eqs_nominal_sum << " (theta " << theta << " rad, hc' " << hc
            << " m)\n";
  // The nose-down attitude moves load onto the nose: the nominal geometry's nose load is the smaller.
  EXPECT_LT(eqs_nominal_sum, eqs_sum);
  // The braking load transfer itself: well above the static nose load W a / (a + b) less the lift share.
  const AircraftParams& ac = td.sc.setup.aircraft;
  EXPECT_GT(model_sum / n, 1.5 * ac.weight_N() * ac.staticNoseShare());
}

// With no sink rate the lift holds the aircraft just off the runway and the chute, out from t = 0 on its line 0.4 m
// above the CG, pitches it up: past the tip-back angle atan(a / hc) = 20.56 deg (the conventional angle) the aircraft is close to sitting back and
// the tail would strike, which the model does not represent. The run fails there (2.46 s), on either coupling; before
// the check it climbed and looped (over 40 s: pitch 123 deg, the CG 24 km up) and reported a stop distance, exit 0.
// Without the chute the same float settles onto the runway and stops, its pitch below the angle.
/// The number that follows `token` in `text` (NaN when the token is not there).
double numberAfter(const std::string& text, const std::string& token) {
  const std::size_t at = text.find(token);
  return at == std::string::npos ? std::nan("") : std::stod(text.substr(at + token.size()));
}

TEST(Touchdown, PitchingPastTheTipBackAngleIsARunFailure) {
  for (const char* coupling : {"multirate", "monolithic"}) {
    Scenario sc = test::touchdown(test::uniformRunway("dry"), "floating");
    const GeometryParams& g = sc.setup.aircraft.geometry;
    const double tip_back_deg = std::atan(g.main_gear_aft_m / g.cg_height_m) * 180.0 / std::numbers::pi;
    sc.setup.initial.sink_rate_mps = 0.0;
    sc.setup.multibody.coupling = coupling;
    try {
      (void)runScenario(sc);
      ADD_FAILURE() << coupling << ": no error";
    } catch (const SimulationError& e) {
      // The message's pitch is past the angle, and the angle it names is atan(a / hc) of the geometry.
      const std::string m = e.what();
      EXPECT_GT(numberAfter(m, "pitch "), tip_back_deg) << coupling << ": " << m;
      EXPECT_NEAR(numberAfter(m, "atan(a / hc) = "), tip_back_deg, 1e-3) << coupling << ": " << m;
    }
    sc.setup.chute.enabled = false;
    const RunResult r = runScenario(sc);
    EXPECT_TRUE(r.metrics.stopped) << coupling;
    EXPECT_LT(r.record.extra_summary.at("pitch_peak_deg").get<double>(), tip_back_deg) << coupling;
  }
}

// Touchdown lift above the weight with no sink rate (lift_fraction 1.5, no chute) carries the aircraft away: it climbs
// 100 m, pitches nose down under its thrust (the model has no aerodynamic pitching moment) and dives onto the runway
// nose first at 41 m/s after 14.7 s, where the run used to fail on "braked-wheel slip 1.14 outside [-1, 1.1]", a
// message that said nothing of the cause. It now fails once the CG is 10 m above its start (2.08 s), saying it lifted
// off and naming the lift fraction and the sink rate, on both planar couplings and on the 3D model. With a sink rate
// the same lift lands and stops.
TEST(Touchdown, LiftAboveTheWeightWithoutSinkRateIsALiftOffFailure) {
  for (const char* model : {"multibody", "multibody3d"}) {
    for (const char* coupling : {"multirate", "monolithic"}) {
      if (std::string(model) == "multibody3d" && std::string(coupling) == "multirate") continue;  // monolithic only
      const std::string what = std::string(model) + " " + coupling;
      Scenario sc = test::touchdown(test::uniformRunway("dry"), "lifted");
      sc.model = model;
      sc.setup.multibody.coupling = coupling;
      sc.setup.chute.enabled = false;
      sc.setup.initial.lift_fraction = 1.5;
      sc.setup.initial.sink_rate_mps = 0.0;
      try {
        (void)runScenario(sc);
        ADD_FAILURE() << what << ": no error";
      } catch (const SimulationError& e) {
        const std::string m = e.what();
        // Lift 1.5 W from rest: the CG rises at about (1.5 - 1) g, so 10 m takes sqrt(2 * 10 / (0.5 g)) = 2.02 s
        // (the lift falls a little as the aircraft slows: measured 2.08 s).
        const double rise_s = std::sqrt(2.0 * kLiftOffRise_m / (0.5 * 9.81));
        EXPECT_NEAR(numberAfter(m, "lifted off instead of landing: at t = "), rise_s, 0.1 * rise_s) << what << ": " << m;
        EXPECT_NE(m.find("it never touched the runway"), std::string::npos) << what << ": " << m;
        EXPECT_NE(m.find("initial.lift_fraction = 1.5"), std::string::npos) << what << ": " << m;
        EXPECT_NE(m.find("initial.sink_rate_mps = 0 m/s"), std::string::npos) << what << ": " << m;
        EXPECT_EQ(m.find("slip"), std::string::npos) << what << ": " << m;
      }
      sc.setup.initial.sink_rate_mps = 1.0;
      const RunResult r = runScenario(sc);
      EXPECT_TRUE(r.metrics.stopped) << what;
    }
  }
}

// docs/model.md 5.4: with lift above the weight only the sink rate brings the wheels down, "1.5 lands from 1 m/s, not
// from 0.5 m/s". With the lift constant, the net lift (f_L - 1) W stops a sink rate v in v^2 / (2 (f_L - 1) g): from
// the 5 cm clearance the wheels reach the runway only when that exceeds 5 cm, f_L < 1 + v^2 / (2 g 0.05 m) = 1.25 at
// 0.5 m/s. So lift 1.5 stops the sink 2.5 cm short of the runway and lifts off without touching it: from rest
// 0.5 / (0.5 g) = 0.10 s in, the CG is 10 m + 2.5 cm below the lift-off rise, sqrt(2 (10.025 m) / (0.5 g)) = 2.02 s
// further (the lift falls a little as the aircraft slows), while lift 1.1 reaches the runway with the sink rate not
// yet spent (it stops 12.7 cm down) and lands without the lift-off failure.
TEST(Touchdown, LiftAboveTheWeightLiftsOffFromTheSinkRateItStopsShortOfTheRunway) {
  constexpr double g = 9.81, sink_mps = 0.5, clearance_m = 0.05;
  for (const char* model : {"multibody", "multibody3d"}) {
    for (const char* coupling : {"multirate", "monolithic"}) {
      if (std::string(model) == "multibody3d" && std::string(coupling) == "multirate") continue;  // monolithic only
      const std::string what = std::string(model) + " " + coupling;
      Scenario sc = test::touchdown(test::uniformRunway("dry"), "half_metre_sink");
      sc.model = model;
      sc.setup.multibody.coupling = coupling;
      sc.setup.chute.enabled = false;
      sc.setup.initial.sink_rate_mps = sink_mps;
      ASSERT_EQ(sc.setup.initial.height_m, clearance_m) << what;

      sc.setup.initial.lift_fraction = 1.5;
      const double net_g = (1.5 - 1.0) * g;
      ASSERT_LT(sink_mps * sink_mps / (2.0 * net_g), clearance_m);  // stops short of the runway
      try {
        (void)runScenario(sc);
        ADD_FAILURE() << what << ": lift 1.5 landed from " << sink_mps << " m/s";
      } catch (const SimulationError& e) {
        const std::string m = e.what();
        const double sink_stop_s = sink_mps / net_g;
        const double rise_s = std::sqrt(2.0 * (kLiftOffRise_m + sink_mps * sink_mps / (2.0 * net_g)) / net_g);
        EXPECT_NEAR(numberAfter(m, "lifted off instead of landing: at t = "), sink_stop_s + rise_s,
                    0.1 * (sink_stop_s + rise_s)) << what << ": " << m;
        EXPECT_NE(m.find("it never touched the runway"), std::string::npos) << what << ": " << m;
        EXPECT_NE(m.find("initial.sink_rate_mps = 0.5 m/s"), std::string::npos) << what << ": " << m;
      }

      sc.setup.initial.lift_fraction = 1.1;
      ASSERT_GT(sink_mps * sink_mps / (2.0 * (1.1 - 1.0) * g), clearance_m);  // reaches the runway
      try {
        const RunResult r = runScenario(sc);
        EXPECT_TRUE(r.metrics.stopped) << what;
      } catch (const SimulationError& e) {
        ADD_FAILURE() << what << ": lift 1.1 from " << sink_mps << " m/s failed: " << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace lgsim
