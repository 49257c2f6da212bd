#include "scenarios/io/validation_tolerances_file.hpp"

#include <memory>

#include "scenarios/io/strict_yaml.hpp"

namespace lgsim {

ValidationTolerances loadValidationTolerances(const std::string& file) {
  auto source = std::make_shared<YamlSource>();
  source->file = file;
  YamlMap top(loadYamlFile(file), source, "");
  ValidationTolerances out;
  for (const ValidationComparison& k : validationComparisons()) {
    YamlMap m = top.map(k.key);
    ValidationTolerance t;
    if (k.relative)
      t.value = m.number("relative_tolerance", 0.0, 10.0);
    else
      t.value = m.number(k.unit.empty() ? "tolerance" : "tolerance_" + k.unit, 0.0, 1e6);
    t.reason = m.string("reason");
    if (t.reason.find_first_not_of(" \t") == std::string::npos) throw m.error("reason", "must say why (not empty)");
    m.finish();
    out[k.key] = t;
  }
  top.finish();
  return out;
}

std::string shippedValidationTolerancesFile() {
  return std::string(LGSIM_SOURCE_DIR) + "/scenarios/validation/tolerances.yaml";
}

}  // namespace lgsim
