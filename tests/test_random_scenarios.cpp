// Randomised scenarios (issue 13 item 4): hundreds of valid scenario files drawn across the documented ranges
// (aircraft data, valve, runway layouts, every controller type, sensors, tire law, initial speed, both models)
// with a fixed seed, loaded by loadScenarioFile so that every drawn value is checked like user input, and run.
// Each must either complete with finite outputs whose physical invariants hold, or end with InputError /
// SimulationError carrying a message: never a crash, a hang, another exception type or a silent NaN.
// The outcome classes are counted and printed (the messages grouped) so that a report can state them.
// Known class (issue 13): on the reduced model with reduced_model.tire_relaxation: true, controllers can drive
// the wheel into a low-speed oscillation in which the friction changes sign; the run then ends with the
// SimulationError of checkRunInvariants (nose-gear load < 0, or slip below kSlipFloor), as it must.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gear_dynamics/errors.hpp"
#include "scenarios/io/scenario_file.hpp"
#include "scenarios/run/invariants.hpp"
#include "scenarios/run/runner.hpp"
#include "support/files.hpp"

namespace lgsim {
namespace {

using test::TempDir;

constexpr int kReducedScenarios = 450;
constexpr int kMultibodyScenarios = 150;
constexpr double kRunWallLimit_s = 20.0;     // a single run slower than this fails the test
constexpr double kWatchdogLimit_s = 120.0;   // a run this slow counts as a hang: print it and abort the program

/// Draws from fixed ranges with one seeded generator: the same seed gives the same scenarios everywhere.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[static_cast<std::size_t>(integer(0, static_cast<int>(v.size()) - 1))];
  }

 private:
  std::mt19937_64 rng_;
};

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// The reference aircraft file with `key: value` replaced on the first line at or after `after` that holds `key:`.
void setKey(std::string& text, const std::string& key, double value, const std::string& after = "") {
  std::size_t from = after.empty() ? 0 : text.find(after);
  if (from == std::string::npos) throw std::logic_error("no section " + after);
  const std::size_t at = text.find(key + ":", from);
  if (at == std::string::npos) throw std::logic_error("no key " + key);
  const std::size_t v0 = at + key.size() + 1;
  std::size_t v1 = text.find_first_of("#\n", v0);
  text.replace(v0, v1 - v0, " " + num(value) + " ");
}

struct Drawn {
  std::string aircraft;  // aircraft file text
  std::string scenario;  // scenario file text (its aircraft key filled in when written)
  std::string model;
  std::string aircraft_changes;  // the drawn aircraft values, for a reproducer
};

Drawn drawScenario(Draw& d, const std::string& model, int index) {
  Drawn out;
  out.model = model;
  std::string ac = test::readText(test::referenceAircraftFile());
  const double mass = d.uniform(10000.0, 20000.0), a = d.uniform(0.4, 1.0), b = d.uniform(3.0, 5.0),
               hc = d.uniform(1.2, 2.0), jw_scale = d.uniform(0.5, 2.0);
  setKey(ac, "mass_kg", mass);
  setKey(ac, "main_gear_aft_m", a);
  setKey(ac, "nose_gear_ahead_m", b);
  setKey(ac, "cg_height_m", hc);
  setKey(ac, "spin_inertia_kgm2", 3.6 * jw_scale, "main:");
  setKey(ac, "spin_inertia_kgm2", 0.5 * jw_scale, "nose:");
  out.aircraft = ac;
  out.aircraft_changes = "models/aircraft/fighter_chute.yaml with mass_kg " + num(mass) + ", main_gear_aft_m " +
                         num(a) + ", nose_gear_ahead_m " + num(b) + ", cg_height_m " + num(hc) +
                         ", spin_inertia_kgm2 (main, nose) x " + num(jw_scale) + "\n";

  std::ostringstream s;
  s << "name: random_" << index << "\n";
  s << "aircraft: AIRCRAFT\n";
  s << "model: " << model << "\n";
  const double v0 = d.uniform(30.0, 80.0);
  const bool touchdown = model == "multibody" && d.chance(0.2);
  s << "initial: {speed_mps: " << num(v0) << (touchdown ? ", start: touchdown" : "") << "}\n";

  // Runway: 1-4 segments by distance, each a named condition or custom Pacejka coefficients.
  s << "runway:\n  segments:\n";
  const int n = d.integer(1, 4);
  double from = 0.0;
  for (int i = 0; i < n; ++i) {
    s << "    - {from_m: " << num(from) << ", ";
    if (d.chance(0.3)) {
      s << "condition: custom, B: " << num(d.uniform(5.0, 15.0)) << ", C: " << num(d.uniform(1.3, 2.3))
        << ", D: " << num(d.uniform(0.1, 1.0)) << "}\n";
    } else {
      s << "condition: " << d.pick<std::string>({"dry", "wet", "ice"}) << "}\n";
    }
    from += d.uniform(model == "multibody" ? 5.0 : 50.0, model == "multibody" ? 60.0 : 500.0);
  }

  s << "brakes: {pilot_pressure_MPa: " << num(d.uniform(4.0, 10.0)) << ", valve_delay_s: "
    << num(d.uniform(0.0, 0.010)) << ", valve_lag_s: " << num(d.uniform(0.005, 0.040))
    << ", valve_rate_limit_MPa_per_s: " << num(d.uniform(100.0, 800.0)) << "}\n";

  // Every controller type, the shared keys drawn too.
  const std::string type = d.pick(controllerTypes());
  s << "controller: {type: " << type << ", sample_time_s: " << num(d.pick<double>({0.0005, 0.001, 0.002}))
    << ", slip_ref: " << num(d.uniform(0.06, 0.16));
  if (type == "constant_pressure") s << ", pressure_MPa: " << num(d.uniform(0.0, 10.0));
  if ((type == "adrc" || type == "ladrc") && d.chance(0.5)) s << ", b0_mode: constant";
  s << "}\n";

  if (d.chance(0.5)) {
    s << "sensors: {ideal: true}\n";
  } else {
    s << "sensors: {ideal: false, ground_speed: " << (d.chance(0.5) ? "nose_wheel" : "truth")
      << ", wheel_speed_quantum_radps: " << num(d.chance(0.5) ? d.uniform(0.0, 0.5) : 0.0)
      << ", wheel_speed_noise_radps: " << num(d.chance(0.5) ? d.uniform(0.0, 2.0) : 0.0)
      << ", ground_speed_noise_mps: " << num(d.chance(0.5) ? d.uniform(0.0, 0.5) : 0.0)
      << ", latency_s: " << num(d.chance(0.5) ? d.uniform(0.0, 0.005) : 0.0) << ", seed: " << d.integer(0, 100000)
      << "}\n";
  }
  if (d.chance(0.2)) s << "chute: {enabled: false}\n";
  if (model == "reduced") {
    s << "reduced_model: {tire_relaxation: " << (d.chance(0.5) ? "true" : "false") << "}\n";
  } else {
    s << "end: {time_max_s: " << num(d.uniform(0.5, 2.0)) << "}\n";
    if (d.chance(0.15))
      s << "multibody: {coupling: monolithic, tire_relaxation: " << (d.chance(0.5) ? "true" : "false") << "}\n";
  }
  s << "output: {sample_time_s: 0.01}\n";
  out.scenario = s.str();
  return out;
}

