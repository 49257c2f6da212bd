#include "scenarios/run/robustness.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "controller/tuning/thread_pool.hpp"
#include "gear_dynamics/errors.hpp"
#include "scenarios/run/runner.hpp"

namespace lgsim {

namespace {

/// A count key that may be written as a number or as a boolean (a lock flag).
std::optional<int> optionalCount(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  const auto& v = j.at(key);
  if (v.is_boolean()) return v.get<bool>() ? 1 : 0;
  return static_cast<int>(v.get<double>());
}

std::optional<double> optionalNumber(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<double>();
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) {
    if (c == '"') q += "\"\"";
    else if (c == '\n' || c == '\r') q += ' ';
    else q += c;
  }
  return q + "\"";
}

std::string optionalText(const std::optional<double>& x) { return x ? sweepNumberText(*x) : std::string(); }
std::string optionalText(const std::optional<int>& x) { return x ? std::to_string(*x) : std::string(); }

nlohmann::json jsonNumber(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json toJson(const SweepQuantiles& q) {
  return {{"count", q.count}, {"p5", jsonNumber(q.p5)}, {"p50", jsonNumber(q.p50)}, {"p95", jsonNumber(q.p95)}};
}

nlohmann::json toJson(const SweepProbability& p) {
  return {{"events", p.events}, {"samples", p.samples}, {"p", jsonNumber(p.p)}, {"ci95_lo", jsonNumber(p.lo)},
          {"ci95_hi", jsonNumber(p.hi)}};
}

std::string protectionText(bool on) { return on ? "on" : "off"; }

}  // namespace

RobustnessOutcome robustnessOutcomeOf(const nlohmann::json& summary) {
  RobustnessOutcome o;
  o.ok = true;
  o.stopped = summary.at("stopped").get<bool>();
  o.braking_efficiency = optionalNumber(summary, "braking_efficiency");
  o.friction_efficiency = optionalNumber(summary, "friction_efficiency");
  o.stop_distance_m = optionalNumber(summary, "stop_distance_m");
  o.ideal_stop_distance_m = optionalNumber(summary, "ideal_stop_distance_m");
  o.peak_slip = summary.at("peak_slip").get<double>();
  o.deep_skids = summary.at("deep_skid_count").get<int>();
  o.deep_skids_avoidable = optionalCount(summary, "deep_skids_avoidable");
  o.wheel_locked = summary.at("wheel_locked").get<bool>();
  o.wheel_locks_avoidable = optionalCount(summary, "wheel_locks_avoidable");
  o.protection_activations = summary.value("protection_activations", 0L);
  o.protection_released_s = optionalNumber(summary, "protection_released_s");
  o.innovation_releases = optionalCount(summary, "innovation_releases");
  return o;
}

std::vector<RobustnessOutcome> evaluateRobustness(const std::vector<RobustnessCase>& cases,
                                                  const std::vector<SweepSample>& samples,
                                                  const RobustnessLoader& loader, int threads,
                                                  const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::size_t n = samples.size(), total = cases.size() * n;
  std::vector<RobustnessOutcome> out(total);
  const std::size_t want =
      threads <= 0 ? std::max(1u, std::thread::hardware_concurrency()) : static_cast<std::size_t>(threads);
  ThreadPool pool(std::max<std::size_t>(1, std::min(want, total)));
  std::mutex progress_mutex;
  std::size_t done = 0;
  // Task t is sample t / cases of case t % cases: the cases advance together, so a partial run's progress is even.
  pool.parallelFor(total, [&](std::size_t t) {
    const std::size_t c = t % cases.size(), i = t / cases.size();
    RobustnessOutcome& o = out[c * n + i];
    try {
      DiscardRows rows;  // the summary is all a case reports: no row and no sample kept
      o = robustnessOutcomeOf(runScenario(loader(c, samples[i]), rows).summary);
    } catch (const InputError& e) {
      o = RobustnessOutcome{};
      o.error = std::string("bad input: ") + e.what();
    } catch (const std::exception& e) {
      o = RobustnessOutcome{};
      o.error = std::string("run failed: ") + e.what();
    }
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(++done, total);
    }
  });
  return out;
}

