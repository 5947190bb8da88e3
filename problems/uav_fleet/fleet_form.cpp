#include "fleet_form.hpp"

#include <algorithm>
#include <stdexcept>

#include "constraints.hpp"
#include "cost.hpp"
#include "gradient.hpp"

namespace columba::fleet {

namespace {

// One evaluation's scratch, per thread, shared by every form (each call fills what it reads).
struct FleetScratch {
  Vector full;
  std::vector<Trajectory> trajectories;
  PairScratch pair;
  std::vector<double> vehicle_jacobian;
  std::vector<double> row_i, row_j;
};

FleetScratch& fleet_scratch() {
  thread_local FleetScratch scratch;
  return scratch;
}

const uav::Model& vehicle(const FleetModel& m, int k) {
  return m.vehicles[static_cast<std::size_t>(k)];
}

}  // namespace

Selection Selection::all(int vehicles) {
  return {std::vector<bool>(static_cast<std::size_t>(vehicles), true),
          std::vector<bool>(static_cast<std::size_t>(vehicles), true),
          {}};
}

FleetForm::FleetForm(std::shared_ptr<const FleetModel> model, Selection selection, Vector fixed)
    : model_(std::move(model)), selection_(std::move(selection)), fixed_(std::move(fixed)) {
  const FleetModel& m = *model_;
  const int vehicles = m.vehicle_count();
  if (!selection_.sampled.empty() &&
      selection_.sampled.size() != static_cast<std::size_t>(vehicles) * vehicles)
    throw std::logic_error("FleetForm: Selection::sampled must hold K·K flags");
  columns_.assign(static_cast<std::size_t>(vehicles), -1);
  for (int k = 0; k < vehicles; ++k) {
    if (!selection_.free[static_cast<std::size_t>(k)]) continue;
    free_.push_back(k);
    columns_[static_cast<std::size_t>(k)] = dimension_;
    vehicle_rows_.push_back(constraint_count_);
    vehicle_values_.push_back(interaction_values_);
    dimension_ += m.block_size(k);
    constraint_count_ += uav::constraint_count(vehicle(m, k), true);
    interaction_values_ +=
        static_cast<std::ptrdiff_t>(uav::jacobian_structure(vehicle(m, k), true).size());
  }
  interaction_row_ = constraint_count_;
  for (int i = 0; i < vehicles; ++i)
    for (int j = i + 1; j < vehicles; ++j) {
      const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
      if (!selection_.active[a] || !selection_.active[b] ||
          !(selection_.free[a] || selection_.free[b]))
        continue;
      const bool sampled =
          selection_.sampled.empty() ||
          selection_.sampled[static_cast<std::size_t>(i) * static_cast<std::size_t>(vehicles) + b];
      const VehiclePair pair{i, j, sampled};
      const int rows = m.pair_rows() - first_row(m, pair);
      if (rows == 0) continue;
      pairs_.push_back(pair);
      constraint_count_ += rows;
    }
}

void FleetForm::expand_into(ConstVectorRef x, Vector& full) const {
  full = fixed_;
  for (const int k : free_)
    full.segment(model_->offsets[static_cast<std::size_t>(k)], model_->block_size(k)) =
        x.segment(column_of(k), model_->block_size(k));
}

Vector FleetForm::expand(ConstVectorRef x) const {
  Vector full;
  expand_into(x, full);
  return full;
}

namespace {

void place_active(const FleetForm& form, const Vector& full, FleetScratch& s) {
  const FleetModel& m = form.model();
  s.trajectories.resize(static_cast<std::size_t>(m.vehicle_count()));
  for (int k = 0; k < m.vehicle_count(); ++k)
    if (form.selection().active[static_cast<std::size_t>(k)])
      place(vehicle(m, k), full.data() + m.offsets[static_cast<std::size_t>(k)],
            s.trajectories[static_cast<std::size_t>(k)]);
}

// x's entries of vehicle k (its block), or null when k is not free.
double* block_of(const FleetForm& form, double* x, int k) {
  return x == nullptr || form.column_of(k) < 0 ? nullptr : x + form.column_of(k);
}

// μ·Σ max(0, row) over the pairs' rows; with gradient, adds its gradient too.
double interaction_penalty(const FleetForm& form, FleetScratch& s, double* gradient) {
  const FleetModel& m = form.model();
  double violation = 0;
  for (const VehiclePair& pair : form.pairs())
    for (int r = first_row(m, pair); r < m.pair_rows(); ++r) {
      const double row = pair_row(m, s.trajectories, pair, r, 0.0, nullptr, nullptr, s.pair);
      if (!(row > 0)) continue;
      violation += row;
      if (gradient != nullptr)
        pair_row(m, s.trajectories, pair, r, m.penalty, block_of(form, gradient, pair.i),
                 block_of(form, gradient, pair.j), s.pair);
    }
  return m.penalty * violation;
}

}  // namespace

double FleetForm::cost(ConstVectorRef x) const {
  FleetScratch& s = fleet_scratch();
  expand_into(x, s.full);
  double total = 0;
  for (const int k : free_)
    total += uav::cost(vehicle(*model_, k),
                       s.full.data() + model_->offsets[static_cast<std::size_t>(k)]);
  if (pairs_.empty()) return total;
  place_active(*this, s.full, s);
  return total + interaction_penalty(*this, s, nullptr);
}

double FleetForm::cost_and_gradient(ConstVectorRef x, VectorRef gradient) const {
  FleetScratch& s = fleet_scratch();
  expand_into(x, s.full);
  double total = 0;
  for (const int k : free_) {
    const uav::Model& vk = vehicle(*model_, k);
    double* block = gradient.data() + column_of(k);
    total += uav::cost_and_gradient(
        vk, s.full.data() + model_->offsets[static_cast<std::size_t>(k)], block);
    block[vk.dimension()] = 0.0;
  }
  if (pairs_.empty()) return total;
  place_active(*this, s.full, s);
  return total + interaction_penalty(*this, s, gradient.data());
}

namespace {

// Each free vehicle's uav_path rows into g (and ∇f, and the rows' Jacobian into the fleet's
// dense one when not null); returns Σ f_k and Σ J_k.
ConstrainedValue vehicle_rows_dense(const FleetForm& form, const std::vector<int>& first_rows,
                                    FleetScratch& s, double* g, double* objective_gradient,
                                    double* jacobian) {
  const FleetModel& m = form.model();
  ConstrainedValue sum;
  for (std::size_t f = 0; f < form.free_vehicles().size(); ++f) {
    const int k = form.free_vehicles()[f];
    const uav::Model& vk = vehicle(m, k);
    const int rows = uav::constraint_count(vk, true), columns = vk.dimension();
    if (jacobian != nullptr) s.vehicle_jacobian.resize(static_cast<std::size_t>(rows) * columns);
    double* og = block_of(form, objective_gradient, k);
    const ConstrainedValue value = uav::evaluate_constrained(
        vk, s.full.data() + m.offsets[static_cast<std::size_t>(k)], true, g + first_rows[f], og,
        jacobian != nullptr ? s.vehicle_jacobian.data() : nullptr);
    if (og != nullptr) og[columns] = 0.0;
    sum.objective += value.objective;
    sum.cost += value.cost;
    if (jacobian == nullptr) continue;
    for (int r = 0; r < rows; ++r)
      std::copy_n(s.vehicle_jacobian.data() + static_cast<std::ptrdiff_t>(r) * columns, columns,
                  jacobian + static_cast<std::ptrdiff_t>(first_rows[f] + r) * form.dimension() +
                      form.column_of(k));
  }
  return sum;
}

}  // namespace

ConstrainedValue FleetForm::constrained(ConstVectorRef x, VectorRef g, double* objective_gradient,
                                        double* jacobian) const {
  FleetScratch& s = fleet_scratch();
  expand_into(x, s.full);
  if (jacobian != nullptr)
    std::fill_n(jacobian, static_cast<std::ptrdiff_t>(constraint_count_) * dimension_, 0.0);
  ConstrainedValue value =
      vehicle_rows_dense(*this, vehicle_rows_, s, g.data(), objective_gradient, jacobian);
  if (pairs_.empty()) return value;
  place_active(*this, s.full, s);
  const FleetModel& m = *model_;
  double violation = 0;
  int row = interaction_row_;
  for (const VehiclePair& pair : pairs_)
    for (int r = first_row(m, pair); r < m.pair_rows(); ++r, ++row) {
      double* jac_row =
          jacobian == nullptr ? nullptr : jacobian + static_cast<std::ptrdiff_t>(row) * dimension_;
      g[row] = pair_row(m, s.trajectories, pair, r, jac_row == nullptr ? 0.0 : 1.0,
                        block_of(*this, jac_row, pair.i), block_of(*this, jac_row, pair.j), s.pair);
      violation += std::max(g[row], 0.0);
    }
  value.cost += m.penalty * violation;
  return value;
}

std::vector<JacobianEntry> FleetForm::jacobian_structure() const {
  std::vector<JacobianEntry> structure;
  for (std::size_t f = 0; f < free_.size(); ++f) {
    const int k = free_[f];
    for (const JacobianEntry& e : uav::jacobian_structure(vehicle(*model_, k), true))
      structure.push_back({e.row + vehicle_rows_[f], e.column + column_of(k)});
  }
  Eigen::Index row = interaction_row_;
  for (const VehiclePair& pair : pairs_)
    for (int r = first_row(*model_, pair); r < model_->pair_rows(); ++r, ++row)
      for (const int k : {pair.i, pair.j})
        if (column_of(k) >= 0)
          for (int c = 0; c < model_->block_size(k); ++c)
            structure.push_back({row, column_of(k) + c});
  return structure;
}

ConstrainedValue FleetForm::constrained_sparse(ConstVectorRef x, VectorRef g,
                                               VectorRef objective_gradient,
                                               VectorRef values) const {
  FleetScratch& s = fleet_scratch();
  expand_into(x, s.full);
  const FleetModel& m = *model_;
  ConstrainedValue value;
  for (std::size_t f = 0; f < free_.size(); ++f) {
    const int k = free_[f];
    const uav::Model& vk = vehicle(m, k);
    double* og = objective_gradient.data() + column_of(k);
    const ConstrainedValue part = uav::evaluate_constrained_sparse(
        vk, s.full.data() + m.offsets[static_cast<std::size_t>(k)], true,
        g.data() + vehicle_rows_[f], og, values.data() + vehicle_values_[f]);
    og[vk.dimension()] = 0.0;
    value.objective += part.objective;
    value.cost += part.cost;
  }
  if (pairs_.empty()) return value;
  place_active(*this, s.full, s);
  double violation = 0;
  int row = interaction_row_;
  std::ptrdiff_t next = interaction_values_;
  for (const VehiclePair& pair : pairs_) {
    const auto size_i = static_cast<std::size_t>(m.block_size(pair.i));
    const auto size_j = static_cast<std::size_t>(m.block_size(pair.j));
    const bool free_i = column_of(pair.i) >= 0, free_j = column_of(pair.j) >= 0;
    for (int r = first_row(m, pair); r < m.pair_rows(); ++r, ++row) {
      s.row_i.assign(size_i, 0.0);
      s.row_j.assign(size_j, 0.0);
      g[row] = pair_row(m, s.trajectories, pair, r, 1.0, free_i ? s.row_i.data() : nullptr,
                        free_j ? s.row_j.data() : nullptr, s.pair);
      violation += std::max(g[row], 0.0);
      if (free_i)
        next = std::copy(s.row_i.begin(), s.row_i.end(), values.data() + next) - values.data();
      if (free_j)
        next = std::copy(s.row_j.begin(), s.row_j.end(), values.data() + next) - values.data();
    }
  }
  value.cost += m.penalty * violation;
  return value;
}

Vector FleetForm::canonical_point(ConstVectorRef x) const {
  Vector sorted = x;
  for (const int k : free_) {
    const uav::Model& vk = vehicle(*model_, k);
    sorted.segment(column_of(k), vk.dimension()) =
        uav::sorted_along_track(vk, x.segment(column_of(k), vk.dimension()));
  }
  return sorted;
}

}  // namespace columba::fleet
