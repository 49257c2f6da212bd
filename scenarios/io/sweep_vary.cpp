#include "scenarios/io/sweep_vary.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "gear_dynamics/errors.hpp"

namespace lgsim {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

double number(const std::string& text, const std::string& argument) {
  const std::string t = trim(text);
  double value = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(value))
    throw InputError("--vary " + argument + ": '" + t + "' is not a finite number");
  return value;
}

}  // namespace

SweepVariable parseSweepVariable(const std::string& text) {
  const std::string usage = ": expected KEY=uniform(a,b) | normal(mean,sd) | loguniform(a,b) | [v1,v2,...]";
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--vary " + text + usage);
  SweepVariable v;
  v.key = trim(text.substr(0, eq));
  const std::string dist = trim(text.substr(eq + 1));
  if (v.key.empty() || v.key.find_first_of(" \t=") != std::string::npos) throw InputError("--vary " + text + usage);
  SweepDistribution& d = v.distribution;
  if (!dist.empty() && dist.front() == '[') {
    d.kind = SweepDistributionKind::Choice;
    YAML::Node list;
    try {
      list = YAML::Load(dist);
    } catch (const YAML::Exception& e) {
      throw InputError("--vary " + text + ": malformed list: " + e.msg);
    }
    if (!list.IsSequence() || list.size() == 0) throw InputError("--vary " + text + ": the list needs at least one value");
    for (const auto& item : list) {
      if (item.IsScalar()) {
        d.values.push_back(item.Scalar());
      } else {
        YAML::Emitter e;
        e << YAML::Flow << item;
        d.values.push_back(e.c_str());
      }
      if (d.values.back().empty()) throw InputError("--vary " + text + ": a list value is empty");
    }
    return v;
  }
  const std::size_t open = dist.find('(');
  if (open == std::string::npos || dist.back() != ')') throw InputError("--vary " + text + usage);
  const std::string name = trim(dist.substr(0, open));
  const std::string args = dist.substr(open + 1, dist.size() - open - 2);
  const std::size_t comma = args.find(',');
  if (comma == std::string::npos || args.find(',', comma + 1) != std::string::npos)
    throw InputError("--vary " + text + ": " + name + "(...) takes two numbers");
  d.a = number(args.substr(0, comma), text);
  d.b = number(args.substr(comma + 1), text);
  if (name == "uniform") d.kind = SweepDistributionKind::Uniform;
  else if (name == "normal") d.kind = SweepDistributionKind::Normal;
  else if (name == "loguniform") d.kind = SweepDistributionKind::LogUniform;
  else throw InputError("--vary " + text + ": unknown distribution '" + name + "'" + usage);
  try {
    d.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError("--vary " + text + ": " + e.what());
  }
  return v;
}

}  // namespace lgsim
