#include "columba/options_summary.hpp"

#include <sstream>

namespace columba {
namespace {

std::string value_text(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_float()) {
    std::ostringstream out;
    out << value.get<double>();
    return out.str();
  }
  return value.dump();
}

}  // namespace

std::string describe_options(const OptionSet& declared, const Options& values, bool changed_only) {
  std::string summary;
  for (const OptionSpec& spec : declared.specs()) {
    if (!values.has(spec.name)) continue;
    const nlohmann::json& value = values.json().at(spec.name);
    if (changed_only && value == spec.default_value) continue;
    summary += (summary.empty() ? "" : ", ") + spec.name + " = " + value_text(value);
  }
  return summary;
}

}  // namespace columba
