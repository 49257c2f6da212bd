// The 3D multibody model (spec 12): its static equilibrium against the planar model's, symmetry, the planar model
// reproduced by a symmetric run, and the yaw that asymmetric braking makes. Short simulated times: the whole
// suite runs in seconds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "controller/brake_system.hpp"
#include "models/landing_model.hpp"
#include "models/multibody/landing_system.hpp"
#include "models/multibody3d/landing_system_3d.hpp"
#include "scenarios/io/aircraft_file.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/runner.hpp"
#include "scenarios/run/validation_3d.hpp"
#include "tests/support/files.hpp"
#include "tests/support/setups.hpp"

namespace lgsim {
namespace {

using mb3d::Wheel;

/// A two-channel port of two independent one-channel brake systems (the same controller on each wheel): enough
/// to brake the 3D model in these tests whatever the channelled brake system of the controller layer does.
class TwoChannelPort final : public BrakePort {
 public:
  explicit TwoChannelPort(const BrakeSystemSpec& left, const BrakeSystemSpec& right)
      : left_(assembleBrakeSystem(left)), right_(assembleBrakeSystem(right)) {}
  explicit TwoChannelPort(const BrakeSystemSpec& both) : TwoChannelPort(both, both) {}
  [[nodiscard]] double samplePeriod() const override { return left_.samplePeriod(); }
  void reset(const PlantTruth& t, double p, bool rolling) override { left_.reset(t, p, rolling); }
  [[nodiscard]] double sample(const PlantTruth& t, double p) override { return left_.sample(t, p); }
  [[nodiscard]] bool isBraking(double v) const override { return left_.isBraking(v); }
  [[nodiscard]] bool isArmed() const override { return left_.isArmed(); }
  [[nodiscard]] int channelCount() const override { return 2; }
  void resetChannels(const std::vector<PlantTruth>& t, double p, bool rolling) override {
    left_.reset(t.at(0), p, rolling);
    right_.reset(t.at(1), p, rolling);
  }
  [[nodiscard]] std::vector<double> sampleChannels(const std::vector<PlantTruth>& t, double p) override {
    return {left_.sample(t.at(0), p), right_.sample(t.at(1), p)};
  }

