#include "scenarios/run/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <limits>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "controller/tuning/thread_pool.hpp"
#include "gear_dynamics/errors.hpp"
#include "scenarios/run/robustness_set.hpp"
#include "scenarios/run/runner.hpp"

namespace lgsim {

namespace {

bool finite(double x) { return std::isfinite(x); }

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

void SweepDistribution::validate() const {
  switch (kind) {
    case SweepDistributionKind::Uniform:
      if (!finite(a) || !finite(b) || a > b) throw std::invalid_argument("uniform(a,b) needs finite a <= b");
      break;
    case SweepDistributionKind::Normal:
      if (!finite(a) || !finite(b) || b < 0.0) throw std::invalid_argument("normal(mean,sd) needs a finite mean and sd >= 0");
      break;
    case SweepDistributionKind::LogUniform:
      if (!finite(a) || !finite(b) || !(a > 0.0) || a > b)
        throw std::invalid_argument("loguniform(a,b) needs finite 0 < a <= b");
      break;
    case SweepDistributionKind::Choice:
      if (values.empty()) throw std::invalid_argument("a list [v1,v2,...] needs at least one value");
      break;
  }
}

std::string SweepDistribution::text() const {
  switch (kind) {
    case SweepDistributionKind::Uniform: return "uniform(" + sweepNumberText(a) + "," + sweepNumberText(b) + ")";
    case SweepDistributionKind::Normal: return "normal(" + sweepNumberText(a) + "," + sweepNumberText(b) + ")";
    case SweepDistributionKind::LogUniform: return "loguniform(" + sweepNumberText(a) + "," + sweepNumberText(b) + ")";
    case SweepDistributionKind::Choice: {
      std::string s = "[";
      for (std::size_t k = 0; k < values.size(); ++k) s += (k ? "," : "") + values[k];
      return s + "]";
    }
  }
  return "";
}

SweepRandom::SweepRandom(std::uint64_t seed, std::uint64_t sample) {
  // Two rounds of splitmix64 decorrelate neighbouring seeds and sample indices.
  std::uint64_t s = seed;
  const std::uint64_t a = splitmix64(s);
  std::uint64_t t = a ^ (sample * 0xD1B54A32D192ED03ull + 0x8CB92BA72F3D8DD7ull);
  state_ = splitmix64(t);
}

std::uint64_t SweepRandom::bits() { return splitmix64(state_); }

double SweepRandom::next01() { return static_cast<double>(bits() >> 11) * 0x1.0p-53; }

double SweepRandom::uniform(double lo, double hi) { return std::clamp(lo + (hi - lo) * next01(), lo, hi); }

double SweepRandom::standardNormal() {
  const double u1 = 1.0 - next01();  // in (0, 1]
  const double u2 = next01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::size_t SweepRandom::index(std::size_t n) {
  return std::min(n - 1, static_cast<std::size_t>(next01() * static_cast<double>(n)));
}

std::string sweepNumberText(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

std::string drawSweepValue(const SweepDistribution& d, SweepRandom& random) {
  switch (d.kind) {
    case SweepDistributionKind::Uniform: return sweepNumberText(random.uniform(d.a, d.b));
    case SweepDistributionKind::Normal: return sweepNumberText(d.a + d.b * random.standardNormal());
    case SweepDistributionKind::LogUniform:
      return sweepNumberText(std::clamp(std::exp(random.uniform(std::log(d.a), std::log(d.b))), d.a, d.b));
    case SweepDistributionKind::Choice: return d.values[random.index(d.values.size())];
  }
  return "";
}

// --- the robustness set (spec 11; scenarios/run/robustness_set.hpp) ---

namespace {

/// Appends the robustness set's values and overrides to a sample (columns: robustnessColumns()).
void appendRobustness(SweepSample& s, SweepRandom& r) {
  const RobustnessDraw d = drawRobustness(r, s.index);
  for (auto& v : robustnessValues(d)) s.values.push_back(std::move(v));
  for (auto& o : robustnessOverrides(d)) s.overrides.push_back(std::move(o));
}

}  // namespace

const std::vector<std::string>& robustnessColumns() {
  static const std::vector<std::string> columns = {
      "valve_delay_s",  "valve_lag_s",   "valve_rate_limit_MPa_per_s", "torque_gain_scale", "sensor_latency_s",
      "sensor_seed",    "aircraft_mass_kg", "cg_height_offset_m",     "runway",            "D_scale_segment0",
      "D_scale_segment1", "D_scale_segment2", "initial_speed_mps"};
  return columns;
}

SweepPlan drawSweepPlan(const SweepSettings& settings) {
  if (settings.samples < 1) throw std::invalid_argument("a sweep needs at least one sample");
  if (settings.vary.empty() && !settings.robustness) throw std::invalid_argument("nothing to sweep: give --vary or --robustness");
  for (const auto& v : settings.vary) v.distribution.validate();
  SweepPlan plan;
  if (settings.robustness) plan.columns = robustnessColumns();
  for (const auto& v : settings.vary) plan.columns.push_back(v.key);
  plan.samples.resize(settings.samples);
  for (std::size_t i = 0; i < settings.samples; ++i) {
    SweepSample& s = plan.samples[i];
    s.index = i;
    SweepRandom random(settings.seed, i);
    if (settings.robustness) appendRobustness(s, random);
    for (const auto& v : settings.vary) {
      const std::string value = drawSweepValue(v.distribution, random);
      s.values.push_back(value);
      s.overrides.push_back(v.key + "=" + value);
    }
  }
  return plan;
}

// --- evaluation ---

nlohmann::json SweepOutcome::toJson() const {
  nlohmann::json j;
  j["ok"] = ok;
  j["error"] = error;
  j["stopped"] = stopped;
  j["stop_distance_m"] = stop_distance_m;
  j["braking_efficiency"] = braking_efficiency ? nlohmann::json(*braking_efficiency) : nlohmann::json(nullptr);
  j["slip_in_band_fraction"] = slip_in_band_fraction;
  j["peak_slip"] = peak_slip;
  j["deep_skid_count"] = deep_skid_count;
  j["wheel_locked"] = wheel_locked;
  j["nose_load_peak_N"] = nose_load_peak_N;
  j["main_load_peak_N"] = main_load_peak_N;
  j["protection_activations"] = protection_activations;
  return j;
}

SweepOutcome SweepOutcome::fromJson(const nlohmann::json& j) {
  SweepOutcome o = sweepOutcomeOf(j);
  o.ok = j.at("ok").get<bool>();
  o.error = j.at("error").get<std::string>();
  return o;
}

SweepOutcome sweepOutcomeOf(const nlohmann::json& summary) {
  SweepOutcome o;
  o.ok = true;
  o.stopped = summary.at("stopped").get<bool>();
  o.stop_distance_m = summary.at("stop_distance_m").get<double>();
  const auto& eff = summary.at("braking_efficiency");
  if (!eff.is_null()) o.braking_efficiency = eff.get<double>();
  o.slip_in_band_fraction = summary.at("slip_in_band_fraction").get<double>();
  o.peak_slip = summary.at("peak_slip").get<double>();
  o.deep_skid_count = summary.at("deep_skid_count").get<int>();
  o.wheel_locked = summary.at("wheel_locked").get<bool>();
  o.nose_load_peak_N = summary.at("nose_load_peak_N").get<double>();
  o.main_load_peak_N = summary.at("main_load_peak_N").get<double>();
  o.protection_activations = summary.value("protection_activations", 0L);
  return o;
}

SweepOutcome evaluateSweepSample(const SweepSample& sample, const SweepLoader& loader) {
  SweepOutcome o;
  try {
    const Scenario sc = loader(sample);
    DiscardRows rows;  // a sample's outcome is its summary
    o = sweepOutcomeOf(runScenario(sc, rows).summary);
  } catch (const InputError& e) {
    o = SweepOutcome{};
    o.error = std::string("bad input: ") + e.what();
  } catch (const std::exception& e) {
    o = SweepOutcome{};
    o.error = std::string("run failed: ") + e.what();
  }
  return o;
}

std::vector<SweepOutcome> evaluateSweep(const SweepPlan& plan, const std::vector<std::size_t>& indices,
                                        const SweepLoader& loader, int threads,
                                        const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<SweepOutcome> out(indices.size());
  std::size_t n_threads = threads <= 0 ? std::max(1u, std::thread::hardware_concurrency()) : static_cast<std::size_t>(threads);
  ThreadPool pool(std::max<std::size_t>(1, std::min(n_threads, indices.size())));
  std::mutex progress_mutex;
  std::size_t done = 0;
  pool.parallelFor(indices.size(), [&](std::size_t k) {
    out[k] = evaluateSweepSample(plan.samples.at(indices[k]), loader);
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(++done, indices.size());
    }
  });
  return out;
}

// --- statistics ---

SweepQuantiles sweepQuantiles(std::vector<double> v) {
  SweepQuantiles q;
  q.count = v.size();
  if (v.empty()) {
    q.p5 = q.p50 = q.p95 = std::numeric_limits<double>::quiet_NaN();
    return q;
  }
  std::sort(v.begin(), v.end());
  const auto at = [&](double p) {
    const double h = (static_cast<double>(v.size()) - 1.0) * p;
    const std::size_t lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  q.p5 = at(0.05);
  q.p50 = at(0.50);
  q.p95 = at(0.95);
  return q;
}

SweepProbability sweepProbability(std::size_t events, std::size_t samples) {
  SweepProbability p;
  p.events = events;
  p.samples = samples;
  if (samples == 0) {
    p.p = p.lo = p.hi = std::numeric_limits<double>::quiet_NaN();
    return p;
  }
  const double n = static_cast<double>(samples);
  const double phat = static_cast<double>(events) / n;
  const double z = 1.959963984540054;  // 97.5 % point of the standard normal
  const double denom = 1.0 + z * z / n;
  const double centre = (phat + z * z / (2.0 * n)) / denom;
  const double half = z * std::sqrt(phat * (1.0 - phat) / n + z * z / (4.0 * n * n)) / denom;
  p.p = phat;
  p.lo = std::max(0.0, centre - half);
  p.hi = std::min(1.0, centre + half);
  return p;
}

SweepStatistics computeSweepStatistics(const std::vector<SweepOutcome>& outcomes) {
  SweepStatistics s;
  s.samples = outcomes.size();
  std::vector<double> distance, efficiency, peak_slip, nose;
  std::size_t ran = 0, skid = 0, lock = 0, protection = 0;
  for (const auto& o : outcomes) {
    if (!o.ok) {
      ++s.failed;
      continue;
    }
    ++ran;
    if (o.stopped) {
      ++s.stopped;
      distance.push_back(o.stop_distance_m);
      if (o.braking_efficiency) efficiency.push_back(*o.braking_efficiency);
    }
    peak_slip.push_back(o.peak_slip);
    nose.push_back(o.nose_load_peak_N);
    skid += o.deep_skid_count > 0;
    lock += o.wheel_locked;
    protection += o.protection_activations > 0;
  }
  s.stop_distance_m = sweepQuantiles(distance);
  s.braking_efficiency = sweepQuantiles(efficiency);
  s.peak_slip = sweepQuantiles(peak_slip);
  s.nose_load_peak_N = sweepQuantiles(nose);
  s.not_stopped = sweepProbability(ran - s.stopped, ran);
  s.deep_skid = sweepProbability(skid, ran);
  s.wheel_locked = sweepProbability(lock, ran);
  s.protection = sweepProbability(protection, ran);
  return s;
}

// --- outputs ---

namespace {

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

nlohmann::json jsonNumber(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json toJson(const SweepQuantiles& q) {
  return {{"count", q.count}, {"p5", jsonNumber(q.p5)}, {"p50", jsonNumber(q.p50)}, {"p95", jsonNumber(q.p95)}};
}

nlohmann::json toJson(const SweepProbability& p) {
  return {{"events", p.events}, {"samples", p.samples}, {"p", jsonNumber(p.p)}, {"ci95_lo", jsonNumber(p.lo)},
          {"ci95_hi", jsonNumber(p.hi)}};
}

}  // namespace

std::string sweepSamplesCsv(const SweepPlan& plan, const std::vector<SweepOutcome>& outcomes) {
  if (outcomes.size() != plan.samples.size()) throw std::invalid_argument("sweepSamplesCsv: one outcome per sample");
  std::string s = "index";
  // Field by field: g++ 12 falsely flags `"," + std::string&&` with -Wrestrict (GCC PR 105329).
  for (const auto& c : plan.columns) {
    s += ',';
    s += csvField(c);
  }
  s += ",stopped,stop_distance_m,braking_efficiency,slip_in_band_fraction,peak_slip,deep_skid_count,wheel_locked,"
       "nose_load_peak_N,main_load_peak_N,protection_activations,error\n";
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const SweepOutcome& o = outcomes[i];
    s += std::to_string(plan.samples[i].index);
    for (const auto& v : plan.samples[i].values) {
      s += ',';
      s += csvField(v);
    }
    if (o.ok) {
      s += std::string(",") + (o.stopped ? "true" : "false") + "," + sweepNumberText(o.stop_distance_m) + "," +
           (o.braking_efficiency ? sweepNumberText(*o.braking_efficiency) : "") + "," +
           sweepNumberText(o.slip_in_band_fraction) + "," + sweepNumberText(o.peak_slip) + "," +
           std::to_string(o.deep_skid_count) + "," + (o.wheel_locked ? "true" : "false") + "," +
           sweepNumberText(o.nose_load_peak_N) + "," + sweepNumberText(o.main_load_peak_N) + "," +
           std::to_string(o.protection_activations) + ",";
    } else {
      s += ",,,,,,,,,,,";  // the empty figures, then the error, appended apart as the rows above (-Wrestrict)
      s += csvField(o.error);
    }
    s += "\n";
  }
  return s;
}

nlohmann::json sweepStatisticsJson(const SweepStatistics& s, const nlohmann::json& about) {
  nlohmann::json j = about;
  j["samples"] = s.samples;
  j["failed_samples"] = s.failed;
  j["stopped_samples"] = s.stopped;
  j["stop_distance_m"] = toJson(s.stop_distance_m);
  j["braking_efficiency"] = toJson(s.braking_efficiency);
  j["peak_slip"] = toJson(s.peak_slip);
  j["nose_load_peak_N"] = toJson(s.nose_load_peak_N);
  j["probability_not_stopped"] = toJson(s.not_stopped);
  j["probability_deep_skid"] = toJson(s.deep_skid);
  j["probability_wheel_locked"] = toJson(s.wheel_locked);
  j["probability_protection_fired"] = toJson(s.protection);
  return j;
}

std::string sweepStatisticsTable(const SweepStatistics& s) {
  std::ostringstream t;
  const auto row = [&](const char* name, const SweepQuantiles& q, int precision, double scale = 1.0) {
    t << "  " << std::left << std::setw(28) << name << std::right << std::fixed << std::setprecision(precision);
    if (q.count == 0) {
      t << std::setw(12) << "n/a" << std::setw(12) << "n/a" << std::setw(12) << "n/a";
    } else {
      t << std::setw(12) << q.p5 * scale << std::setw(12) << q.p50 * scale << std::setw(12) << q.p95 * scale;
    }
    t << "   (" << q.count << " samples)\n";
  };
  const auto prob = [&](const char* name, const SweepProbability& p) {
    t << "  " << std::left << std::setw(28) << name << std::right << std::fixed << std::setprecision(3);
    if (p.samples == 0) t << std::setw(12) << "n/a" << "\n";
    else t << std::setw(12) << p.p << "   (" << p.events << " of " << p.samples << "; 95 % CI " << p.lo << "-" << p.hi << ")\n";
  };
  t << "  samples " << s.samples << ", failed " << s.failed << ", stopped " << s.stopped << "\n";
  t << "  " << std::left << std::setw(28) << "" << std::right << std::setw(12) << "P5" << std::setw(12) << "P50"
    << std::setw(12) << "P95" << "\n";
  row("stop distance [m]", s.stop_distance_m, 1);
  row("braking efficiency", s.braking_efficiency, 3);
  row("peak slip", s.peak_slip, 3);
  row("peak nose load [kN]", s.nose_load_peak_N, 1, 1e-3);
  prob("P(not stopped)", s.not_stopped);
  prob("P(deep skid)", s.deep_skid);
  prob("P(wheel lock)", s.wheel_locked);
  prob("P(protection fired)", s.protection);
  return t.str();
}

}  // namespace lgsim
