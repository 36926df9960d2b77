#include "dqsd/smooth/options.hpp"

namespace dqsd::smooth {

const std::vector<world::NumberOption<SmoothingOptions>>& smoothing_number_options() {
  using O = SmoothingOptions;
  using world::number;
  using world::whole;
  static const std::vector<world::NumberOption<O>> t = {
      number("time_s", &O::time_s).above(0.0),
      whole("max_knots", &O::max_knots).in(4.0, 5000.0),
      number("knot_spacing_s", &O::knot_spacing_s).above(0.0).zero_means_derived(),
      number("substep_s", &O::substep_s).above(0.0),
      number("w_rate", &O::w_rate).in(0.0, 1e9),
      number("trust_radius_m", &O::trust_radius_m).above(0.0).zero_means_derived(),
      number("clearance_margin_m", &O::clearance_margin_m).in(0.0, 1e5),
      whole("rounds", &O::rounds).in(1.0, 100.0),
      whole("max_iterations", &O::max_iterations).in(1.0, 1e6),
      number("tolerance", &O::tolerance).in(1e-12, 1.0),
      number("max_deviation_m", &O::max_deviation_m).above(0.0).zero_means_derived(),
  };
  return t;
}

std::vector<world::OptionProblem> validate(const SmoothingOptions& o) {
  std::vector<world::OptionProblem> out;
  world::check_section(o, smoothing_number_options(), "smoothing", &out);
  return out;
}

}  // namespace dqsd::smooth