 private:
  AntiSkidBrakeSystem left_, right_;
};

/// The standard landing (oracle) on `runway` with the 3D model.
Scenario landing3d(Runway runway) { return test::landing(std::move(runway), "multibody3d", "test3d"); }

/// The column `name` of the record's rows (its extra columns).
std::vector<double> column(const RunRecord& rec, const std::string& name) {
  const auto it = std::find(rec.extra_columns.begin(), rec.extra_columns.end(), name);
  EXPECT_NE(it, rec.extra_columns.end()) << name;
  const std::size_t k = std::size_t(it - rec.extra_columns.begin());
  std::vector<double> v;
  for (const OutputRow& r : rec.rows) v.push_back(r.extra.at(k));
  return v;
}

double maxAbs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(Multibody3d, StaticAndTrimmedLoadsAreThePlanarModelsWithEachMainWheelHalfTheLumpedLeg) {
  const AircraftParams ac = referenceAircraft();
  const Runway runway = test::uniformRunway("dry");
  const ChuteSettings chute;
  for (double speed : {0.0, 72.0}) {
    // At rest without the airframe loads (gravity and the gear alone), and the trim at the landing speed.
    const bool loads = speed > 0.0;
    mb::LandingSystem planar(ac, runway, chute, {loads, true});
    mb3d::LandingSystem3dOptions o;
    o.airframe_loads = loads;
    mb3d::LandingSystem3d sys(ac, runway, chute, o);
    SimTK::State sp = planar.makeTrimmedState(speed), s3 = sys.makeTrimmedState(speed);
    planar.system().realize(sp, SimTK::Stage::Acceleration);
    sys.system().realize(s3, SimTK::Stage::Acceleration);
    const mb::LegReadout pm = planar.readLeg(sp, mb::Leg::Main), pn = planar.readLeg(sp, mb::Leg::Nose);
    const double half = pm.tire.radial.load_N / ac.braked_wheels;
    for (Wheel w : mb3d::kMainWheels) {
      const mb3d::LegReadout3d r = sys.readLeg(s3, w);
      EXPECT_NEAR(r.tire.radial.load_N, half, 1e-6 * half) << "speed " << speed;
      EXPECT_NEAR(r.stroke_m, pm.stroke_m, 1e-8);
    }
    const mb3d::LegReadout3d nose = sys.readLeg(s3, Wheel::Nose);
    EXPECT_NEAR(nose.tire.radial.load_N, pn.tire.radial.load_N, 1e-6 * pn.tire.radial.load_N);
    EXPECT_NEAR(nose.stroke_m, pn.stroke_m, 1e-8);
    EXPECT_NEAR(sys.getPitch(s3), planar.getPitch(sp), 1e-9);
    EXPECT_NEAR(sys.getRoll(s3), 0.0, 1e-12);
    // The whole state at rest in the trimmed coordinates (the CG decelerates only under the airframe loads).
    const SimTK::Vector& udot = s3.getUDot();
    for (int i : {0, 1, 2, 5}) EXPECT_NEAR(udot[i], 0.0, 1e-6) << "fuselage mobility " << i;
    for (Wheel w : mb3d::kWheels) EXPECT_NEAR(sys.strut(w).getOneUDot(s3, 0), 0.0, 1e-6);
  }
}

TEST(Multibody3d, EnergyPlusDissipationMinusAirframeWorkIsConservedUnderUnequalBraking) {
  // Braked at 6 MPa left and 3 MPa right from the trim at 40 m/s, 1 s: the aircraft yaws and rolls, the tires slide
  // longitudinally and sideways. Mechanical energy plus every element's integrated dissipation (struts, tires:
  // radial damping and the friction's sliding power, brakes and bearings) minus the airframe loads' work stays at
  // its initial value: the elements' powers account for every force they apply.
  const AircraftParams ac = referenceAircraft();
  const Runway runway = test::uniformRunway("dry");
  mb3d::LandingSystem3d sys(ac, runway, ChuteSettings{});
  SimTK::State s = sys.makeTrimmedState(40.0);
  sys.setRunwayOrigin(s);
  sys.brake(Wheel::Left).setValveCommand(s, 6e6);
  sys.brake(Wheel::Right).setValveCommand(s, 3e6);
  sys.system().realize(s, SimTK::Stage::Acceleration);
  const double e0 = sys.calcMechanicalEnergy(s);
  SimTK::RungeKuttaMersonIntegrator integ(sys.system());
  integ.setAccuracy(1e-6);
  SimTK::TimeStepper ts(sys.system(), integ);
  ts.initialize(s);
  ts.stepTo(1.0);
  const SimTK::State& sf = integ.getState();
  sys.system().realize(sf, SimTK::Stage::Acceleration);
  const double dissipated = sys.getDissipatedWork(sf), external = sys.getExternalWork(sf);
  const double balance = sys.calcMechanicalEnergy(sf) + dissipated - external - e0;
  EXPECT_GT(std::abs(sys.getHeading(sf)), 0.01);  // it did yaw
  EXPECT_GT(dissipated, 1e6);
  // Measured: 4e-3 J of 1.7 MJ (integrator accuracy 1e-6).
  EXPECT_LT(std::abs(balance), 1e-6 * dissipated) << "balance " << balance << " J of " << dissipated << " J dissipated";
}

TEST(Multibody3d, RefusesAPortWithoutTwoChannels) {
  Scenario sc = landing3d(test::uniformRunway("dry"));
  sc.setup.end.time_max_s = 0.01;
  AntiSkidBrakeSystem one = assembleBrakeSystem(sc.brakes);
  EXPECT_THROW((void)makeLandingModel("multibody3d")->run(sc.setup, one), InputError);
}

TEST(Multibody3d, ASymmetricRunStaysSymmetric) {
  Scenario sc = landing3d(test::uniformRunway("dry"));
  sc.setup.end.time_max_s = 1.0;
  TwoChannelPort port(sc.brakes);
  const RunRecord rec = makeLandingModel("multibody3d")->run(sc.setup, port);
  ASSERT_GT(rec.rows.size(), 90u);
  // The braking is real (the oracle holds the peak) and the two sides see the same to round-off.
  EXPECT_GT(maxAbs(column(rec, "Fx_left_N")), 3e4);
  EXPECT_LT(maxAbs(column(rec, "lateral_m")), 1e-9);
  EXPECT_LT(maxAbs(column(rec, "heading_deg")), 1e-8);
  EXPECT_LT(maxAbs(column(rec, "roll_deg")), 1e-8);
  const std::vector<double> l = column(rec, "Fz_left_N"), r = column(rec, "Fz_right_N");
  for (std::size_t i = 0; i < l.size(); ++i) EXPECT_NEAR(l[i], r[i], 1e-6 * l[i]);
  EXPECT_LT(maxAbs(column(rec, "Fy_left_N")), 1e-3);
}

TEST(Multibody3d, UnequalPressuresOnAUniformRunwayYawTowardTheSideBrakedHarder) {
  for (bool left_harder : {true, false}) {
    Scenario sc = landing3d(test::uniformRunway("dry"));
    sc.setup.end.time_max_s = 1.5;
    BrakeSystemSpec hard = test::with(sc, test::constantPressure(6.0)).brakes;
    BrakeSystemSpec soft = test::with(sc, test::constantPressure(3.0)).brakes;
    TwoChannelPort port(left_harder ? hard : soft, left_harder ? soft : hard);
    const RunRecord rec = makeLandingModel("multibody3d")->run(sc.setup, port);
    const double heading_end = column(rec, "heading_deg").back();
    // Heading > 0 is nose left: the harder-braked left wheel drags the left side back.
    if (left_harder) EXPECT_GT(heading_end, 0.05);
    else EXPECT_LT(heading_end, -0.05);
  }
}

/// Dry on the left of the centreline, ice on the right (scenarios/split_mu.yaml's runway).
Runway splitMu() {
  RunwaySegment left = test::segment(0.0, "dry"), right = test::segment(0.0, "ice");
  left.side = RunwaySide::Left;
  right.side = RunwaySide::Right;
  return Runway({left, right}, false);
}

TEST(Multibody3d, EqualPressuresOnASplitMuRunwayYawTowardTheHighFrictionSide) {
  Scenario sc = test::with(landing3d(splitMu()), test::constantPressure(5.0));
  sc.setup.end.time_max_s = 1.5;
  ChannelledBrakeSystem port = assembleChannelledBrakeSystem(sc.brakes, 2);
  const RunRecord rec = makeLandingModel("multibody3d")->run(sc.setup, port);
  // The same pressure on both: the dry (left) wheel makes more drag than the icy one, the nose turns left (> 0).
  const std::vector<double> pl = column(rec, "brake_pressure_left_Pa"), pr = column(rec, "brake_pressure_right_Pa");
  for (std::size_t i = 0; i < pl.size(); ++i) EXPECT_DOUBLE_EQ(pl[i], pr[i]);
  EXPECT_LT(column(rec, "Fx_left_N").back(), 1.5 * column(rec, "Fx_right_N").back());  // both < 0: left drags more
  EXPECT_GT(column(rec, "heading_deg").back(), 0.1);
  EXPECT_GT(column(rec, "yaw_rate_degps").back(), 0.0);
}

TEST(Multibody3d, LowSelectOnSplitMuStaysWithinTwoMetresOfTheCentrelineWithTheCasteringNose) {
  // The whole roll, 72 to 7 m/s (about 24 s simulated, 2 s of wall time): both wheels get the icy wheel's command.
  Scenario sc = landing3d(splitMu());
  sc.brakes.channels.mode = ChannelMode::LowSelect;
  sc.setup.output_sample_time_s = 0.05;
  ChannelledBrakeSystem port = assembleChannelledBrakeSystem(sc.brakes, 2);
  const RunRecord rec = makeLandingModel("multibody3d")->run(sc.setup, port);
  ASSERT_EQ(rec.end_reason, EndReason::EndSpeed);
  EXPECT_LT(maxAbs(column(rec, "lateral_m")), 2.0);
  EXPECT_GT(rec.x_end_m, 900.0);  // braked at the ice's friction on both sides: far longer than on dry (437 m)
}

TEST(Multibody3d, ATouchdownReproducesThePlanarModelsAndStaysSymmetric) {
  // touchdown_dry's first 0.6 s (both models' default couplings: the planar multirate, the 3D monolithic): the mains
  // touch and spin up, the main struts reach their peak stroke, the brakes arm and the nose comes down. On a symmetric
  // runway the 3D model's two main legs are the planar model's lumped one split in two: the spin-up drag (both wheels)
  // and the peak strokes within the spec's 1 % for loads, and nothing to the side but round-off.
  const std::string file = std::string(LGSIM_SOURCE_DIR) + "/scenarios/touchdown_dry.yaml";
  const std::vector<std::string> shorter = {"end.time_max_s=0.6", "output.sample_time_s=0.005"};
  std::vector<std::string> planar_set = shorter, three_d_set = shorter;
  planar_set.push_back("model=multibody");
  three_d_set.push_back("model=multibody3d");
  const Scenario planar = loadScenarioFile(file, planar_set), three_d = loadScenarioFile(file, three_d_set);
  EXPECT_TRUE(isSymmetricScenario(planar));  // validate's 3D check takes the touchdown scenarios
  const RunResult p = runScenario(planar), t = runScenario(three_d);
  const nlohmann::json& ps = p.record.extra_summary;
  const nlohmann::json& ts = t.record.extra_summary;
  const double drag_planar = ps.at("spin_up_drag_peak_N").get<double>();
  const double drag_3d = ts.at("spin_up_drag_peak_N").get<double>();
  EXPECT_GT(drag_planar, 1e5);  // a real spin-up (178 kN for both wheels, README)
  EXPECT_NEAR(drag_3d, drag_planar, 0.01 * drag_planar);
  const double main_planar = ps.at("strut_stroke_peak_m").at("main").get<double>();
  EXPECT_GT(main_planar, 0.2);  // the main struts took the sink rate (0.234 m of 0.25)
  for (const char* side : {"left", "right"})
    EXPECT_NEAR(ts.at("strut_stroke_peak_m").at(side).get<double>(), main_planar, 0.01 * main_planar) << side;
  // Each main wheel's channel armed at spin-up (touchdown protection per channel) and braked before the end.
  EXPECT_GT(maxAbs(column(t.record, "brake_pressure_left_Pa")), 1e6);
  EXPECT_GT(maxAbs(column(t.record, "brake_pressure_right_Pa")), 1e6);
  // Symmetry to round-off, through the spin-up's impulse and the derotation.
  const nlohmann::json& strokes = ts.at("strut_stroke_peak_m");
  EXPECT_NEAR(strokes.at("left").get<double>(), strokes.at("right").get<double>(), 1e-12);
  EXPECT_LT(maxAbs(column(t.record, "lateral_m")), 1e-9);
  EXPECT_LT(maxAbs(column(t.record, "heading_deg")), 1e-8);
  EXPECT_LT(maxAbs(column(t.record, "roll_deg")), 1e-8);
}

// Nose up past the tip-back angle atan(a / hc) = 20.56 deg (the conventional angle) the aircraft is close to sitting back and the tail would strike;
// the model has no tail contact. touchdown_dry with no sink rate: the lift holds the aircraft just off the runway and
// the chute, out from t = 0 on a line 0.4 m above the CG, pitches it up. Before the check the run went on, climbing
// and looping (the CG 400 m up) until, at 90 deg of pitch, the Z-Y-X roll angle jumped by 180 deg and the run
// reported a roll-over with exit 0 (roll_peak_deg 2e-17). Now it fails with exit 1 at the angle (t = 2.46 s) and
// leaves no output; without the chute the same float settles onto the runway and stops, its pitch below the angle.
TEST(Multibody3d, PitchingPastTheTipBackAngleIsARunFailureNotARollOver) {
  test::TempDir dir("tip_back");
  const std::string floating = "run " + std::string(LGSIM_SOURCE_DIR) +
                               "/scenarios/touchdown_dry.yaml --set model=multibody3d --set initial.sink_rate_mps=0";
  const test::CliOutcome failed = test::runLgsim(floating + " --out " + (dir / "chute").string());
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_NE(failed.output.find("tip-back angle"), std::string::npos) << failed.output;
  EXPECT_NE(failed.output.find("chute.deploy_time_s"), std::string::npos) << failed.output;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))  // no result, no staging folder
    ADD_FAILURE() << "a failed run left " << e.path();

