#pragma once
// The fleet's cost and constrained form over a selection of its vehicles (docs/spec.md §5.3):
// the joint problem selects every vehicle; a planner's sub-problem frees one vehicle and holds
// the vehicles planned before it fixed in the air, so that it plans against their flights.
//
//   active  the vehicle flies: its trajectory enters the separation and arrival rows
//   free    its block is a decision variable (a free vehicle is active)
//
// Columns: the free vehicles' blocks in vehicle order. Cost: Σ over free vehicles of J_k
// (uav_path's cost, to the bit) + μ·Σ max(0, row) over the rows of every pair of active vehicles
// with at least one free. Constrained form: f = Σ_free f_k (uav_path's objective); g = each free
// vehicle's uav_path rows (order rows included), then every such pair's rows (interactions.hpp).
// A screened selection (Selection::sampled) drops the separation rows of the pairs it names,
// from the cost and the rows alike.

#include <memory>
#include <vector>

#include "columba/problem.hpp"
#include "fleet_model.hpp"
#include "interactions.hpp"

namespace columba::fleet {

struct Selection {
  std::vector<bool> active, free;
  // Pair screening, for a planner: K·K flags, [i·K + j] (i < j) true when the pair carries its
  // separation rows; a pair without them keeps only its arrival rows (none with free arrival).
  // Empty: every pair carries them, as the problem itself does (docs/spec.md §5.5).
  std::vector<bool> sampled;
  static Selection all(int vehicles);
};

class FleetForm {
 public:
  // fixed: a whole fleet's decision vector, which holds the blocks of the vehicles not free.
  FleetForm(std::shared_ptr<const FleetModel> model, Selection selection, Vector fixed);

  const FleetModel& model() const { return *model_; }
  const Selection& selection() const { return selection_; }
  const Vector& fixed() const { return fixed_; }
  int dimension() const { return dimension_; }
  int constraint_count() const { return constraint_count_; }
  const std::vector<int>& free_vehicles() const { return free_; }
  // The first column of vehicle k's block in this form's decision vector (−1: not free).
  int column_of(int k) const { return columns_[static_cast<std::size_t>(k)]; }
  const std::vector<VehiclePair>& pairs() const { return pairs_; }

  // The whole fleet's vector: fixed, with x's blocks in the free vehicles' places.
  Vector expand(ConstVectorRef x) const;
  void expand_into(ConstVectorRef x, Vector& full) const;

  double cost(ConstVectorRef x) const;
  double cost_and_gradient(ConstVectorRef x, VectorRef gradient) const;
  ConstrainedValue constrained(ConstVectorRef x, VectorRef g, double* objective_gradient,
                               double* jacobian) const;
  std::vector<JacobianEntry> jacobian_structure() const;
  ConstrainedValue constrained_sparse(ConstVectorRef x, VectorRef g, VectorRef objective_gradient,
                                      VectorRef values) const;
  // Every free vehicle's waypoints sorted along its track (uav::sorted_along_track).
  Vector canonical_point(ConstVectorRef x) const;

 private:
  std::shared_ptr<const FleetModel> model_;
  Selection selection_;
  Vector fixed_;
  std::vector<int> free_, columns_;
  std::vector<VehiclePair> pairs_;
  std::vector<int> vehicle_rows_;  // first row of each free vehicle's uav rows (by free index)
  int interaction_row_ = 0;        // first row of the pairs' rows
  // Where each free vehicle's entries of the sparse Jacobian begin, then the pairs' entries.
  std::vector<std::ptrdiff_t> vehicle_values_;
  std::ptrdiff_t interaction_values_ = 0;
  int dimension_ = 0, constraint_count_ = 0;
};

}  // namespace columba::fleet
