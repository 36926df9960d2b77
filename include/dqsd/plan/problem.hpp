#pragma once
// A planning problem: the situation (world::Scenario) and how plan/ solves it, the planner's and
// the COLREGs options. Each solving layer adds its own options by inheritance (docs/design.md
// §3): smooth::Problem adds the smoother's, and is what a scenario file holds.
#include <vector>

#include "dqsd/colregs/options.hpp"
#include "dqsd/plan/options.hpp"
#include "dqsd/world/scenario.hpp"
#include "dqsd/world/validation.hpp"

namespace dqsd::plan {

/// A function that takes a world::World for the situation (the planner's world holds the
/// scenario with the encounters it classified) takes the Problem for its options only.
struct Problem : world::Scenario {
  PlannerOptions planner;
  colregs::ColregsOptions colregs;
};

/// Every problem of the problem, in the file's order: the situation's (world::validate), then the
/// planner's and the COLREGs options'. The planner's name against the planners:
/// plan::scenario_problems (plan/planner_registry.hpp).
std::vector<world::OptionProblem> validate(const Problem& p);

}  // namespace dqsd::plan
