#include "scenarios/run/tunable_controller.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

namespace lgsim {

namespace {

const std::map<std::string, std::vector<TunableParameter>>& table() {
  // The ADRC's box is the "wide" box of adrcTuningBounds (scenarios/run/tuning_objective.cpp). The baselines'
  // boxes span two decades either side of their shipped first guesses (README, controller keys by type).
  static const std::map<std::string, std::vector<TunableParameter>> t = {
      {"adrc",
       {{"k1", 1e1, 1e5}, {"k2", 1e0, 1e3}, {"beta01", 50.0, 5000.0}, {"beta02", 1e3, 1e7}, {"beta03", 1e3, 1e8}}},
      {"pbm",
       {{"kp_Pa_per_mps", 1e4, 1e8},
        {"kd_Pa_s_per_mps", 1e2, 1e6},
        {"bias_drop_Pa_per_m", 1e4, 1e8},
        {"bias_creep_Pa_s", 1e5, 1e8}}},
      {"pid", {{"kp_Pa", 1e5, 1e9}, {"ki_Pa_per_s", 1e6, 1e10}, {"kd_Pa_s", 1e1, 1e6}}},
      {"ladrc", {{"observer_bandwidth_radps", 50.0, 5000.0}, {"controller_bandwidth_radps", 5.0, 500.0}}},
      // Two decades around the first guesses (observer near 300 rad/s, loop near 30 rad/s); k2 from nearly off.
      {"adrc_torque", {{"k1", 0.5, 500.0}, {"k2", 1e-4, 1.0}, {"beta01", 50.0, 5000.0}, {"beta02", 1e2, 1e6}}},
  };
  return t;
}

void requireSize(const std::vector<double>& v, std::size_t n, const char* type) {
  if (v.size() != n)
    throw std::invalid_argument(std::string("the tuned vector of ") + type + " has " + std::to_string(n) +
                                " entries, not " + std::to_string(v.size()));
}

}  // namespace

const std::vector<std::string>& tunableControllerNames() {
  static const std::vector<std::string> names = {"adrc", "pbm", "pid", "linear_adrc", "adrc_torque"};
  return names;
}

std::string tunableControllerType(const std::string& name) {
  if (name == "linear_adrc") return "ladrc";
  if (name == "adrc" || name == "pbm" || name == "pid" || name == "adrc_torque") return name;
  throw std::invalid_argument("controller '" + name + "' is not one of adrc|pbm|pid|linear_adrc|adrc_torque");
}

bool isTunableControllerType(const std::string& type) { return table().count(type) > 0; }

const std::vector<TunableParameter>& tunableParameters(const std::string& type) {
  const auto it = table().find(type);
  if (it == table().end()) throw std::invalid_argument("controller type '" + type + "' has no tunable parameters");
  return it->second;
}

PsoBounds tunableLogBounds(const std::string& type) {
  PsoBounds b;
  for (const auto& p : tunableParameters(type))
    b.dimensions.push_back({"log10_" + p.key, std::log10(p.lower), std::log10(p.upper), 0.25});
  return b;
}

std::vector<double> tunableValues(const ControllerParams& params) {
  if (const auto* a = std::get_if<AdrcParams>(&params)) return {a->k1, a->k2, a->beta01, a->beta02, a->beta03};
  if (const auto* p = std::get_if<PbmParams>(&params))
    return {p->kp_Pa_per_mps, p->kd_Pa_s_per_mps, p->bias_drop_Pa_per_m, p->bias_creep_Pa_s};
  if (const auto* p = std::get_if<PidParams>(&params)) return {p->kp_Pa, p->ki_Pa_per_s, p->kd_Pa_s};
  if (const auto* p = std::get_if<LadrcParams>(&params))
    return {p->observer_bandwidth_radps, p->controller_bandwidth_radps};
  if (const auto* p = std::get_if<AdrcTorqueParams>(&params)) return {p->k1, p->k2, p->beta01, p->beta02};
  throw std::invalid_argument("this controller type has no tunable parameters");
}

ControllerParams withTunableValues(const ControllerParams& params, const std::vector<double>& v) {
  if (const auto* a = std::get_if<AdrcParams>(&params)) {
    requireSize(v, 5, "adrc");
    return a->withGains({v[0], v[1], v[2], v[3], v[4]});
  }
  if (const auto* p = std::get_if<PbmParams>(&params)) {
    requireSize(v, 4, "pbm");
    PbmParams q = *p;
    q.kp_Pa_per_mps = v[0];
    q.kd_Pa_s_per_mps = v[1];
    q.bias_drop_Pa_per_m = v[2];
    q.bias_creep_Pa_s = v[3];
    return q;
  }
  if (const auto* p = std::get_if<PidParams>(&params)) {
    requireSize(v, 3, "pid");
    PidParams q = *p;
    q.kp_Pa = v[0];
    q.ki_Pa_per_s = v[1];
    q.kd_Pa_s = v[2];
    return q;
  }
  if (const auto* p = std::get_if<LadrcParams>(&params)) {
    requireSize(v, 2, "ladrc");
    LadrcParams q = *p;
    q.observer_bandwidth_radps = v[0];
    q.controller_bandwidth_radps = v[1];
    return q;
  }
  if (const auto* p = std::get_if<AdrcTorqueParams>(&params)) {
    requireSize(v, 4, "adrc_torque");
    AdrcTorqueParams q = *p;
    q.k1 = v[0];
    q.k2 = v[1];
    q.beta01 = v[2];
    q.beta02 = v[3];
    return q;
  }
  throw std::invalid_argument("this controller type has no tunable parameters");
}

}  // namespace lgsim
