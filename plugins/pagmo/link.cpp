#include "link.hpp"

#include <algorithm>

namespace columba::pagmo {

namespace pg = ::pagmo;

Link::Link(const Problem& problem, Context& context, bool constrained)
    : problem_(problem),
      context_(context),
      constrained_(constrained),
      point_(problem.dimension()),
      constraints_(constrained ? problem.constraint_count() : 0) {}

// Everything the evaluator or the problem throws is kept and replaced by an Interrupt, so that
// pagmo, which may add context to or swallow exceptions in places, only ever sees our marker.
template <class F>
pg::vector_double Link::guarded(F&& f) {
  try {
    return f();
  } catch (const Interrupt&) {
    throw;
  } catch (...) {
    fault_ = std::current_exception();
    throw Interrupt{};
  }
}

void Link::before_evaluating() {
  if (!context_.next_iteration_allowed()) throw Interrupt{};
}

void Link::counted(std::int64_t evaluations) {
  evaluated_ += evaluations;
  if (stride_ == 0) return;
  since_row_ += evaluations;
  while (since_row_ >= stride_) {
    since_row_ -= stride_;
    context_.end_iteration(population_);
  }
}

void Link::start_rows(std::int64_t stride, std::int64_t population) {
  stride_ = std::max<std::int64_t>(stride, 1);
  population_ = population;
  rows_start_ = evaluated_;
  since_row_ = 0;
}

void Link::close_rows() {
  if (stride_ != 0 && since_row_ > 0) context_.end_iteration(population_);
  since_row_ = 0;
}

pg::vector_double Link::fitness(const pg::vector_double& x) {
  return guarded([&] {
    before_evaluating();
    std::copy(x.begin(), x.end(), point_.data());
    Evaluator& evaluator = context_.evaluator();
    pg::vector_double f;
    if (constrained_) {
      const ConstrainedValue value = evaluator.evaluate_constrained(point_, constraints_);
      f.reserve(1 + static_cast<std::size_t>(constraints_.size()));
      f.push_back(value.objective);
      f.insert(f.end(), constraints_.data(), constraints_.data() + constraints_.size());
    } else {
      f.push_back(evaluator.evaluate(point_));
    }
    counted(1);
    return f;
  });
}

// Unconstrained: the whole batch in one evaluate_batch (on the thread pool; columns past the
// budget come back +inf and the next call interrupts). Constrained: pagmo needs every g_i, which
// the evaluator's constrained batch sums into one violation, so the points go one at a time.
pg::vector_double Link::batch_fitness(const pg::vector_double& xs) {
  const auto dimension = problem_.dimension();
  const auto count = static_cast<Eigen::Index>(xs.size()) / dimension;
  if (constrained_) {
    pg::vector_double all;
    pg::vector_double x(static_cast<std::size_t>(dimension));
    for (Eigen::Index j = 0; j < count; ++j) {
      std::copy_n(xs.begin() + j * dimension, dimension, x.begin());
      const pg::vector_double f = fitness(x);
      all.insert(all.end(), f.begin(), f.end());
    }
    return all;
  }
  return guarded([&] {
    before_evaluating();
    const Population population = Eigen::Map<const Population>(xs.data(), dimension, count);
    Vector costs(count);
    context_.evaluator().evaluate_batch(population, costs);
    counted(count);
    return pg::vector_double(costs.data(), costs.data() + count);
  });
}

std::pair<pg::vector_double, pg::vector_double> Udp::get_bounds() const {
  const Bounds& bounds = link_->problem().bounds();
  return {pg::vector_double(bounds.lower.data(), bounds.lower.data() + bounds.lower.size()),
          pg::vector_double(bounds.upper.data(), bounds.upper.data() + bounds.upper.size())};
}

pg::vector_double::size_type Udp::get_nic() const {
  return link_->constrained()
             ? static_cast<pg::vector_double::size_type>(link_->problem().constraint_count())
             : 0;
}

pg::vector_double Bfe::operator()(const pg::problem& problem, const pg::vector_double& xs) const {
  if (const Udp* ours = problem.extract<Udp>()) return ours->link()->batch_fitness(xs);
  const auto dimension = problem.get_nx();
  pg::vector_double all, x(dimension);
  for (std::size_t k = 0; k < xs.size(); k += dimension) {
    std::copy_n(xs.begin() + static_cast<std::ptrdiff_t>(k), dimension, x.begin());
    const pg::vector_double f = problem.fitness(x);
    all.insert(all.end(), f.begin(), f.end());
  }
  return all;
}

}  // namespace columba::pagmo
