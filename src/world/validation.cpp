#include "dqsd/world/validation.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "dqsd/units.hpp"

namespace dqsd::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNm = units::kNauticalMile_m;
constexpr double kDeg = units::kDegree_rad;
constexpr double kMin = 60.0;

std::string number_text(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

}  // namespace

std::string to_string(const OptionProblem& p) {
  return p.key + " = " + p.value + ": " + p.problem;
}

std::optional<std::string> range_problem(double v, double lo, double hi, bool lo_open, bool whole) {
  if (!std::isfinite(v)) return std::string("must be finite");
  if (lo_open && hi == kInf) {
    if (!(v > lo)) return "must be > " + number_text(lo);
  } else if (v < lo || v > hi || (lo_open && v == lo)) {
    return "must be in " + std::string(lo_open ? "(" : "[") + std::to_string(lo) + ", " +
           std::to_string(hi) + "]";
  }
  if (whole && v != std::floor(v)) return std::string("must be a whole number");
  return std::nullopt;
}

// The tables. Each row: key, lo, hi, lo_open, whole, to_si, zero_derived, get, set.
const std::vector<NumberOption<PlannerOptions>>& planner_number_options() {
  using O = PlannerOptions;
  static const std::vector<NumberOption<O>> t = {
      {"time_s", 0.0, kInf, true, false, 1.0, false, [](const O& o) { return o.time_s; },
       [](O& o, double v) { o.time_s = v; }},
      {"seed", 0.0, 4294967295.0, false, true, 1.0, false,
       [](const O& o) { return static_cast<double>(o.seed); },
       [](O& o, double v) { o.seed = static_cast<unsigned>(v); }},
      {"iterations", 1.0, 1e9, false, true, 1.0, true,
       [](const O& o) { return static_cast<double>(o.iterations); },
       [](O& o, double v) { o.iterations = static_cast<int>(v); }},
      {"w_time", 0.0, 1e9, false, false, 1.0, false, [](const O& o) { return o.w_time; },
       [](O& o, double v) { o.w_time = v; }},
      {"w_domain", 0.0, 1e9, false, false, 1.0, false, [](const O& o) { return o.w_domain; },
       [](O& o, double v) { o.w_domain = v; }},
      {"w_rudder", 0.0, 1e9, false, false, 1.0, false, [](const O& o) { return o.w_rudder; },
       [](O& o, double v) { o.w_rudder = v; }},
      {"evasive_rudder_deg", 5.0, 45.0, false, false, kDeg, false,
       [](const O& o) { return o.evasive_rudder_rad; },
       [](O& o, double v) { o.evasive_rudder_rad = v; }},
      {"autopilot_rudder_deg", 5.0, 45.0, false, false, kDeg, false,
       [](const O& o) { return o.autopilot_rudder_rad; },
       [](O& o, double v) { o.autopilot_rudder_rad = v; }},
  };
  return t;
}

const std::vector<NumberOption<SmoothingOptions>>& smoothing_number_options() {
  using O = SmoothingOptions;
  static const std::vector<NumberOption<O>> t = {
      {"time_s", 0.0, kInf, true, false, 1.0, false, [](const O& o) { return o.time_s; },
       [](O& o, double v) { o.time_s = v; }},
      {"max_knots", 4.0, 5000.0, false, true, 1.0, false,
       [](const O& o) { return static_cast<double>(o.max_knots); },
       [](O& o, double v) { o.max_knots = static_cast<int>(v); }},
      {"knot_spacing_s", 0.0, kInf, true, false, 1.0, true,
       [](const O& o) { return o.knot_spacing_s; }, [](O& o, double v) { o.knot_spacing_s = v; }},
      {"substep_s", 0.0, kInf, true, false, 1.0, false, [](const O& o) { return o.substep_s; },
       [](O& o, double v) { o.substep_s = v; }},
      {"w_rate", 0.0, 1e9, false, false, 1.0, false, [](const O& o) { return o.w_rate; },
       [](O& o, double v) { o.w_rate = v; }},
      {"trust_radius_m", 0.0, kInf, true, false, 1.0, true,
       [](const O& o) { return o.trust_radius_m; }, [](O& o, double v) { o.trust_radius_m = v; }},
      {"clearance_margin_m", 0.0, 1e5, false, false, 1.0, false,
       [](const O& o) { return o.clearance_margin_m; },
       [](O& o, double v) { o.clearance_margin_m = v; }},
      {"rounds", 1.0, 100.0, false, true, 1.0, false,
       [](const O& o) { return static_cast<double>(o.rounds); },
       [](O& o, double v) { o.rounds = static_cast<int>(v); }},
      {"max_iterations", 1.0, 1e6, false, true, 1.0, false,
       [](const O& o) { return static_cast<double>(o.max_iterations); },
       [](O& o, double v) { o.max_iterations = static_cast<int>(v); }},
      {"tolerance", 1e-12, 1.0, false, false, 1.0, false, [](const O& o) { return o.tolerance; },
       [](O& o, double v) { o.tolerance = v; }},
      {"max_deviation_m", 0.0, kInf, true, false, 1.0, true,
       [](const O& o) { return o.max_deviation_m; }, [](O& o, double v) { o.max_deviation_m = v; }},
  };
  return t;
}

