#pragma once
// The shape of a results record (make_run_record, plus the campaign's labels), checked field by
// field as it is read, so that a hand-edited or foreign line fails at its reader with its file and
// line instead of being read as a wrong number ("best_cost": "abc" as +inf) or reaching gnuplot.
//
// Only the fields a reader uses are checked, each only when present (a record of an older Columba
// may lack some) except best_cost, which every run record has: the labels and run index, the
// costs, counts and times (never negative), the trace, the stages, and the vertices of a
// reported path.

#include <nlohmann/json.hpp>
#include <string>

namespace columba::campaign {

// Throws a usage error "WHERE: \"KEY\" must be ..., got VALUE" for the first malformed field.
void check_record(const nlohmann::json& record, const std::string& where);

}  // namespace columba::campaign
