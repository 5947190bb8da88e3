#pragma once
// The problem the solver of an ask/tell run sees: the given problem's name, bounds and
// constraint layout, with values that come from the caller through the handoff. It has a batch
// form, so that a population is one request. It keeps the values told for every point, so that
// the run's record reports its best point as a run on the problem itself would.

#include <string>
#include <unordered_map>

#include "columba/batch_form.hpp"
#include "columba/problem.hpp"
#include "fitness_layout.hpp"
#include "handoff.hpp"

namespace columba::python {

class AskedProblem final : public Problem, public BatchForm {
 public:
  AskedProblem(const Problem& given, FitnessLayout layout, Handoff& handoff);

  std::string name() const override { return name_; }
  std::string extra_info() const override { return extra_info_; }
  const Bounds& bounds() const override { return bounds_; }
  const FitnessLayout& layout() const { return layout_; }

  double evaluate(ConstVectorRef x) const override;
  bool has_constraints() const override { return layout_.constrained(); }
  Eigen::Index constraint_count() const override { return layout_.constraint_count(); }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef constraints) const override;
  // The report of a point told before (fitness_layout.hpp); {"cost": null} for any other.
  nlohmann::json report(ConstVectorRef x) const override;

  void evaluate_batch(Eigen::Ref<const Population> points, VectorRef costs) const override;
  void evaluate_constrained_batch(Eigen::Ref<const Population> points, VectorRef objectives,
                                  VectorRef costs,
                                  Eigen::Ref<Eigen::MatrixXd> constraints) const override;

 private:
  // The values told for the columns of points (layout().size() x N), kept for report().
  Eigen::MatrixXd told(Eigen::Ref<const Population> points) const;

  std::string name_;
  std::string extra_info_;
  Bounds bounds_;
  FitnessLayout layout_;
  Handoff& handoff_;
  mutable std::unordered_map<std::string, Vector> values_;  // by the point's bytes
};

}  // namespace columba::python