struct Outcomes {
  int ok = 0, ok_stopped = 0;
  std::map<std::string, int> input_errors, simulation_errors;
  double slowest_s = 0.0;
  std::string slowest;
};

/// Groups messages by their text with the numbers and the scenario's file name blanked out.
std::string messageClass(const std::string& what) {
  static const std::regex file(R"([^ ':]*(random|aircraft)_[0-9]+\.yaml(:[0-9]+)?)");
  static const std::regex number(R"([-+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?)");
  std::string m = std::regex_replace(what, file, "FILE");
  m = std::regex_replace(m, number, "#");
  return m;
}

// The watchdog: what runs now and since when, so that a hang prints its reproducer instead of blocking ctest.
std::mutex g_current_mutex;
std::string g_current;
std::atomic<double> g_started_s{-1.0};
std::atomic<bool> g_done{false};

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool allFinite(const nlohmann::json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const auto& e : j)
      if (!allFinite(e)) return false;
  return true;
}

/// Checks the invariants the test asserts itself on a completed run (on top of checkRunInvariants).
void checkCompleted(const Scenario& sc, const RunResult& r, const std::string& repro) {
  const bool reduced = sc.model == "reduced";
  for (const ControlSample& c : r.record.control) {
    ASSERT_TRUE(std::isfinite(c.v_mps) && std::isfinite(c.slip) && std::isfinite(c.x_m)) << repro;
    ASSERT_GE(c.slip, kSlipFloor) << "t = " << c.t_s << "\n" << repro;
    ASSERT_LE(c.slip, kSlipCeiling) << "t = " << c.t_s << "\n" << repro;
    if (reduced) {
      ASSERT_GE(c.Fz_main_N, 0.0) << "t = " << c.t_s << "\n" << repro;
      ASSERT_GE(c.Fz_nose_N, 0.0) << "t = " << c.t_s << "\n" << repro;
    }
  }
  ASSERT_FALSE(r.record.rows.empty()) << repro;
  for (const OutputRow& row : r.record.rows) {
    for (double v : {row.t_s, row.x_m, row.v_mps, row.wheel_omega_radps, row.slip, row.mu, row.Fz_main_N,
                     row.Fz_nose_N, row.brake_pressure_Pa, row.brake_torque_Nm, row.command_pressure_Pa})
      ASSERT_TRUE(std::isfinite(v)) << "t = " << row.t_s << "\n" << repro;
    for (double v : row.extra) ASSERT_TRUE(std::isfinite(v)) << "t = " << row.t_s << "\n" << repro;
    if (reduced) {
      ASSERT_GE(row.Fz_main_N, 0.0) << "t = " << row.t_s << "\n" << repro;
      ASSERT_GE(row.Fz_nose_N, 0.0) << "t = " << row.t_s << "\n" << repro;
    }
  }
  const RunMetrics& m = r.metrics;
  for (double v : {m.stop_time_s, m.stop_distance_m, m.speed_at_end_mps, m.peak_slip, m.slip_min, m.itae, m.iae,
                   m.ideal_stop_distance_m, m.main_load_peak_N, m.nose_load_peak_N})
    ASSERT_TRUE(std::isfinite(v)) << repro;
  ASSERT_EQ(m.stopped, m.braking_efficiency.has_value()) << repro;
  if (reduced && m.braking_efficiency) {
    ASSERT_LE(*m.braking_efficiency, 1.0 + kEfficiencyTolerance) << repro;
    ASSERT_GE(m.stop_distance_m, m.ideal_stop_distance_m * (1.0 - 1e-3)) << repro;
  }
  // The summary is what the user reads: no NaN may hide in it (nlohmann would write it as null).
  ASSERT_TRUE(allFinite(r.summary)) << r.summary.dump() << "\n" << repro;
}

