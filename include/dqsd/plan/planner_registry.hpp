#pragma once
// Every planner the library runs, in one table: the names accepted by PlannerOptions::name, the
// CLI's --planner and the benchmark's --planners. Two kinds: the DQSD planners (an OMPL control
// planner with the Nomoto propagator, the closed loop of orders and the DQSD objective; run by
// plan::Planner, which makes each from its id) and the benchmark's baselines (plan/baselines.hpp).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dqsd/plan/problem.hpp"
#include "dqsd/world/validation.hpp"

namespace dqsd::plan {

enum class PlannerId { sst, rrt, kpiece, est, pdst, rrtstar_dubins, grid_astar };
enum class PlannerKind { dqsd, baseline };

struct PlannerInfo {
  PlannerId id;
  const char* name;  ///< as written in files and on the command line
  PlannerKind kind;
  /// Whether the search itself minimises the DQSD objective (OMPL's SST); the others find a
  /// feasible route per pass, and the anytime restarts rank the passes by the objective.
  bool uses_objective;
  const char* description;  ///< one line, with its source
  /// Its name in an OMPL benchmark log (ompl::tools::Benchmark's "control_" or "geometric_"
  /// prefix; a DQSD planner's variants add their suffix, "control_sst-rudder").
  const char* log_name;
};

/// The table, DQSD planners first (in the order of the benchmark's default).
const std::vector<PlannerInfo>& planner_registry();

/// The entry named `name`, or nullptr.
const PlannerInfo* find_planner(std::string_view name);

/// The names of one kind, in table order.
std::vector<std::string> planner_names(PlannerKind kind);

/// The names of one kind for a message: "sst, rrt, kpiece, est, pdst".
std::string planner_list(PlannerKind kind);

/// A planner.name that is not one of the DQSD planners (an empty one is validate's problem).
std::optional<world::OptionProblem> planner_name_problem(const PlannerOptions& o);

/// Every problem of a problem for plan::Planner: plan::validate's, and planner_name_problem. The
/// Planner refuses an in-memory problem with them; the scenario reader reports them (and the
/// smoother's, smooth::scenario_problems) with their lines.
std::vector<world::OptionProblem> scenario_problems(const Problem& sc);

/// Throws std::invalid_argument listing every problem of scenario_problems(sc), if any.
void require_plannable(const Problem& sc);

}  // namespace dqsd::plan
