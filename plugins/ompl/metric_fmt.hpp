#pragma once
// OMPL's FMT* with its neighbours found by the state space's metric, as every other planner here
// finds them, instead of by the optimisation objective.
//
// Why. OMPL 1.5.2's FMT uses the objective's motion cost as the distance of its nearest-neighbour
// structure (FMT::distanceFunction returns opt_->motionCost(a, b)), and that structure, a GNAT,
// is only correct for a metric. The problem's decomposed cost (planning.hpp) is not one: its
// motionCost(a, a) is vertex_cost(a) plus the segment terms of a zero-length segment (uav_path's
// altitude term), so a state can be nearer to another than to itself, and the cost is neither
// symmetric nor bound by the triangle inequality. GNAT's split then keeps a pivot both as a
// child's pivot and in a sibling's data (GreedyKCenters' pivot is not its own nearest centre),
// so list() returns that motion twice and FMT::freeMemory() frees its state twice: the segfault
// in ~FMT on the raster scenario. Even without the double free, the pruning by the triangle
// inequality would return wrong neighbourhoods, and FMT's saveNeighborhood() drops the first
// neighbour on the assumption that it is the state itself (distance 0).
//
// With the state space's distance (Euclidean here), the neighbourhoods are those FMT* is defined
// with (the radius it computes is a length), the structure is exact, and the march still ranks
// and connects by the objective's cost, like RRT* and the others do. Under objective=length the
// two distances are the same function, so this is OMPL's FMT unchanged.

#include <ompl/geometric/planners/fmt/FMT.h>

namespace columba::ompl {

class MetricFmt final : public ::ompl::geometric::FMT {
 public:
  using FMT::FMT;

  void setup() override {
    FMT::setup();
    if (!nn_) return;  // no problem definition yet: FMT defers its setup
    nn_->setDistanceFunction([this](const Motion* a, const Motion* b) {
      return si_->distance(a->getState(), b->getState());
    });
  }
};

}  // namespace columba::ompl
