#include "dqsd/plan/problem.hpp"

namespace dqsd::plan {

std::vector<world::OptionProblem> validate(const Problem& p) {
  std::vector<world::OptionProblem> out = world::validate(static_cast<const world::Scenario&>(p));
  for (const std::vector<world::OptionProblem>& section :
       {plan::validate(p.planner), colregs::validate(p.colregs)}) {
    out.insert(out.end(), section.begin(), section.end());
  }
  return out;
}

}  // namespace dqsd::plan
