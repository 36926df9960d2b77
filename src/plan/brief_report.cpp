#include <optional>
#include <sstream>
#include <string_view>

#include "dqsd/plan/planner.hpp"

namespace dqsd::plan {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::exact:
      return "exact";
    case PlanStatus::approximate:
      return "approximate";
    case PlanStatus::no_solution:
      return "no_solution";
    case PlanStatus::unreachable:
      return "unreachable";
    case PlanStatus::failed_check:
      return "failed_check";
  }
  return "unknown";
}

std::optional<PlanStatus> plan_status_from_string(std::string_view text) {
  for (const PlanStatus s : {PlanStatus::exact, PlanStatus::approximate, PlanStatus::no_solution,
                             PlanStatus::unreachable, PlanStatus::failed_check}) {
    if (text == to_string(s)) return s;
  }
  return std::nullopt;
}

std::string colregs_brief(const colregs::Evaluation& ev) {
  std::ostringstream o;
  if (!ev.compliance) {
    o << "no encounter judged";
  } else {
    int judged = 0;
    for (const auto& t : ev.targets)
      judged += t.verdict != colregs::Verdict::not_applicable ? 1 : 0;
    o << "compliance " << *ev.compliance << " (" << judged << " judged, " << ev.violations
      << " violations)";
  }
  if (ev.least_dcpa_m) o << ", least DCPA " << *ev.least_dcpa_m << " m";
  if (!ev.traffic_separation.empty()) {
    o << "; rule 10:";
    for (const auto& f : ev.traffic_separation) o << " " << f.check << " (" << f.area_id << ")";
  }
  return o.str();
}

std::string brief_report(const PlanResult& r) {
  std::ostringstream o;
  o << to_string(r.status) << " (" << r.planner << ", seed " << r.seed << ", " << r.planning_time_s
    << " s)\n";
  if (!r.trajectory.empty()) {
    o << "  " << r.length_m << " m in " << r.duration_s << " s, cost " << r.cost
      << ", min clearance " << r.min_clearance_m << " m, max intrusion degree "
      << r.max_intrusion_degree << "\n";
    o << "  COLREGs: " << colregs_brief(r.colregs) << "\n";
  }
  return o.str();
}

}  // namespace dqsd::plan
