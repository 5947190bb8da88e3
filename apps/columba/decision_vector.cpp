#include "decision_vector.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "cli_support.hpp"
#include "columba/error.hpp"

namespace columba::cli {

Vector parse_decision_vector(std::string_view text, const std::string& source) {
  std::istringstream tokens{std::string(text)};
  std::vector<double> values;
  std::string token;
  while (tokens >> token) {
    double v = 0.0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (error != std::errc() || end != token.data() + token.size())
      throw usage_error(source + ": '" + token + "' is not a number (entry " +
                        std::to_string(values.size() + 1) + ")");
    if (!std::isfinite(v))
      throw usage_error(source + ": '" + token + "' is not a finite number (entry " +
                        std::to_string(values.size() + 1) + ")");
    values.push_back(v);
  }
  return Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
}

Vector read_decision_vector(const std::filesystem::path& file) {
  return parse_decision_vector(read_text(file), file.string());
}

}  // namespace columba::cli
