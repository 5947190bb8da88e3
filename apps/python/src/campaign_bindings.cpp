// Campaigns from Python: _table() is `columba table`'s statistics as rows of numbers, and
// _cli_path() the columba program beside this libcolumba, which columba.bench() runs (the CLI's
// runner, resumable, with its progress bar).

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "columba/campaign/results.hpp"
#include "columba/campaign/table.hpp"
#include "columba/internal/sibling_library.hpp"

namespace columba::python {

namespace {

using campaign::Summary;

void add_summary(py::dict& row, const std::string& name, const Summary& summary) {
  row[py::str(name + "_mean")] = summary.mean;
  row[py::str(name + "_std")] = summary.std;
  row[py::str(name + "_median")] = summary.median;
  row[py::str(name + "_best")] = summary.best;
  row[py::str(name + "_worst")] = summary.worst;
}

py::dict row_dict(const campaign::TableRow& row, const std::string& reference) {
  py::dict out;
  out["problem"] = row.problem;
  out["pipeline"] = row.pipeline;
  out["reference"] = reference;
  out["runs"] = row.cost.count;
  add_summary(out, "cost", row.cost);
  add_summary(out, "seconds", row.seconds);
  add_summary(out, "evaluations", row.evaluations);
  if (row.path_length) add_summary(out, "path_length", *row.path_length);
  out["ratio_to_best"] = row.ratio_to_best;
  out["feasible_share"] = row.feasible_share;
  out["outside_cost_share"] = row.outside_cost_share;
  out["p"] = row.test ? py::object(py::float_(row.test->p)) : py::object(py::none());
  out["p_holm"] = row.p_holm;
  const auto& metrics = campaign::tested_report_metrics();
  for (std::size_t k = 0; k < metrics.size() && k < row.metrics.size(); ++k) {
    if (!row.metrics[k]) continue;
    add_summary(out, metrics[k].key, row.metrics[k]->summary);
    out[py::str(std::string("p_") + metrics[k].key + "_holm")] = row.metrics[k]->p_holm;
  }
  return out;
}

py::list table(const std::string& results, const std::string& reference) {
  const campaign::CampaignTable table =
      campaign::build_table(campaign::read_results(results), reference);
  py::list rows;
  for (const auto& row : table.rows) rows.append(row_dict(row, table.reference));
  return rows;
}

std::string cli_path() {
  return (framework_folder().parent_path() / "bin" / "columba").lexically_normal().string();
}

}  // namespace

void bind_campaign(py::module_& module) {
  module.def("_table", &table, py::arg("results"), py::arg("reference"),
             "`columba table`'s statistics, one dict per problem x pipeline");
  module.def("_cli_path", &cli_path, "The columba program of this installation");
}

}  // namespace columba::python