RobustnessStatistics computeRobustnessStatistics(const std::vector<RobustnessOutcome>& outcomes) {
  RobustnessStatistics s;
  s.samples = outcomes.size();
  std::vector<double> efficiency, friction, peak;
  std::size_t ran = 0, skid = 0, skid_split = 0, skid_avoidable = 0, lock = 0, lock_split = 0, lock_avoidable = 0,
              fired = 0;
  for (const auto& o : outcomes) {
    if (!o.ok) {
      ++s.failed;
      continue;
    }
    ++ran;
    if (!o.stopped) ++s.not_stopped;
    efficiency.push_back(o.stopped ? o.braking_efficiency.value_or(0.0) : 0.0);
    if (o.friction_efficiency) friction.push_back(*o.friction_efficiency);
    peak.push_back(o.peak_slip);
    skid += o.deep_skids > 0;
    if (o.deep_skids_avoidable) {
      ++skid_split;
      skid_avoidable += *o.deep_skids_avoidable > 0;
    }
    lock += o.wheel_locked;
    if (o.wheel_locks_avoidable) {
      ++lock_split;
      lock_avoidable += *o.wheel_locks_avoidable > 0;
    }
    fired += o.protection_activations > 0;
  }
  s.braking_efficiency = sweepQuantiles(efficiency);
  s.friction_efficiency = sweepQuantiles(friction);
  s.peak_slip = sweepQuantiles(peak);
  s.deep_skid = sweepProbability(skid, ran);
  s.deep_skid_avoidable = sweepProbability(skid_avoidable, skid_split);
  s.wheel_lock = sweepProbability(lock, ran);
  s.wheel_lock_avoidable = sweepProbability(lock_avoidable, lock_split);
  s.protection_fired = sweepProbability(fired, ran);
  s.not_stopped_probability = sweepProbability(s.not_stopped, ran);
  return s;
}

std::string robustnessCsv(const std::vector<RobustnessCase>& cases, const std::vector<SweepSample>& samples,
                          const std::vector<RobustnessOutcome>& outcomes, const std::vector<std::string>& commands) {
  const std::size_t n = samples.size();
  if (outcomes.size() != cases.size() * n || commands.size() != outcomes.size())
    throw std::invalid_argument("robustnessCsv: one outcome and one command per case and sample");
  std::string s = "controller,protection,index";
  for (const auto& c : robustnessColumns()) s += "," + c;
  s += ",stopped,braking_efficiency,stop_distance_m,ideal_stop_distance_m,friction_efficiency,peak_slip,deep_skid_count,deep_skids_avoidable,wheel_locked,"
       "wheel_locks_avoidable,protection_activations,protection_released_s,innovation_releases,error,command\n";
  for (std::size_t c = 0; c < cases.size(); ++c) {
    for (std::size_t i = 0; i < n; ++i) {
      const RobustnessOutcome& o = outcomes[c * n + i];
      s += csvField(cases[c].controller) + "," + protectionText(cases[c].protection) + "," +
           std::to_string(samples[i].index);
      // Field by field: g++ 12 falsely flags `"," + std::string&&` with -Wrestrict (GCC PR 105329).
      for (const auto& v : samples[i].values) {
        s += ',';
        s += csvField(v);
      }
      if (o.ok) {
        s += std::string(",") + (o.stopped ? "true" : "false") + "," + optionalText(o.braking_efficiency) + "," +
             optionalText(o.stop_distance_m) + "," + optionalText(o.ideal_stop_distance_m) + "," +
             optionalText(o.friction_efficiency) + "," + sweepNumberText(o.peak_slip) + "," +
             std::to_string(o.deep_skids) + "," + optionalText(o.deep_skids_avoidable) + "," +
             (o.wheel_locked ? "true" : "false") + "," + optionalText(o.wheel_locks_avoidable) + "," +
             std::to_string(o.protection_activations) + "," + optionalText(o.protection_released_s) + "," +
             optionalText(o.innovation_releases) + ",";
      } else {
        s += ",,,,,,,,,,,,,,";  // the 13 figures empty, then the error
        s += csvField(o.error);
      }
      s += ',';
      s += csvField(commands[c * n + i]);
      s += '\n';
    }
  }
  return s;
}