TEST(RandomScenarios, EveryDrawnScenarioRunsOrFailsWithAMessage) {
  TempDir dir("random");
  Draw d(0x5eed2026ULL);
  std::vector<std::string> models;
  for (int i = 0; i < kReducedScenarios; ++i) models.emplace_back("reduced");
  for (int i = 0; i < kMultibodyScenarios; ++i) models.emplace_back("multibody");
  ASSERT_GE(models.size(), 500u);

  std::thread watchdog([] {
    while (!g_done.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      const double t0 = g_started_s.load();
      if (t0 > 0.0 && nowSeconds() - t0 > kWatchdogLimit_s) {
        std::lock_guard<std::mutex> lock(g_current_mutex);
        std::cerr << "HANG: a run has taken more than " << kWatchdogLimit_s << " s:\n" << g_current << std::endl;
        std::_Exit(3);
      }
    }
  });

  Outcomes o;
  const double all0 = nowSeconds();
  for (std::size_t i = 0; i < models.size(); ++i) {
    const Drawn drawn = drawScenario(d, models[i], static_cast<int>(i));
    const std::string ac_path = dir.write("aircraft_" + std::to_string(i) + ".yaml", drawn.aircraft);
    std::string text = drawn.scenario;
    text.replace(text.find("AIRCRAFT"), 8, ac_path);
    const std::string file = dir.write("random_" + std::to_string(i) + ".yaml", text);
    text = "scenario " + std::to_string(i) + ", aircraft: " + drawn.aircraft_changes + text;
    {
      std::lock_guard<std::mutex> lock(g_current_mutex);
      g_current = text;
    }
    const double t0 = nowSeconds();
    g_started_s.store(t0);
    try {
      const Scenario sc = loadScenarioFile(file);
      const RunResult r = runScenarioKeepingSamples(sc);
      checkCompleted(sc, r, text);
      ++o.ok;
      if (r.metrics.stopped) ++o.ok_stopped;
    } catch (const InputError& e) {
      EXPECT_STRNE(e.what(), "") << text;
      ++o.input_errors[messageClass(e.what())];
    } catch (const SimulationError& e) {
      EXPECT_STRNE(e.what(), "") << text;
      ++o.simulation_errors[messageClass(e.what())];
      if (std::getenv("LGSIM_RANDOM_DUMP") != nullptr) std::cerr << "SIMERR " << e.what() << "\n" << text << "\n";
    } catch (const std::exception& e) {
      ADD_FAILURE() << "an exception other than InputError / SimulationError: " << e.what() << "\n" << text;
    }
    const double dt = nowSeconds() - t0;
    g_started_s.store(-1.0);
    if (dt > o.slowest_s) {
      o.slowest_s = dt;
      o.slowest = text;
    }
    EXPECT_LE(dt, kRunWallLimit_s) << "a single run took " << dt << " s:\n" << text;
    if (HasFatalFailure()) break;
  }
  g_done.store(true);
  watchdog.join();

  int n_input = 0, n_sim = 0;
  for (const auto& [m, k] : o.input_errors) n_input += k;
  for (const auto& [m, k] : o.simulation_errors) n_sim += k;
  std::cout << "random scenarios: " << models.size() << " (" << kReducedScenarios << " reduced, "
            << kMultibodyScenarios << " multibody) in " << nowSeconds() - all0 << " s\n"
            << "  ok: " << o.ok << " (" << o.ok_stopped << " stopped)\n"
            << "  input error: " << n_input << "\n";
  for (const auto& [m, k] : o.input_errors) std::cout << "    " << k << " x " << m << "\n";
  std::cout << "  simulation error: " << n_sim << "\n";
  for (const auto& [m, k] : o.simulation_errors) std::cout << "    " << k << " x " << m << "\n";
  std::cout << "  slowest run: " << o.slowest_s << " s\n" << o.slowest << std::endl;
  EXPECT_EQ(o.ok + n_input + n_sim, static_cast<int>(models.size()));
  // Valid draws: most of them must run (a generator that only made rejected files would test nothing).
  EXPECT_GE(o.ok, static_cast<int>(models.size()) / 2);
}

}  // namespace
}  // namespace lgsim
