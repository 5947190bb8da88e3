#include "asked_problem.hpp"

namespace columba::python {

namespace {

std::string key_of(ConstVectorRef x) {
  const Vector copy = x;
  return {reinterpret_cast<const char*>(copy.data()), copy.size() * sizeof(double)};
}

}  // namespace

AskedProblem::AskedProblem(const Problem& given, FitnessLayout layout, Handoff& handoff)
    : name_(given.name()),
      extra_info_(given.extra_info()),
      bounds_(given.bounds()),
      layout_(std::move(layout)),
      handoff_(handoff) {}

Eigen::MatrixXd AskedProblem::told(Eigen::Ref<const Population> points) const {
  Eigen::MatrixXd values = handoff_.request(points);
  for (Eigen::Index j = 0; j < points.cols(); ++j) values_[key_of(points.col(j))] = values.col(j);
  return values;
}

double AskedProblem::evaluate(ConstVectorRef x) const {
  const Population point = x;
  return layout_.cost(told(point).col(0));
}

ConstrainedValue AskedProblem::evaluate_constrained(ConstVectorRef x, VectorRef constraints) const {
  const Population point = x;
  const Vector values = told(point).col(0);
  layout_.constraints(values, constraints);
  return {values[0], layout_.cost(values)};
}

nlohmann::json AskedProblem::report(ConstVectorRef x) const {
  const auto found = values_.find(key_of(x));
  if (found == values_.end()) return {{"cost", nullptr}};
  return layout_.report(found->second);
}

void AskedProblem::evaluate_batch(Eigen::Ref<const Population> points, VectorRef costs) const {
  layout_.batch_costs(told(points), costs);
}

void AskedProblem::evaluate_constrained_batch(Eigen::Ref<const Population> points,
                                              VectorRef objectives, VectorRef costs,
                                              Eigen::Ref<Eigen::MatrixXd> constraints) const {
  layout_.batch_constrained(told(points), objectives, costs, constraints);
}

}  // namespace columba::python
