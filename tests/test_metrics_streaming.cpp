// The metrics computed as the samples arrive (issue "Reliability": memory flat in simulated time). A run hands
// each controller sample to the metrics and keeps none, so the heap a run needs does not grow with its simulated
// time; the metrics are bit for bit those computed from a record that kept every sample (the shipped-scenario and
// determinism tests compare the outputs themselves). The same for each brake channel of the 3D model (issue 13).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "controller/channel_combiner.hpp"
#include "models/brake_port.hpp"
#include "models/control_sink.hpp"
#include "models/output_sink.hpp"
#include "scenarios/run/metrics.hpp"
#include "scenarios/run/runner.hpp"
#include "tests/support/setups.hpp"

// The heap in use, counted by replacing the global operator new and delete for this test program (not under
// AddressSanitizer, which counts the heap itself).
#if !defined(__SANITIZE_ADDRESS__)
#define LGSIM_COUNT_HEAP 1
namespace {
std::atomic<long long> g_heap_bytes{0};
std::atomic<long long> g_heap_peak{0};
constexpr std::size_t kHeader = alignof(std::max_align_t);

void* countedAllocation(std::size_t n) {
  void* p = std::malloc(n + kHeader);
  if (p == nullptr) throw std::bad_alloc();
  *static_cast<std::size_t*>(p) = n;
  const long long now = g_heap_bytes.fetch_add(static_cast<long long>(n)) + static_cast<long long>(n);
  long long peak = g_heap_peak.load();
  while (now > peak && !g_heap_peak.compare_exchange_weak(peak, now)) {
  }
  return static_cast<char*>(p) + kHeader;
}
void countedRelease(void* q) noexcept {
  if (q == nullptr) return;
  void* p = static_cast<char*>(q) - kHeader;
  g_heap_bytes.fetch_sub(static_cast<long long>(*static_cast<std::size_t*>(p)));
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) { return countedAllocation(n); }
void* operator new[](std::size_t n) { return countedAllocation(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return countedAllocation(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { countedRelease(p); }
void operator delete[](void* p) noexcept { countedRelease(p); }
void operator delete(void* p, std::size_t) noexcept { countedRelease(p); }
void operator delete[](void* p, std::size_t) noexcept { countedRelease(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { countedRelease(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { countedRelease(p); }
#endif

namespace lgsim {
namespace {

/// Counts the samples it is handed; keeps none.
class CountingSamples final : public ControlSink {
 public:
  void brakeApplied(double t_s) override {
    ++brake_applications;
    t_brake_s = t_s;
  }
  void sample(const ControlSample& c) override {
    EXPECT_GT(c.t_s, last_t) << "samples in time order";
    last_t = c.t_s;
    ++samples;
  }
  void channelSample(int, const ControlSample&) override { ++other_channel_samples; }
  long samples = 0, other_channel_samples = 0;
  int brake_applications = 0;
  double t_brake_s = -1.0, last_t = -1.0;
};

void expectSameMetrics(const RunMetrics& a, const RunMetrics& b) {
  EXPECT_EQ(a.stopped, b.stopped);
  EXPECT_EQ(a.stop_time_s, b.stop_time_s);
  EXPECT_EQ(a.stop_distance_m, b.stop_distance_m);
  EXPECT_EQ(a.slip_in_band_fraction, b.slip_in_band_fraction);
  EXPECT_EQ(a.deep_skid_count, b.deep_skid_count);
  EXPECT_EQ(a.deep_skid_longest_s, b.deep_skid_longest_s);
  EXPECT_EQ(a.wheel_locked, b.wheel_locked);
  EXPECT_EQ(a.wheel_lock_longest_s, b.wheel_lock_longest_s);
  EXPECT_EQ(a.peak_slip, b.peak_slip);
  EXPECT_EQ(a.slip_min, b.slip_min);
  EXPECT_EQ(a.braking_efficiency, b.braking_efficiency);
  EXPECT_EQ(a.friction_efficiency, b.friction_efficiency);
  EXPECT_EQ(a.ideal_stop_distance_m, b.ideal_stop_distance_m);
  EXPECT_EQ(a.itae, b.itae);
  EXPECT_EQ(a.iae, b.iae);
  EXPECT_EQ(a.nose_load_peak_N, b.nose_load_peak_N);
  EXPECT_EQ(a.nose_load_mean_N, b.nose_load_mean_N);
  EXPECT_EQ(a.main_load_peak_N, b.main_load_peak_N);
  EXPECT_EQ(a.main_load_mean_N, b.main_load_mean_N);
  EXPECT_EQ(a.braking_time_s, b.braking_time_s);
  EXPECT_EQ(a.switch_recoveries_s, b.switch_recoveries_s);
  ASSERT_EQ(a.friction_steps.steps.size(), b.friction_steps.steps.size());
  for (std::size_t k = 0; k < a.friction_steps.steps.size(); ++k) {
    const FrictionStep &x = a.friction_steps.steps[k], &y = b.friction_steps.steps[k];
    EXPECT_EQ(x.t_s, y.t_s);
    EXPECT_EQ(x.bound_peak_slip, y.bound_peak_slip);
    EXPECT_EQ(x.bound_time_above_0p3_s, y.bound_time_above_0p3_s);
    EXPECT_EQ(x.run_peak_slip, y.run_peak_slip);
    EXPECT_EQ(x.run_time_above_0p3_s, y.run_time_above_0p3_s);
    EXPECT_EQ(x.run_lock_s, y.run_lock_s);
  }
  EXPECT_EQ(a.friction_steps.deep_skids_unavoidable, b.friction_steps.deep_skids_unavoidable);
  EXPECT_EQ(a.friction_steps.deep_skids_avoidable, b.friction_steps.deep_skids_avoidable);
  EXPECT_EQ(a.friction_steps.wheel_locks_unavoidable, b.friction_steps.wheel_locks_unavoidable);
  EXPECT_EQ(a.friction_steps.wheel_locks_avoidable, b.friction_steps.wheel_locks_avoidable);
}

// Both models (the multirate coupling corrects a macro step's samples before they are final, the monolithic one
// does not), a touchdown (the brake applied after spin-up), friction steps with skids (bang-bang across dry, wet
// and ice) and a run that goes on below v_off: the metrics counted as the run goes equal those of the whole
// record, and the run keeps no sample.
TEST(MetricsStreaming, MetricsCountedAsTheRunGoesEqualThoseOfTheWholeRecord) {
  std::vector<std::pair<std::string, Scenario>> cases;
  {
    Scenario sc = test::with(test::landingOn("mixed"), test::controller(BangBangParams{}));
    cases.emplace_back("reduced, bang-bang on the mixed runway", sc);
    sc.setup.reduced.tire_relaxation = true;
    cases.emplace_back("reduced, relaxation tire, bang-bang on the mixed runway", sc);
  }
  {
    Scenario sc = test::landingOn("ice");
    sc.setup.end.speed_mps = 4.0;  // below v_off = 7 m/s: the stop is measured at the v_off crossing
    cases.emplace_back("reduced, oracle on ice to 4 m/s", sc);
  }
  {
    Scenario sc = test::with(test::landingOn("mixed", "multibody"), test::controller(BangBangParams{}));
    sc.setup.end.time_max_s = 4.0;
    cases.emplace_back("multibody multirate, bang-bang on the mixed runway", sc);
    sc.setup.multibody.coupling = "monolithic";
    sc.setup.end.time_max_s = 1.0;
    cases.emplace_back("multibody monolithic, bang-bang on the mixed runway", sc);
  }
  {
    Scenario sc = test::touchdown(test::uniformRunway("dry"), "touchdown_dry");
    sc.setup.end.time_max_s = 1.5;
    cases.emplace_back("multibody touchdown", sc);
  }
  std::size_t steps_met = 0, skids_met = 0, switches_met = 0, brake_applications = 0;
  for (const auto& [name, sc] : cases) {
    SCOPED_TRACE(name);
    DiscardRows rows;
    CountingSamples counted;
    const RunResult streamed = runScenario(sc, rows, counted);
    EXPECT_TRUE(streamed.record.control.empty());
    const RunResult kept = runScenarioKeepingSamples(sc);
    EXPECT_EQ(counted.samples, static_cast<long>(kept.record.control.size()));
    EXPECT_LE(counted.brake_applications, 1);
    if (counted.brake_applications == 1) EXPECT_EQ(counted.t_brake_s, kept.record.t_brake_s);
    expectSameMetrics(streamed.metrics, kept.metrics);
    expectSameMetrics(streamed.metrics, computeMetrics(sc, kept.record));
    nlohmann::json a = streamed.summary, b = kept.summary;
    for (const char* wall : {"wall_time_s", "real_time_factor"}) {
      a.erase(wall);
      b.erase(wall);
    }
    EXPECT_EQ(a.dump(), b.dump());
    steps_met += streamed.metrics.friction_steps.steps.size();
    skids_met += static_cast<std::size_t>(streamed.metrics.deep_skid_count);
    switches_met += streamed.metrics.switch_recoveries_s.size();
    brake_applications += static_cast<std::size_t>(counted.brake_applications);
  }
  // The cases exercise what needs a window of history: friction steps (their bounds), skids, switch recoveries,
  // and a brake applied after the start.
  EXPECT_GT(steps_met, 0u);
  EXPECT_GT(skids_met, 0u);
  EXPECT_GT(switches_met, 0u);
  EXPECT_GT(brake_applications, 0u);
}

/// Dry on the left of the centreline, ice on the right (scenarios/split_mu.yaml's runway): the 3D model's two brake
/// channels see different friction.
Runway splitMu() {
  RunwaySegment left = test::segment(0.0, "dry"), right = test::segment(0.0, "ice");
  left.side = RunwaySide::Left;
  right.side = RunwaySide::Right;
  return Runway({left, right}, false);
}

/// Keeps every channel's samples (what the 3D model's runs did with all but channel 0 before, issue 13).
class EveryChannelKept final : public ControlSink {
 public:
  void brakeApplied(double) override {}
  void sample(const ControlSample& c) override { channelSample(0, c); }
  void channelSample(int channel, const ControlSample& c) override {
    if (static_cast<std::size_t>(channel) >= channels.size()) channels.resize(static_cast<std::size_t>(channel) + 1);
    channels[static_cast<std::size_t>(channel)].push_back(c);
  }
  std::vector<std::vector<ControlSample>> channels;
};

// The 3D model's two channels (left wheel on dry, right on ice, bang-bang so that the icy wheel skids): each
// channel's metrics counted as its samples arrive equal those of its whole record, the common metrics are channel
// 0's, and the summary's per-wheel keys are the channels' own.
TEST(MetricsStreaming, EachBrakeChannelsMetricsCountedAsTheRunGoesEqualThoseOfItsWholeRecord) {
  Scenario sc = test::with(test::landing(splitMu(), "multibody3d", "split"), test::controller(BangBangParams{}));
  sc.brakes.channels.mode = ChannelMode::Independent;
  sc.setup.end.time_max_s = 1.5;
  DiscardRows rows;
  EveryChannelKept kept;
  const RunResult r = runScenario(sc, rows, kept);
  ASSERT_EQ(kept.channels.size(), 2u);
  ASSERT_EQ(r.channel_metrics.size(), 2u);
  EXPECT_EQ(kept.channels[0].size(), kept.channels[1].size());
  expectSameMetrics(r.channel_metrics[0], r.metrics);
  int skids = 0;
  for (std::size_t channel = 0; channel < 2; ++channel) {
    SCOPED_TRACE(channelName(static_cast<int>(channel)));
    RunRecord one = r.record;
    one.control = kept.channels[channel];
    const RunMetrics whole = computeMetrics(sc, one);
    expectSameMetrics(r.channel_metrics[channel], whole);
    const std::string w = channelName(static_cast<int>(channel));
    EXPECT_EQ(r.summary.at("deep_skid_count_" + w).get<int>(), whole.deep_skid_count);
    EXPECT_EQ(r.summary.at("peak_slip_" + w).get<double>(), whole.peak_slip);
    EXPECT_EQ(r.summary.at("slip_in_band_fraction_" + w).get<double>(), whole.slip_in_band_fraction);
    skids += whole.deep_skid_count;
  }
  // The wheels differ (else the test could not tell the channels apart) and a skid is counted.
  EXPECT_NE(r.channel_metrics[0].peak_slip, r.channel_metrics[1].peak_slip);
  EXPECT_GT(skids, 0);
}

#if defined(LGSIM_COUNT_HEAP)
/// The most heap a 3D-model run on the split-mu runway holds at once [bytes] over `end_s` of simulated time, its
/// rows discarded; with `keep_samples`, the run also keeps every channel's samples (what it did before, issue 13).
long long peakHeapOf3dRun(double end_s, bool keep_samples = false) {
  Scenario sc = test::landing(splitMu(), "multibody3d", "split");
  sc.brakes.channels.mode = ChannelMode::Independent;
  sc.setup.end.time_max_s = end_s;
  DiscardRows rows;
  EveryChannelKept kept;
  CountingSamples counted;
  g_heap_peak.store(g_heap_bytes.load());
  const long long before = g_heap_bytes.load();
  const RunResult r = keep_samples ? runScenario(sc, rows, kept) : runScenario(sc, rows, counted);
  EXPECT_FALSE(r.metrics.stopped);
  EXPECT_NEAR(r.record.t_end_s, end_s, 1e-9);
  if (!keep_samples) EXPECT_EQ(counted.other_channel_samples, counted.samples);  // the right wheel's, one a tick
  return g_heap_peak.load() - before;
}

/// The most heap a reduced-model run on ice without anti-skid holds at once [bytes] over `end_s` of simulated
/// time (the roll does not stop in 120 s: spec 3), its rows discarded.
/// With `keep_samples`, the run also keeps every sample (what every run did before).
long long peakHeapOfRun(double end_s, bool keep_samples = false) {
  Scenario sc = test::with(test::landingOn("ice"), test::controller(PilotPressureParams{}));
  sc.setup.end.time_max_s = end_s;
  DiscardRows rows;
  std::vector<ControlSample> samples;
  ControlSamplesInMemory kept(samples);
  CountingSamples counted;
  g_heap_peak.store(g_heap_bytes.load());
  const long long before = g_heap_bytes.load();
  const RunResult r = keep_samples ? runScenario(sc, rows, kept) : runScenario(sc, rows, counted);
  EXPECT_FALSE(r.metrics.stopped);
  EXPECT_NEAR(r.record.t_end_s, end_s, 1e-9);
  return g_heap_peak.load() - before;
}
#endif

// Before, every sample (about 120 B at 1 kHz) was kept to the end of the run: 8 s more simulated time held about
// 1 MB more. Now the heap a run holds is the same for 2 s and 10 s to within a few kilobytes (the friction
// steps and switches met are kept, and there are none here).
TEST(MetricsStreaming, TheHeapARunHoldsDoesNotGrowWithSimulatedTime) {
#if defined(LGSIM_COUNT_HEAP)
  const long long short_run = peakHeapOfRun(2.0);
  const long long long_run = peakHeapOfRun(10.0);
  std::printf("peak heap of a run: %lld B over 2 s, %lld B over 10 s simulated\n", short_run, long_run);
  EXPECT_LT(long_run - short_run, 8 * 1024);
  // The count sees what keeping the samples costs: at least a sample's size per controller period.
  const long long kept_growth = peakHeapOfRun(10.0, true) - peakHeapOfRun(2.0, true);
  std::printf("keeping the samples: %lld B more over 8 s more\n", kept_growth);
  EXPECT_GT(kept_growth, static_cast<long long>(8.0 / 0.001 * sizeof(ControlSample)));
#else
  GTEST_SKIP() << "the heap is counted by AddressSanitizer here";
#endif
}

// Before (issue 13), the 3D model kept every sample of its right wheel's channel, and the run kept the left wheel's
// too for the per-wheel figures: 2 s more simulated time held about 0.5 MB more. Now each channel's metrics are
// counted as its samples arrive, and the heap a 3D run holds is the same for 1 s and 3 s.
TEST(MetricsStreaming, TheHeapOfA3dRunDoesNotGrowWithSimulatedTime) {
#if defined(LGSIM_COUNT_HEAP)
  const long long short_run = peakHeapOf3dRun(1.0);
  const long long long_run = peakHeapOf3dRun(3.0);
  std::printf("peak heap of a 3D run: %lld B over 1 s, %lld B over 3 s simulated\n", short_run, long_run);
  EXPECT_LT(long_run - short_run, 8 * 1024);
  // The count sees what keeping the two channels' samples costs: at least a sample's size per period and channel.
  const long long kept_growth = peakHeapOf3dRun(3.0, true) - peakHeapOf3dRun(1.0, true);
  std::printf("keeping the samples: %lld B more over 2 s more\n", kept_growth);
  EXPECT_GT(kept_growth, static_cast<long long>(2 * 2.0 / 0.001 * sizeof(ControlSample)));
#else
  GTEST_SKIP() << "the heap is counted by AddressSanitizer here";
#endif
}

}  // namespace
}  // namespace lgsim
