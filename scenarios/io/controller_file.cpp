#include "scenarios/io/controller_file.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "gear_dynamics/errors.hpp"
#include "scenarios/io/adrc_gains_file.hpp"
#include "scenarios/io/input_file_path.hpp"
#include "scenarios/io/strict_yaml.hpp"

namespace lgsim {

std::vector<std::string> controllerFileOverrides(const std::string& file) {
  return controllerFileOverrides(loadYamlFile(file), file);
}

std::vector<std::string> controllerFileOverrides(const YAML::Node& root, const std::string& file) {
  if (!root.IsMap()) throw InputError(file + ": a controller file is a mapping of controller keys (type: ..., ...)");
  std::string type = "adrc";
  std::vector<std::string> keys;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& value = kv.second;
    if (!value.IsScalar())
      throw InputError(file + ":" + std::to_string(value.Mark().line + 1) + ": key '" + key + "': expected a value");
    std::string text = value.Scalar();
    if (key == "type") {
      type = text;
      continue;
    }
    if (key == "gains_file") {
      std::filesystem::path p(text);
      if (p.is_relative()) p = std::filesystem::path(file).parent_path() / p;
      text = absoluteNormalPath(p).string();
    }
    keys.push_back("controller." + key + "=" + text);
  }
  std::vector<std::string> out = {"controller.type=" + type};
  out.insert(out.end(), keys.begin(), keys.end());
  return out;
}

void writeControllerFile(const std::string& file, const ControllerParams& params, const std::string& comment) {
  writeControllerFile(file, params, ControllerConfig{}, comment);
}

void writeControllerFile(const std::string& file, const ControllerParams& params, const ControllerConfig& config,
                         const std::string& comment) {
  if (const auto* a = std::get_if<AdrcParams>(&params)) {
    writeAdrcGainsFile(file, *a, comment);
    return;
  }
  std::ostringstream o;
  o << std::setprecision(std::numeric_limits<double>::max_digits10);  // the values round-trip exactly
  if (!comment.empty()) o << "# " << comment << "\n";
  o << "# controller file (lgsim run --controller-file, lgsim robustness --controller-file)\n";
  if (const auto* p = std::get_if<PbmParams>(&params)) {
    o << "type: pbm\nkp_Pa_per_mps: " << p->kp_Pa_per_mps << "\nkd_Pa_s_per_mps: " << p->kd_Pa_s_per_mps
      << "\nbias_drop_Pa_per_m: " << p->bias_drop_Pa_per_m << "\nbias_creep_Pa_s: " << p->bias_creep_Pa_s
      << "\ninitial_bias_fraction: " << p->initial_bias_fraction << "\n";
  } else if (const auto* p = std::get_if<PidParams>(&params)) {
    o << "type: pid\nkp_Pa: " << p->kp_Pa << "\nki_Pa_per_s: " << p->ki_Pa_per_s << "\nkd_Pa_s: " << p->kd_Pa_s << "\n";
  } else if (const auto* p = std::get_if<LadrcParams>(&params)) {
    o << "type: ladrc\nobserver_bandwidth_radps: " << p->observer_bandwidth_radps
      << "\ncontroller_bandwidth_radps: " << p->controller_bandwidth_radps
      << "\nb0_mode: " << (p->b0_scheduled ? "scheduled" : "constant") << "\nb0_speed_mps: " << p->b0_speed_mps
      << "\neso_feed: " << toString(p->eso_feed) << "\n";
  } else if (const auto* p = std::get_if<AdrcTorqueParams>(&params)) {
    o << "type: adrc_torque\nk1: " << p->k1 << "\nk2: " << p->k2 << "\nbeta01: " << p->beta01 << "\nbeta02: " << p->beta02
      << "\nr0: " << p->r0 << "\nh0_s: " << p->h0_s << "\ndelta: " << p->delta << "\nalpha1: " << p->alpha1
      << "\nalpha2: " << p->alpha2 << "\neso_feed: " << toString(p->eso_feed) << "\n";
    if (p->release_innovation_radps > 0.0) o << "release_innovation_radps: " << p->release_innovation_radps << "\n";
    if (p->release_innovation_slip > 0.0) o << "release_innovation_slip: " << p->release_innovation_slip << "\n";
  } else {
    throw std::invalid_argument("writeControllerFile: only adrc, adrc_torque, ladrc, pbm and pid");
  }
  const ControllerConfig defaults;
  if (config.slip_ref != defaults.slip_ref) o << "slip_ref: " << config.slip_ref << "\n";
  if (config.slip_ref_taper_speed_mps != defaults.slip_ref_taper_speed_mps)
    o << "slip_ref_taper_speed_mps: " << config.slip_ref_taper_speed_mps << "\n";
  if (config.wheel_radius_m != defaults.wheel_radius_m) o << "wheel_radius_m: " << config.wheel_radius_m << "\n";
  const std::filesystem::path target(file);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  const std::filesystem::path tmp = target.string() + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error("cannot write '" + tmp.string() + "'");
    f << o.str();
    if (!f) throw std::runtime_error("cannot write '" + tmp.string() + "'");
  }
  std::filesystem::rename(tmp, target);
}

}  // namespace lgsim
