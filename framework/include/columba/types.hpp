#pragma once
// Vocabulary types shared by every header.

#include <Eigen/Core>

namespace columba {

using Vector = Eigen::VectorXd;
// A population: one column per individual, one row per decision variable (D x N).
using Population = Eigen::MatrixXd;
// Read-only view of a point, accepting a Vector, a column of a Population or a mapped buffer.
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
using VectorRef = Eigen::Ref<Eigen::VectorXd>;

}  // namespace columba
