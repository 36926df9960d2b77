#include "dqsd/world/validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "dqsd/units.hpp"

namespace dqsd::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::string number_text(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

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

std::optional<OptionProblem> number_problem(double si, const NumberRange& row,
                                            const std::string& section) {
  if (row.zero_derived && si == 0.0) return std::nullopt;
  double v = si / row.to_si;
  // Undo the unit conversion's rounding at the bounds (45° -> rad -> 45.000000000000007°).
  if (row.to_si != 1.0) {
    for (double bound : {row.lo, row.hi}) {
      if (std::isfinite(bound) &&
          std::abs(v - bound) <= 1e-12 * std::max(std::abs(bound), std::abs(v)))
        v = bound;
    }
  }
  if (const auto p = range_problem(v, row.lo, row.hi, row.lo_open, row.whole_number))
    return OptionProblem{section + "." + row.key, number_text(v), *p};
  return std::nullopt;
}

namespace {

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

std::vector<OptionProblem> validate(const Scenario& sc) {
  std::vector<OptionProblem> out;
  own_ship_problems(sc.own, &out);
  goal_problems(sc.goal, &out);
  for (std::size_t i = 0; i < sc.targets.size(); ++i)
    target_problems(sc.targets[i], "targets[" + std::to_string(i) + "]", &out);
  return out;
}

std::string problems_text(const Scenario& sc, const std::vector<OptionProblem>& problems) {
  std::string what = "scenario '" + sc.name + "': ";
  for (std::size_t i = 0; i < problems.size(); ++i)
    what += (i ? "; " : "") + to_string(problems[i]);
  return what;
}

}  // namespace dqsd::world
