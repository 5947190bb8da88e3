#pragma once
// What a campaign table says about one problem, in short sentences built from its numbers, for a
// results page (`columba report`): which pipeline has the lowest mean and the lowest median cost,
// which pipelines differ from the reference after Holm's correction (and in which direction),
// the feasibility rates, the pipeline closest to the best known cost, and the fastest one.
// Nothing is judged that the table does not hold: a sentence whose numbers are missing (no
// feasibility report, a single pipeline) is left out or says why there is nothing to compare.

#include <string>
#include <vector>

#include "columba/campaign/table.hpp"

namespace columba::campaign {

// The significance level the sentences use for the Holm-corrected p-values.
inline constexpr double kSignificanceLevel = 0.05;

// The sentences for `problem` (a label of table.problems), each a full sentence ending in a full
// stop. An unknown problem is a usage error.
std::vector<std::string> findings(const CampaignTable& table, const std::string& problem,
                                  double significance = kSignificanceLevel);

}  // namespace columba::campaign
