#include "scenarios/run/run_output.hpp"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "scenarios/run/timeseries_csv.hpp"
#include "scenarios/scenario.hpp"

namespace lgsim {

nlohmann::json makeSummary(const Scenario& sc, const RunRecord& rec, const RunMetrics& m, double wall_time_s) {
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["model"] = sc.model;
  j["controller"] = sc.brakes.controller.type();
  j["stopped"] = m.stopped;
  j["end_reason"] = m.stopped ? "end_speed" : (rec.end_reason == EndReason::RolledOver ? "rolled_over" : "time_limit");
  j["stop_time_s"] = m.stop_time_s;
  j["stop_distance_m"] = m.stop_distance_m;
  j["speed_at_end_mps"] = m.speed_at_end_mps;
  j["ideal_stop_distance_m"] = m.ideal_stop_distance_m;
  j["ideal_stop_time_s"] = m.ideal_stop_time_s;
  j["braking_efficiency"] = m.braking_efficiency ? nlohmann::json(*m.braking_efficiency) : nlohmann::json(nullptr);
  j["slip_in_band_fraction"] = m.slip_in_band_fraction;
  j["deep_skid_count"] = m.deep_skid_count;
  j["deep_skid_longest_s"] = m.deep_skid_longest_s;
  j["wheel_locked"] = m.wheel_locked;
  j["wheel_lock_longest_s"] = m.wheel_lock_longest_s;
  j["friction_efficiency"] = m.friction_efficiency ? nlohmann::json(*m.friction_efficiency) : nlohmann::json(nullptr);
  j["peak_slip"] = m.peak_slip;
  j["slip_min"] = m.slip_min;
  j["itae"] = m.itae;
  j["iae"] = m.iae;
  j["braking_time_s"] = m.braking_time_s;
  j["switch_recovery_max_s"] =
      m.switch_recovery_max_s ? nlohmann::json(*m.switch_recovery_max_s) : nlohmann::json(nullptr);
  nlohmann::json steps = nlohmann::json::array();
  for (const FrictionStep& f : m.friction_steps.steps) {
    nlohmann::json reacting = nlohmann::json::array();
    for (std::size_t i = 0; i < kFrictionStepReactionTimes_s.size(); ++i)
      reacting.push_back({{"reaction_s", kFrictionStepReactionTimes_s[i]},
                          {"peak_slip", f.bound_reacting[i].peak_slip},
                          {"time_above_0p3_s", f.bound_reacting[i].time_above_deep_s},
                          {"lock_s", f.bound_reacting[i].lock_s}});
    steps.push_back({{"t_s", f.t_s},
                     {"x_m", f.x_m},
                     {"v_mps", f.v_mps},
                     {"from", f.from},
                     {"to", f.to},
                     {"bound_peak_slip", f.bound_peak_slip},
                     {"bound_time_above_0p3_s", f.bound_time_above_0p3_s},
                     {"bound_lock_s", f.bound_lock_s},
                     {"bound_reacting", reacting},
                     {"run_peak_slip", f.run_peak_slip},
                     {"run_time_above_0p3_s", f.run_time_above_0p3_s},
                     {"run_lock_s", f.run_lock_s}});
  }
  j["friction_steps"] = steps;
  j["deep_skids_unavoidable"] = m.friction_steps.deep_skids_unavoidable;
  j["deep_skids_avoidable"] = m.friction_steps.deep_skids_avoidable;
  j["wheel_locks_unavoidable"] = m.friction_steps.wheel_locks_unavoidable;
  j["wheel_locks_avoidable"] = m.friction_steps.wheel_locks_avoidable;
  j["nose_load_peak_N"] = m.nose_load_peak_N;
  j["nose_load_mean_N"] = m.nose_load_mean_N;
  j["main_load_peak_N"] = m.main_load_peak_N;
  j["main_load_mean_N"] = m.main_load_mean_N;
  j["nose_load_transfer"] = m.nose_load_transfer;
  j["sim_time_s"] = rec.t_end_s;
  j["wall_time_s"] = wall_time_s;
  j["real_time_factor"] = wall_time_s > 0.0 ? rec.t_end_s / wall_time_s : 0.0;
  j["integrator"] = rec.integrator;
  j["steps"] = rec.steps;
  j["controller_sample_time_s"] = sc.brakes.controller.sample_time_s;
  j["slip_ref"] = sc.brakes.controller.slip_ref;
  for (const auto& [k, v] : rec.extra_summary.items()) j[k] = v;

  return j;
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

std::string timeseriesCsv(const RunRecord& rec) {
  std::ostringstream s;
  s << std::setprecision(9);
  writeTimeseriesHeader(s, rec.extra_columns);
  for (const OutputRow& r : rec.rows) writeTimeseriesRow(s, r);
  return s.str();
}

std::string summaryTable(const nlohmann::json& j) {
  std::ostringstream s;
  auto num = [&](const char* key, int prec) {
    std::ostringstream v;
    if (j.at(key).is_null()) return std::string("n/a");
    v << std::fixed << std::setprecision(prec) << j.at(key).get<double>();
    return v.str();
  };
  auto row = [&](const std::string& label, const std::string& value) {
    s << "  " << std::left << std::setw(28) << label << value << "\n";
  };
  s << j.at("scenario").get<std::string>() << "  (model " << j.at("model").get<std::string>() << ", controller "
    << j.at("controller").get<std::string>() << ")\n";
  row("stopped", j.at("stopped").get<bool>()                 ? "yes (end speed reached)"
                 : j.at("end_reason").get<std::string>() == "rolled_over" ? "NO (the aircraft rolled over)"
                                                                          : "NO (time limit reached first)");
  row("stop distance [m]", num("stop_distance_m", 1) + "   (physical limit " + num("ideal_stop_distance_m", 1) + ")");
  row("stop time [s]", num("stop_time_s", 2));
  row("braking efficiency", num("braking_efficiency", 3));
  row("slip in [0.08, 0.12]", num("slip_in_band_fraction", 3));
  row("deep skids / longest [s]", std::to_string(j.at("deep_skid_count").get<int>()) + " / " + num("deep_skid_longest_s", 3));
  row("wheel locked", j.at("wheel_locked").get<bool>() ? "yes" : "no");
  row("ITAE [s^2]", num("itae", 4));
  row("peak main / nose load [kN]",
      [&] {
        std::ostringstream v;
        v << std::fixed << std::setprecision(1) << j.at("main_load_peak_N").get<double>() / 1e3 << " / "
          << j.at("nose_load_peak_N").get<double>() / 1e3;
        return v.str();
      }());
  row("real-time factor", num("real_time_factor", 1) + "   (" + num("sim_time_s", 2) + " s simulated)");
  return s.str();
}

nlohmann::json makeDrawing(const Scenario& sc) {
  const AircraftParams& ac = sc.setup.aircraft;
  nlohmann::json segs = nlohmann::json::array();
  for (const auto& seg : sc.setup.runway.segments())
    segs.push_back({{"from", seg.from}, {"condition", seg.condition}, {"B", seg.tire.B}, {"C", seg.tire.C},
                    {"D", seg.tire.D}, {"side", seg.side ? runwaySideName(*seg.side) : "both"}});
  return {{"wheel_radius_main_m", ac.gear.main.wheel.rolling_radius_m},
          {"wheel_radius_nose_m", ac.gear.nose.wheel.rolling_radius_m},
          {"main_gear_aft_m", ac.geometry.main_gear_aft_m},
          {"nose_gear_ahead_m", ac.geometry.nose_gear_ahead_m},
          {"cg_height_m", ac.geometry.cg_height_m},
          {"stroke_max_main_m", ac.gear.main.strut.stroke_max_m},
          {"stroke_max_nose_m", ac.gear.nose.strut.stroke_max_m},
          {"runway_by_time", sc.setup.runway.byTime()},
          {"runway_segments", segs}};
}

}  // namespace lgsim
