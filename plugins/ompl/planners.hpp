#pragma once
// The OMPL planners this plugin offers, one table row each: OMPL's class name, a summary, the
// class's page in OMPL's documentation, an allocator, and the planner's own parameters (the names
// of its ::ompl::base::ParamSet, with OMPL 1.5.2's defaults) that become the component's options.
//
// All are OMPL's asymptotically (near-)optimal geometric planners. Left out of the parameters on
// purpose: BIT*'s delay_rewiring_to_first_solution and use_strict_queue_ordering, which OMPL 1.5
// keeps as no-ops that only warn when set.

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <functional>
#include <string>
#include <vector>

#include "columba/options.hpp"

namespace columba::ompl {

// One parameter of a planner's ParamSet. Booleans are set as "1" / "0", numbers in full precision.
struct Parameter {
  std::string name;
  OptionType type = OptionType::real;  // integer, real or boolean
  double default_value = 0;            // a boolean's is 0 or 1
  Range range;
  std::string doc;
};

struct Planner {
  std::string name;     // OMPL's class name: "RRTstar"
  std::string summary;  // one line, without the link
  std::string page;     // the class's page, relative to https://ompl.kavrakilab.org/
  std::function<::ompl::base::PlannerPtr(const ::ompl::base::SpaceInformationPtr&)> allocate;
  std::vector<Parameter> parameters;

  std::string url() const { return "https://ompl.kavrakilab.org/" + page; }
};

const std::vector<Planner>& planners();

}  // namespace columba::ompl