  const test::CliOutcome landed = test::runLgsim(floating + " --set chute.enabled=false --out " + (dir / "no_chute").string());
  ASSERT_EQ(landed.exit_code, 0) << landed.output;
  const nlohmann::json s = nlohmann::json::parse(test::readText(dir / "no_chute" / "summary.json"));
  EXPECT_TRUE(s.at("stopped").get<bool>());
  // Its pitch stays below the tip-back angle of the shipped aircraft's geometry.
  const GeometryParams g =
      loadScenarioFile(std::string(LGSIM_SOURCE_DIR) + "/scenarios/touchdown_dry.yaml").setup.aircraft.geometry;
  EXPECT_LT(s.at("pitch_peak_deg").get<double>(), std::atan(g.main_gear_aft_m / g.cg_height_m) * 180.0 / std::numbers::pi);
}

TEST(Multibody3d, EveryShippedSymmetricScenarioReproducesThePlanarModel) {
  // lgsim validate's 3D check with each file's own controller (the oracle or the ADRC; validate adds constant
  // pressure): stop distance within 0.5 %, mean loads within 1 % (spec 12). About 10 s of one core.
  for (const char* name : {"dry", "wet", "ice", "paper_mixed_runway", "paper_mixed_runway_time", "ice_to_dry"}) {
    const std::string file = std::string(LGSIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
    const Scenario planar = loadScenarioFile(file, {"model=multibody"});
    ASSERT_TRUE(isSymmetricScenario(planar)) << name;
    const Validation3dCase c = validate3dCase(planar.brakes.controller.type(), planar,
                                              loadScenarioFile(file, {"model=multibody3d"}));
    EXPECT_TRUE(c.error.empty()) << name << ": " << c.error;
    ASSERT_EQ(c.rows.size(), 4u) << name;
    for (const Validation3dRow& r : c.rows)
      EXPECT_TRUE(r.pass) << name << " " << r.comparison << ": " << r.planar << " vs " << r.three_d;
  }
}

}  // namespace
}  // namespace lgsim
