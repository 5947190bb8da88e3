#pragma once
// Pipelines: a global solver followed by local refiners, each stage starting from the previous
// stage's best point, written "aoqpio -> nlopt:LN_BOBYQA -> ceres:lm" or as JSON (the forms are
// in columba/pipeline_spec.hpp). The result is never worse than any stage's input: a stage that
// makes things worse is recorded but its point is not kept.
//
// Each stage after the first starts from the previous stage's best point (a global solver puts it
// in its population, a local one refines it). A stage with "starts": k (JSON) or
// `--solver-opt N.starts=k` (command line) is given the previous stage's candidates
// (Result::candidates) after it and refines each of the first k of those start points in turn,
// within the stage's budget (each start gets an equal share of what is left), keeping the best;
// the other answers become its candidates.
//
// Budgets: the pipeline's total (--budget-evals, --budget-seconds, or "budget" at the top of the
// JSON form) caps the sum of the stages; a stage's own "budget" caps that stage within what is
// left, so {"stages": [{"solver": "lattice", "budget": {"evaluations": 20000}}, "nlopt:LD_SLSQP"],
// "budget": {"evaluations": 60000}} leaves the refiner at least 40 000. Wall time is shared out
// so that no stage is starved (stage_budget, columba/pipeline_run.hpp).
//
// The specification (the text and JSON forms, per-stage options) is columba/pipeline_spec.hpp,
// the run (run_pipeline and its per-stage results) columba/pipeline_run.hpp; this header
// includes both.

#include "columba/pipeline_run.hpp"
#include "columba/pipeline_spec.hpp"
