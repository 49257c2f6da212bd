#include "scenarios/io/adrc_gains_file.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace lgsim {

void readAdrcShapeKeys(YamlMap& m, double& r0, double& h0_s, double& delta, double& alpha1, double& alpha2) {
  // Ranges are checked by validateAdrcShape(); here only that each value is a number.
  constexpr double kAny = std::numeric_limits<double>::max();
  r0 = m.number("r0", r0, -kAny, kAny);
  h0_s = m.number("h0_s", h0_s, -kAny, kAny);
  delta = m.number("delta", delta, -kAny, kAny);
  alpha1 = m.number("alpha1", alpha1, -kAny, kAny);
  alpha2 = m.number("alpha2", alpha2, -kAny, kAny);
}

AdrcParams readAdrcParams(YamlMap& m, AdrcParams p) {
  // Ranges are checked by AdrcParams::validate(); here only that each value is a number.
  constexpr double kAny = std::numeric_limits<double>::max();
  readAdrcShapeKeys(m, p.r0, p.h0_s, p.delta, p.alpha1, p.alpha2);
  p.beta01 = m.number("beta01", p.beta01, -kAny, kAny);
  p.beta02 = m.number("beta02", p.beta02, -kAny, kAny);
  p.beta03 = m.number("beta03", p.beta03, -kAny, kAny);
  p.k1 = m.number("k1", p.k1, -kAny, kAny);
  p.k2 = m.number("k2", p.k2, -kAny, kAny);
  p.b0_speed_mps = m.number("b0_speed_mps", p.b0_speed_mps, -kAny, kAny);
  p.measurement_td_h0_s = m.number("measurement_td_h0_s", p.measurement_td_h0_s, -kAny, kAny);
  p.measurement_td_r0 = m.number("measurement_td_r0", p.measurement_td_r0, -kAny, kAny);
  p.measurement_td_speed_mps = m.number("measurement_td_speed_mps", p.measurement_td_speed_mps, -kAny, kAny);
  p.b0_mode = m.choice("b0_mode", toString(p.b0_mode), {"scheduled", "constant"}) == "scheduled"
                  ? AdrcB0Mode::Scheduled
                  : AdrcB0Mode::Constant;
  p.compensation = m.choice("compensation", toString(p.compensation), {"canonical", "printed"}) == "canonical"
                       ? AdrcCompensation::Canonical
                       : AdrcCompensation::Printed;
  const std::string feed =
      m.choice("eso_feed", toString(p.eso_feed), {"valve_model", "saturated_rate", "measured_pressure"});
  p.eso_feed = feed == "valve_model"         ? AdrcEsoFeed::ValveModel
               : feed == "measured_pressure" ? AdrcEsoFeed::MeasuredPressure
                                             : AdrcEsoFeed::SaturatedRate;
  return p;
}

AdrcParams loadAdrcGainsFile(const std::string& file, const AdrcParams& base) {
  YAML::Node root = loadYamlFile(file);
  auto source = std::make_shared<YamlSource>();
  source->file = file;
  YamlMap m(root, source, "");
  AdrcParams p = readAdrcParams(m, base);
  m.finish();
  m.validate(p);
  return p;
}

void writeAdrcGainsFile(const std::string& file, const AdrcParams& p, const std::string& comment) {
  std::ostringstream o;
  o << std::setprecision(std::numeric_limits<double>::max_digits10);  // the gains round-trip exactly
  if (!comment.empty()) o << "# " << comment << "\n";
  o << "# ADRC gains (lgsim, controller type adrc); k1, k2 are in the " << toString(p.compensation)
    << " compensation form.\n";
  o << "k1: " << p.k1 << "\nk2: " << p.k2 << "\nbeta01: " << p.beta01 << "\nbeta02: " << p.beta02
    << "\nbeta03: " << p.beta03 << "\nr0: " << p.r0 << "\nh0_s: " << p.h0_s << "\ndelta: " << p.delta
    << "\nalpha1: " << p.alpha1 << "\nalpha2: " << p.alpha2 << "\nb0_mode: " << toString(p.b0_mode)
    << "\nb0_speed_mps: " << p.b0_speed_mps << "\ncompensation: " << toString(p.compensation)
    << "\neso_feed: " << toString(p.eso_feed) << "\n";
  // The measurement pre-filter only when it is on, so that a file without it reads as before.
  if (p.measurement_td_h0_s > 0.0)
    o << "measurement_td_h0_s: " << p.measurement_td_h0_s << "\nmeasurement_td_r0: " << p.measurement_td_r0
      << "\nmeasurement_td_speed_mps: " << p.measurement_td_speed_mps << "\n";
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