const std::vector<NumberOption<ColregsOptions>>& colregs_number_options() {
  using O = ColregsOptions;
  // The distance, angle and time fields; the weights below.
#define DQSD_RANGE(key, lo, hi, unit, field)                                    \
  {                                                                             \
    key, lo, hi, false, false, unit, false, [](const O& o) { return o.field; }, \
        [](O& o, double v) { o.field = v; }                                     \
  }
  static const std::vector<NumberOption<O>> t = {
      DQSD_RANGE("activation_range_nm", 0.1, 100.0, kNm, activation_range_m),
      DQSD_RANGE("observation_range_nm", 0.1, 100.0, kNm, observation_range_m),
      DQSD_RANGE("head_on_sector_deg", 0.5, 45.0, kDeg, head_on_sector_rad),
      DQSD_RANGE("overtaking_sector_deg", 90.0, 180.0, kDeg, overtaking_sector_rad),
      DQSD_RANGE("risk_dcpa_nm", 0.01, 20.0, kNm, risk_dcpa_m),
      DQSD_RANGE("risk_tcpa_min", 0.1, 1440.0, kMin, risk_tcpa_s),
      DQSD_RANGE("safe_passing_nm", 0.0, 20.0, kNm, safe_passing_m),
      DQSD_RANGE("close_quarters_nm", 0.0, 20.0, kNm, close_quarters_m),
      DQSD_RANGE("bow_crossing_range_nm", 0.0, 20.0, kNm, bow_crossing_range_m),
      DQSD_RANGE("apparent_course_change_deg", 1.0, 90.0, kDeg, apparent_course_change_rad),
      DQSD_RANGE("apparent_speed_change", 0.01, 1.0, 1.0, apparent_speed_change),
      DQSD_RANGE("late_action_tcpa_min", 0.0, 1440.0, kMin, late_action_tcpa_s),
      DQSD_RANGE("port_turn_tolerance_deg", 0.0, 90.0, kDeg, port_turn_tolerance_rad),
      DQSD_RANGE("resume_tolerance_deg", 0.0, 90.0, kDeg, resume_tolerance_rad),
      DQSD_RANGE("stand_on_course_tolerance_deg", 0.0, 90.0, kDeg, stand_on_course_tolerance_rad),
      DQSD_RANGE("stand_on_speed_tolerance", 0.0, 1.0, 1.0, stand_on_speed_tolerance),
      DQSD_RANGE("stand_on_action_range_nm", 0.0, 100.0, kNm, stand_on_action_range_m),
      DQSD_RANGE("restricted_visibility_below", 0.0, 1.0, 1.0, restricted_visibility_below),
      DQSD_RANGE("failed_check_min", 0.0, 1e6, kMin, failed_check_s),
      DQSD_RANGE("w_collision_risk", 0.0, 1e9, 1.0, w_collision_risk),
      DQSD_RANGE("w_not_apparent", 0.0, 1e9, 1.0, w_not_apparent),
      DQSD_RANGE("w_port_turn", 0.0, 1e9, 1.0, w_port_turn),
      DQSD_RANGE("w_crossing_ahead", 0.0, 1e9, 1.0, w_crossing_ahead),
      DQSD_RANGE("w_passing_side", 0.0, 1e9, 1.0, w_passing_side),
      DQSD_RANGE("w_stand_on", 0.0, 1e9, 1.0, w_stand_on),
  };
#undef DQSD_RANGE
  return t;
}

