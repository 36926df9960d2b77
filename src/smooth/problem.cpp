#include "dqsd/smooth/problem.hpp"

#include <stdexcept>

#include "dqsd/plan/planner_registry.hpp"

namespace dqsd::smooth {

std::vector<world::OptionProblem> validate(const Problem& p) {
  std::vector<world::OptionProblem> out = plan::validate(static_cast<const plan::Problem&>(p));
  const std::vector<world::OptionProblem> smoothing = validate(p.smoothing);
  out.insert(out.end(), smoothing.begin(), smoothing.end());
  return out;
}

std::vector<world::OptionProblem> scenario_problems(const Problem& p) {
  std::vector<world::OptionProblem> out = validate(p);
  if (std::optional<world::OptionProblem> name = plan::planner_name_problem(p.planner))
    out.push_back(std::move(*name));
  return out;
}

void require_valid(const Problem& p) {
  const std::vector<world::OptionProblem> problems = validate(p);
  if (!problems.empty()) throw std::invalid_argument(world::problems_text(p, problems));
}

}  // namespace dqsd::smooth
