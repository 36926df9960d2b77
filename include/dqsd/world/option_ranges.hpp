#pragma once
// One home for the options' ranges: every numeric option of the planner, smoothing and COLREGs
// sections as the scenario file writes it (key, range in the file's unit, the factor to SI), read
// by the scenario reader (io/scenario_file.cpp) and checked by validate() for scenarios built in
// memory, so that both refuse the same values with the same key.
#include <optional>
#include <string>
#include <vector>

#include "dqsd/world/scenario.hpp"

namespace dqsd::world {

/// One problem: the key as a scenario file names it ("planner.w_domain"), the value in the
/// file's unit, and what is wrong.
struct OptionProblem {
  std::string key;
  std::string value;
  std::string problem;
};
std::string to_string(const OptionProblem& p);  ///< "planner.w_domain = -1: must be in [0, 1e+09]"

/// A numeric option of section T.
template <class T>
struct NumberOption {
  const char* key;
  double lo, hi;            ///< the range in the file's unit
  bool lo_open;             ///< (lo, hi] instead of [lo, hi]
  bool whole;               ///< must be a whole number
  double to_si;             ///< file unit to SI (nm -> m, deg -> rad, min -> s; 1 if the same)
  bool zero_derived;        ///< 0 inside means "derived from the ship" (never written in a file)
  double (*get)(const T&);  ///< in SI
  void (*set)(T&, double);  ///< from SI
};

const std::vector<NumberOption<PlannerOptions>>& planner_number_options();
const std::vector<NumberOption<SmoothingOptions>>& smoothing_number_options();
const std::vector<NumberOption<ColregsOptions>>& colregs_number_options();

/// What is wrong with `file_value` (in the file's unit) for the option, if anything.
std::optional<std::string> range_problem(double file_value, double lo, double hi, bool lo_open,
                                         bool whole);

/// The COLREGs options' relations between fields (safe passing within the risk distance, ...),
/// keyed by the field a file would have to change.
std::vector<OptionProblem> colregs_relation_problems(const ColregsOptions& o);

/// Every problem of an in-memory scenario's options and basic quantities (own speed, goal
/// radius, target sizes and speeds, finite positions); empty if it can be planned. Keys are the
/// scenario file's ("planner.w_domain", "targets[2].length_m").
std::vector<OptionProblem> validate(const Scenario& sc);

/// Throws std::invalid_argument listing every problem of validate(sc), if any.
void require_valid(const Scenario& sc);

}  // namespace dqsd::world