namespace {

/// The COLREGs options' relations between fields, keyed by the field a file would change.
void colregs_relation_problems(const ColregsOptions& o, std::vector<OptionProblem>* out) {
  if (o.safe_passing_m > o.risk_dcpa_m) {
    out->push_back({"colregs.safe_passing_nm", number_text(o.safe_passing_m / kNm),
                    "must not exceed risk_dcpa_nm"});
  }
  if (o.close_quarters_m > o.safe_passing_m) {
    out->push_back({"colregs.close_quarters_nm", number_text(o.close_quarters_m / kNm),
                    "must not exceed safe_passing_nm"});
  }
  if (o.observation_range_m < o.activation_range_m) {
    out->push_back({"colregs.observation_range_nm", number_text(o.observation_range_m / kNm),
                    "must not be below activation_range_nm"});
  }
  if (o.stand_on_action_range_m > o.activation_range_m) {
    out->push_back({"colregs.stand_on_action_range_nm",
                    number_text(o.stand_on_action_range_m / kNm),
                    "must not exceed activation_range_nm"});
  }
}

/// What is wrong with option n's value in `o`, if anything (the value in the file's unit, and the
/// problem); nothing for a zero that means "derived from the ship".
template <class T>
std::optional<OptionProblem> option_problem(const NumberOption<T>& n, const T& o) {
  const double si = n.get(o);
  if (n.zero_derived && si == 0.0) return std::nullopt;
  double v = si / n.to_si;
  // Undo the unit conversion's rounding at the bounds (45° -> rad -> 45.000000000000007°).
  if (n.to_si != 1.0) {
    for (double bound : {n.lo, n.hi}) {
      if (std::isfinite(bound) &&
          std::abs(v - bound) <= 1e-12 * std::max(std::abs(bound), std::abs(v)))
        v = bound;
    }
  }
  if (const auto p = range_problem(v, n.lo, n.hi, n.lo_open, n.whole))
    return OptionProblem{n.key, number_text(v), *p};
  return std::nullopt;
}
template <class T>
void check_section(const T& o, const std::vector<NumberOption<T>>& table,
                   const std::string& section, std::vector<OptionProblem>* out) {
  for (const NumberOption<T>& n : table) {
    if (std::optional<OptionProblem> p = option_problem(n, o)) {
      p->key = section + "." + p->key;
      out->push_back(std::move(*p));
    }
  }
}

bool finite(const Eigen::Vector2d& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

void own_ship_problems(const OwnShip& own, std::vector<OptionProblem>* out) {
  const double kn = units::kKnot_mps;
  if (!finite(own.start_W)) out->push_back({"own_ship.start", "", "must be finite"});
  if (const auto p = range_problem(own.speed_mps / kn, 0.0, 50.0, true, false))
    out->push_back({"own_ship.start.speed_kn", number_text(own.speed_mps / kn), *p});
  if (!std::isfinite(own.heading_rad))
    out->push_back({"own_ship.start.heading_deg", "", "must be finite"});
  const auto& part = own.ship.particulars;
  if (!(part.length_m > 0.0) || !(part.beam_m > 0.0)) {
    out->push_back({"own_ship", number_text(part.length_m) + " x " + number_text(part.beam_m),
                    "the hull's length and beam must be > 0"});
  }
}

void goal_problems(const Goal& goal, std::vector<OptionProblem>* out) {
  if (!finite(goal.p_W)) out->push_back({"goal", "", "must be finite"});
  if (const auto p = range_problem(goal.radius_m, 0.0, kInf, true, false))
    out->push_back({"goal.radius_m", number_text(goal.radius_m), *p});
}

void target_problems(const TargetShip& t, const std::string& key, std::vector<OptionProblem>* out) {
  const double kn = units::kKnot_mps;
  if (!finite(t.start_W) || !std::isfinite(t.course_rad))
    out->push_back({key + ".position", "", "must be finite"});
  if (const auto p = range_problem(t.speed_mps / kn, 0.0, kMaxTargetSpeed_mps / kn, false, false))
    out->push_back({key + ".speed_kn", number_text(t.speed_mps / kn), *p});
  if (const auto p = range_problem(t.length_m, 0.0, kInf, true, false))
    out->push_back({key + ".length_m", number_text(t.length_m), *p});
  if (const auto p = range_problem(t.beam_m, 0.0, kInf, true, false))
    out->push_back({key + ".beam_m", number_text(t.beam_m), *p});
}

}  // namespace

std::vector<OptionProblem> validate(const PlannerOptions& o) {
  std::vector<OptionProblem> out;
  if (o.name.empty()) out.push_back({"planner.name", "", "must not be empty"});
  check_section(o, planner_number_options(), "planner", &out);
  return out;
}

std::vector<OptionProblem> validate(const SmoothingOptions& o) {
  std::vector<OptionProblem> out;
  check_section(o, smoothing_number_options(), "smoothing", &out);
  return out;
}

std::vector<OptionProblem> validate(const ColregsOptions& o) {
  std::vector<OptionProblem> out;
  check_section(o, colregs_number_options(), "colregs", &out);
  colregs_relation_problems(o, &out);
  return out;
}

std::vector<OptionProblem> validate(const Scenario& sc) {
  std::vector<OptionProblem> out;
  own_ship_problems(sc.own, &out);
  goal_problems(sc.goal, &out);
  for (std::size_t i = 0; i < sc.targets.size(); ++i)
    target_problems(sc.targets[i], "targets[" + std::to_string(i) + "]", &out);
  for (const std::vector<OptionProblem>& section :
       {validate(sc.planner), validate(sc.colregs), validate(sc.smoothing)}) {
    out.insert(out.end(), section.begin(), section.end());
  }
  return out;
}

std::string problems_text(const Scenario& sc, const std::vector<OptionProblem>& problems) {
  std::string what = "scenario '" + sc.name + "': ";
  for (std::size_t i = 0; i < problems.size(); ++i)
    what += (i ? "; " : "") + to_string(problems[i]);
  return what;
}

void require_valid(const Scenario& sc) {
  const std::vector<OptionProblem> problems = validate(sc);
  if (!problems.empty()) throw std::invalid_argument(problems_text(sc, problems));
}

}  // namespace dqsd::world
