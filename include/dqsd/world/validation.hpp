#pragma once
// Validation as a library service: every problem of a scenario or of one of its options structs,
// keyed as the scenario file writes it. The ranges have one home, the tables below (key, range in
// the file's unit, the factor to SI). The scenario reader (io/scenario_file.cpp) checks each
// number it reads against its row and then calls validate() for the rest (through
// plan::scenario_problems, which adds the planner's name), reporting every problem with its file
// and line; the planner, the smoother and the Python module call the same functions on scenarios
// built in memory; so both refuse the same values with the same key.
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

/// Every problem of one section's options, keyed "planner.w_domain", "smoothing.rounds",
/// "colregs.safe_passing_nm". The planner's name is checked by plan::scenario_problems, which
/// knows the planners; the COLREGs options' relations between fields (safe passing within the risk
/// distance, ...) are keyed by the field a file would have to change.
std::vector<OptionProblem> validate(const PlannerOptions& o);
std::vector<OptionProblem> validate(const SmoothingOptions& o);
std::vector<OptionProblem> validate(const ColregsOptions& o);

/// Every problem of a scenario, in the file's order: the own ship (finite start, speed, hull),
/// the goal, the target ships (finite positions, speeds, sizes), then the three options sections;
/// empty if it can be planned. Keys are the scenario file's ("targets[2].length_m").
std::vector<OptionProblem> validate(const Scenario& sc);

/// "scenario 'name': key = value: problem; key = value: problem" for a non-empty list.
std::string problems_text(const Scenario& sc, const std::vector<OptionProblem>& problems);

/// Throws std::invalid_argument listing every problem of validate(sc), if any.
void require_valid(const Scenario& sc);

}  // namespace dqsd::world
