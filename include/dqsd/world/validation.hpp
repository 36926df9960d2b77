#pragma once
// Validation as a library service: every problem of a scenario or of one of its options structs,
// keyed as the scenario file writes it. The machinery is here: the problem, the range check and
// the row type of the options' tables. Each options struct's table and validate() live beside it,
// in the layer that uses it (colregs/options.hpp, plan/options.hpp, smooth/options.hpp); the
// situation itself (own ship, goal, targets) is validated here. The scenario reader
// (io/scenario_file.cpp) checks each number it reads against its row and then calls the
// problem types' validation for the rest (smooth::scenario_problems, which adds the planner's
// name), reporting every problem with its file and line; the planner, the smoother and the Python
// module call the same functions on problems built in memory; so both refuse the same values with
// the same key.
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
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

/// What is wrong with `file_value` (in the file's unit) for the option, if anything.
std::optional<std::string> range_problem(double file_value, double lo, double hi, bool lo_open,
                                         bool whole);

/// The untyped part of a table row (NumberOption): its key in the file, its range in the file's
/// unit and that unit's factor to SI.
struct NumberRange {
  const char* key = "";
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;       ///< (lo, hi] instead of [lo, hi]
  bool whole_number = false;  ///< must be a whole number (an int or unsigned field)
  double to_si = 1.0;         ///< file unit to SI (nm -> m, deg -> rad, min -> s; 1 if the same)
  bool zero_derived = false;  ///< 0 in memory means "derived" or "none" (never written in a file)
};

/// What is wrong with an SI value against the row, if anything (the value in the file's unit,
/// keyed "section.key"); nothing for a zero that means "derived".
std::optional<OptionProblem> number_problem(double si, const NumberRange& row,
                                            const std::string& section);

/// One numeric option of an options struct T: the field it sets and its NumberRange. A table row
/// reads on its own, built with the factories and named steps below:
///   number("time_s", &O::time_s).above(0.0)
///   number("evasive_rudder_deg", &O::evasive_rudder_rad).in(5.0, 45.0).unit(kDeg)
///   whole("rounds", &O::rounds).in(1.0, 100.0)
///   number("knot_spacing_s", &O::knot_spacing_s).above(0.0).zero_means_derived()
template <class T>
struct NumberOption : NumberRange {
  using Field = std::variant<double T::*, int T::*, unsigned T::*>;
  Field field;

  /// In [lo, hi].
  NumberOption in(double l, double h) const {
    NumberOption o = *this;
    o.lo = l;
    o.hi = h;
    o.lo_open = false;
    return o;
  }
  /// Greater than lo, without an upper bound.
  NumberOption above(double l) const {
    NumberOption o = *this;
    o.lo = l;
    o.hi = std::numeric_limits<double>::infinity();
    o.lo_open = true;
    return o;
  }
  /// The file's unit is `factor` SI units (kNm, kDeg, kMin).
  NumberOption unit(double factor) const {
    NumberOption o = *this;
    o.to_si = factor;
    return o;
  }
  /// A 0 in memory is not checked: it means "derived from the ship" (or, for a budget, none).
  NumberOption zero_means_derived() const {
    NumberOption o = *this;
    o.zero_derived = true;
    return o;
  }

  /// The field's value in `o`, in SI.
  double get(const T& o) const {
    return std::visit([&o](auto m) { return static_cast<double>(o.*m); }, field);
  }
  /// Sets the field from an SI value (already checked: a whole number for an integer field).
  void set(T& o, double si) const {
    std::visit(
        [&o, si](auto m) { o.*m = static_cast<std::remove_reference_t<decltype(o.*m)>>(si); },
        field);
  }
};

/// A real-valued option.
template <class T>
NumberOption<T> number(const char* key, double T::*field) {
  NumberOption<T> o;
  o.key = key;
  o.field = field;
  return o;
}
/// A whole-number option (an int or unsigned field).
template <class T, class I>
NumberOption<T> whole(const char* key, I T::*field) {
  NumberOption<T> o;
  o.key = key;
  o.field = field;
  o.whole_number = true;
  return o;
}

/// Appends the problem of every row of `table` for `o`, keyed "section.key".
template <class T>
void check_section(const T& o, const std::vector<NumberOption<T>>& table,
                   const std::string& section, std::vector<OptionProblem>* out) {
  for (const NumberOption<T>& n : table) {
    if (std::optional<OptionProblem> p = number_problem(n.get(o), n, section))
      out->push_back(std::move(*p));
  }
}

/// A number as problems write it (10 significant digits).
std::string number_text(double v);

/// Every problem of the situation, in the file's order: the own ship (finite start, speed, hull),
/// the goal and the target ships (finite positions, speeds, sizes); keys are the scenario file's
/// ("targets[2].length_m"). The options sections are validated by the problem types
/// (plan::validate, smooth::validate).
std::vector<OptionProblem> validate(const Scenario& sc);

/// "scenario 'name': key = value: problem; key = value: problem" for a non-empty list.
std::string problems_text(const Scenario& sc, const std::vector<OptionProblem>& problems);

}  // namespace dqsd::world
