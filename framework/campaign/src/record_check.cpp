#include "columba/campaign/record_check.hpp"

#include <functional>
#include <utility>

#include "columba/campaign/report_keys.hpp"
#include "columba/error.hpp"

namespace columba::campaign {

namespace {

using Json = nlohmann::json;
using Test = std::function<bool(const Json&)>;

bool is_integer(const Json& v) { return v.is_number_integer(); }
bool is_count(const Json& v) { return v.is_number_integer() && !(v.get<std::int64_t>() < 0); }
bool is_number(const Json& v) { return v.is_number(); }
bool is_duration(const Json& v) { return v.is_number() && v.get<double>() >= 0; }
bool is_cost(const Json& v) { return v.is_number() || v.is_null(); }
bool is_text(const Json& v) { return v.is_string(); }
bool is_vertex(const Json& v) {
  return v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number();
}
bool is_vertex_list(const Json& v) {
  if (!v.is_array()) return false;
  for (const auto& vertex : v)
    if (!is_vertex(vertex)) return false;
  return true;
}

// Each field a reader uses, what it must be, and the words for the message.
struct Field {
  const char* key;
  Test test;
  const char* must_be;
};

void check_fields(const Json& object, const std::vector<Field>& fields, const std::string& where,
                  const std::string& prefix) {
  for (const auto& field : fields) {
    const auto it = object.find(field.key);
    if (it == object.end() || field.test(*it)) continue;
    std::string value = it->dump();
    if (value.size() > 40) value = value.substr(0, 37) + "...";
    throw usage_error(where + ": \"" + prefix + field.key + "\" must be " + field.must_be +
                      ", got " + value);
  }
}

void check_trace(const Json& trace, const std::string& where) {
  if (!trace.is_array()) throw usage_error(where + ": \"trace\" must be an array of rows");
  static const std::vector<Field> row{{"iteration", is_count, "a non-negative integer"},
                                      {"evaluations", is_count, "a non-negative integer"},
                                      {"best_cost", is_cost, "a number or null"},
                                      {"population", is_count, "a non-negative integer"},
                                      {"phase", is_text, "a string"}};
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const std::string prefix = "trace[" + std::to_string(i) + "].";
    if (!trace[i].is_object())
      throw usage_error(where + ": \"trace[" + std::to_string(i) + "]\" must be an object");
    check_fields(trace[i], row, where, prefix);
  }
}

// The vertices the figures draw (report_keys.hpp): "path", or "start", "waypoints" and "goal".
void check_report(const Json& report, const std::string& where) {
  if (report.is_null()) return;
  if (!report.is_object()) throw usage_error(where + ": \"report\" must be an object or null");
  namespace keys = report_keys;
  const std::vector<Field> path{{keys::path, is_vertex_list, "an array of [x, y, z] vertices"}};
  check_fields(report, path, where, "report.");
  if (report.contains(keys::path) || !report.contains(keys::waypoints) ||
      !report.contains(keys::start) || !report.contains(keys::goal))
    return;
  const std::vector<Field> parts{
      {keys::start, is_vertex, "an [x, y, z] vertex"},
      {keys::waypoints, is_vertex_list, "an array of [x, y, z] vertices"},
      {keys::goal, is_vertex, "an [x, y, z] vertex"}};
  check_fields(report, parts, where, "report.");
}

}  // namespace

void check_record(const Json& record, const std::string& where) {
  static const std::vector<Field> top{
      {"problem", is_text, "a string"},
      {"solver", is_text, "a string"},
      {"problem_label", is_text, "a string"},
      {"pipeline_label", is_text, "a string"},
      {"run", is_count, "a non-negative integer"},
      {"seed", is_integer, "an integer"},
      {"best_cost", is_cost, "a number or null"},
      {"best_known_cost", is_number, "a number"},
      {"evaluations", is_count, "a non-negative integer"},
      {"iterations", is_count, "a non-negative integer"},
      {"seconds", is_duration, "a non-negative number"},
      {"cost_seconds", is_duration, "a non-negative number"},
      {"stop_reason", is_text, "a string"},
      {"stages", [](const Json& v) { return v.is_array(); }, "an array"}};
  // The one field without which a line is no run: a run that found no finite cost says so with
  // null, and a missing cost must not be read as one (+inf).
  if (!record.contains("best_cost"))
    throw usage_error(where +
                      ": the record has no \"best_cost\" (null when a run found no "
                      "finite cost); it is not a run record");
  check_fields(record, top, where, "");
  if (const auto trace = record.find("trace"); trace != record.end()) check_trace(*trace, where);
  if (const auto report = record.find("report"); report != record.end())
    check_report(*report, where);
}

}  // namespace columba::campaign
