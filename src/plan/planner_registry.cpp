#include "dqsd/plan/planner_registry.hpp"

#include <stdexcept>

namespace dqsd::plan {

const std::vector<PlannerInfo>& planner_registry() {
  static const std::vector<PlannerInfo> table = {
      {PlannerId::sst, "sst", PlannerKind::dqsd, true,
       "Stable Sparse RRT (Li, Littlefield & Bekris 2016), OMPL's oc::SST", "control_sst"},
      {PlannerId::rrt, "rrt", PlannerKind::dqsd, false,
       "kinodynamic RRT (LaValle & Kuffner 2001), OMPL's oc::RRT, with directed expansion",
       "control_rrt"},
      {PlannerId::kpiece, "kpiece", PlannerKind::dqsd, false,
       "KPIECE (Sucan & Kavraki 2012), OMPL's oc::KPIECE1", "control_kpiece"},
      {PlannerId::est, "est", PlannerKind::dqsd, false,
       "Expansive Space Trees (Hsu, Latombe & Motwani 1999), OMPL's oc::EST", "control_est"},
      {PlannerId::pdst, "pdst", PlannerKind::dqsd, false,
       "Path-Directed Subdivision Trees (Ladd & Kavraki 2004), OMPL's oc::PDST", "control_pdst"},
      {PlannerId::rrtstar_dubins, "rrtstar-dubins", PlannerKind::baseline, false,
       "RRT* on Dubins curves with a fixed circular safety zone (baselines.hpp)",
       "geometric_RRTstar_Dubins"},
      {PlannerId::grid_astar, "grid-astar", PlannerKind::baseline, false,
       "A* on a grid with the obstacles inflated by a fixed distance (baselines.hpp)",
       "dqsd_grid_astar"},
  };
  return table;
}

const PlannerInfo* find_planner(std::string_view name) {
  for (const PlannerInfo& p : planner_registry()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

std::vector<std::string> planner_names(PlannerKind kind) {
  std::vector<std::string> out;
  for (const PlannerInfo& p : planner_registry()) {
    if (p.kind == kind) out.emplace_back(p.name);
  }
  return out;
}

std::string planner_list(PlannerKind kind) {
  std::string out;
  for (const std::string& n : planner_names(kind)) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::optional<world::OptionProblem> planner_name_problem(const PlannerOptions& o) {
  const PlannerInfo* info = find_planner(o.name);
  if (o.name.empty() || (info != nullptr && info->kind == PlannerKind::dqsd)) return std::nullopt;
  return world::OptionProblem{"planner.name", o.name,
                              "is not one of " + planner_list(PlannerKind::dqsd)};
}

std::vector<world::OptionProblem> scenario_problems(const Problem& sc) {
  std::vector<world::OptionProblem> out = validate(sc);
  if (std::optional<world::OptionProblem> name = planner_name_problem(sc.planner))
    out.push_back(std::move(*name));
  return out;
}

void require_plannable(const Problem& sc) {
  const std::vector<world::OptionProblem> problems = scenario_problems(sc);
  if (!problems.empty()) throw std::invalid_argument(world::problems_text(sc, problems));
}

}  // namespace dqsd::plan
