#include "dqsd/plan/options.hpp"

#include "dqsd/units.hpp"

namespace dqsd::plan {

const char* to_string(ControlMode m) {
  return m == ControlMode::course ? "course" : "rudder";
}

const std::vector<world::NumberOption<PlannerOptions>>& planner_number_options() {
  using O = PlannerOptions;
  using world::number;
  using world::whole;
  constexpr double kDeg = units::kDegree_rad;
  static const std::vector<world::NumberOption<O>> t = {
      number("time_s", &O::time_s).above(0.0),
      whole("seed", &O::seed).in(0.0, 4294967295.0),
      whole("iterations", &O::iterations).in(1.0, 1e9).zero_means_derived(),  // 0: the clock
      number("w_time", &O::w_time).in(0.0, 1e9),
      number("w_domain", &O::w_domain).in(0.0, 1e9),
      number("w_rudder", &O::w_rudder).in(0.0, 1e9),
      number("evasive_rudder_deg", &O::evasive_rudder_rad).in(5.0, 45.0).unit(kDeg),
      number("autopilot_rudder_deg", &O::autopilot_rudder_rad).in(5.0, 45.0).unit(kDeg),
  };
  return t;
}

std::vector<world::OptionProblem> validate(const PlannerOptions& o) {
  std::vector<world::OptionProblem> out;
  if (o.name.empty()) out.push_back({"planner.name", "", "must not be empty"});
  world::check_section(o, planner_number_options(), "planner", &out);
  return out;
}

}  // namespace dqsd::plan
