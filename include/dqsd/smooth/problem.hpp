#pragma once
// What a scenario file holds (io/scenario_file.hpp): a planning problem (plan::Problem: the
// situation, the planner's and the COLREGs options) and the smoother's options.
#include <vector>

#include "dqsd/plan/problem.hpp"
#include "dqsd/smooth/options.hpp"
#include "dqsd/world/validation.hpp"

namespace dqsd::smooth {

struct Problem : plan::Problem {
  SmoothingOptions smoothing;
};

/// Every problem of the problem, in the file's order: plan::validate's (the situation, the
/// planner's and the COLREGs options), then the smoother's options.
std::vector<world::OptionProblem> validate(const Problem& p);

/// validate's problems and a planner.name that is not one of the DQSD planners: every problem of
/// a scenario file's values (what the scenario reader reports with their lines).
std::vector<world::OptionProblem> scenario_problems(const Problem& p);

/// Throws std::invalid_argument listing every problem of validate(p), if any.
void require_valid(const Problem& p);

}  // namespace dqsd::smooth