nlohmann::json robustnessJson(const std::vector<RobustnessCase>& cases, const std::vector<RobustnessStatistics>& stats,
                              const nlohmann::json& about) {
  nlohmann::json j = about;
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const RobustnessStatistics& s = stats.at(c);
    list.push_back({{"controller", cases[c].controller},
                    {"protection", protectionText(cases[c].protection)},
                    {"samples", s.samples},
                    {"failed_samples", s.failed},
                    {"not_stopped_samples", s.not_stopped},
                    {"braking_efficiency", toJson(s.braking_efficiency)},
                    {"friction_efficiency", toJson(s.friction_efficiency)},
                    {"peak_slip", toJson(s.peak_slip)},
                    {"probability_deep_skid", toJson(s.deep_skid)},
                    {"probability_deep_skid_avoidable", toJson(s.deep_skid_avoidable)},
                    {"probability_wheel_lock", toJson(s.wheel_lock)},
                    {"probability_wheel_lock_avoidable", toJson(s.wheel_lock_avoidable)},
                    {"probability_protection_fired", toJson(s.protection_fired)},
                    {"probability_not_stopped", toJson(s.not_stopped_probability)}});
  }
  j["cases"] = list;
  return j;
}

std::string robustnessMarkdown(const std::vector<RobustnessCase>& cases, const std::vector<RobustnessStatistics>& stats,
                               const std::string& title) {
  std::ostringstream t;
  const auto q = [&](double x) {
    std::ostringstream v;
    if (std::isfinite(x)) v << std::fixed << std::setprecision(3) << x;
    else v << "n/a";
    return v.str();
  };
  const auto p = [&](const SweepProbability& x) {
    std::ostringstream v;
    if (x.samples == 0) return std::string("n/a");
    v << std::fixed << std::setprecision(3) << x.p << " (" << x.events << "/" << x.samples << ")";
    return v.str();
  };
  t << title << "\n\n"
    << "| controller | protection | samples (failed) | P5 efficiency | P50 efficiency | P(not stopped) | P(deep skid) | "
       "P(avoidable deep skid) | P(lock) | P(avoidable lock) | P(protection fired) | P95 peak slip | "
       "P5 friction efficiency |\n"
    << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const RobustnessStatistics& s = stats.at(c);
    t << "| " << cases[c].controller << " | " << protectionText(cases[c].protection) << " | " << s.samples << " ("
      << s.failed << ") | " << q(s.braking_efficiency.p5) << " | " << q(s.braking_efficiency.p50) << " | "
      << p(s.not_stopped_probability) << " | " << p(s.deep_skid) << " | " << p(s.deep_skid_avoidable) << " | "
      << p(s.wheel_lock) << " | " << p(s.wheel_lock_avoidable) << " | " << p(s.protection_fired) << " | "
      << q(s.peak_slip.p95) << " | " << q(s.friction_efficiency.p5) << " |\n";
  }
  t << "\nEfficiency: S_ideal / S, a run that did not stop counted as 0. Probabilities: events/runs. "
       "Lock with protection off and protection firing with it on are spec 11's figures; avoidable events need "
       "the summary keys deep_skids_avoidable and wheel_locks_avoidable (n/a without them).\n";
  return t.str();
}

}  // namespace lgsim
