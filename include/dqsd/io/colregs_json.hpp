#pragma once
// The COLREGs evaluation as JSON, written by `dqsd colregs`, `dqsd plan --json`, `dqsd simulate
// --json` and the browser replay (io/route_replay): one entry per target and the compliance
// summary. The one place these field names are spelled (docs/colregs.md lists them). Header-only on
// nlohmann_json, which the installed package already requires.
#include <cmath>
#include <nlohmann/json.hpp>

#include "dqsd/colregs/evaluation.hpp"

namespace dqsd::io {

/// One target's verdict, its reasons and the encounter as classified.
inline nlohmann::ordered_json target_evaluation_json(const colregs::TargetEvaluation& t) {
  nlohmann::ordered_json reasons = nlohmann::ordered_json::array();
  for (const colregs::Check& c : t.reasons)
    reasons.push_back({{"check", c.check}, {"detail", c.detail}});
  const world::Encounter& e = t.encounter;
  nlohmann::ordered_json j;
  j["target"] = t.target;
  j["situation"] = world::to_string(e.situation);
  j["own_role"] = world::to_string(world::role_of(e.situation));
  j["rules"] = t.rules;
  j["dcpa_m"] = t.dcpa_m;
  j["tcpa_s"] = t.tcpa_s;
  if (t.safe_distance_m > 0.0) j["safe_distance_m"] = t.safe_distance_m;
  j["verdict"] = colregs::to_string(t.verdict);
  j["reasons"] = reasons;
  j["notes"] = t.notes;
  if (e.in_range) {
    j["activation_time_s"] = e.t_activation_s;
    j["relative_bearing_deg"] = units::to_deg(e.relative_bearing_rad);
    j["aspect_deg"] = units::to_deg(e.aspect_rad);
    j["predicted_dcpa_m"] = e.predicted_dcpa_m;
    j["predicted_tcpa_s"] = e.predicted_tcpa_s;
  }
  return j;
}

/// The whole evaluation: {"targets": [...], "colregs_compliance", "violations", "least_dcpa_m",
/// "traffic_separation": [rule 10 faults of the route], "rule_10a": [its intervals]}.
inline nlohmann::ordered_json colregs_json(const colregs::Evaluation& ev) {
  nlohmann::ordered_json targets = nlohmann::ordered_json::array();
  for (const colregs::TargetEvaluation& t : ev.targets)
    targets.push_back(target_evaluation_json(t));
  nlohmann::ordered_json out;
  out["targets"] = targets;
  out["colregs_compliance"] = ev.compliance ? nlohmann::json(*ev.compliance) : nlohmann::json();
  out["violations"] = ev.violations;
  out["least_dcpa_m"] = ev.least_dcpa_m ? nlohmann::json(*ev.least_dcpa_m) : nlohmann::json();
  nlohmann::ordered_json tss = nlohmann::ordered_json::array();
  for (const colregs::TrafficSeparationFault& f : ev.traffic_separation) {
    tss.push_back({{"check", f.check},
                   {"rule", f.rule},
                   {"area", f.area_id},
                   {"t_s", f.t_s},
                   {"duration_s", f.duration_s},
                   {"detail", f.detail}});
  }
  out["traffic_separation"] = tss;
  nlohmann::ordered_json excused = nlohmann::ordered_json::array();
  for (const colregs::ExcusedInterval& x : ev.rule_10a) {
    excused.push_back(
        {{"target", x.target},
         {"from_s", x.from_s},
         {"to_s", std::isfinite(x.to_s) ? nlohmann::json(x.to_s) : nlohmann::json()}});
  }
  out["rule_10a"] = excused;
  return out;
}

}  // namespace dqsd::io
