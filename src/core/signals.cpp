#include "dqsd/core/signals.hpp"

#include <cmath>

#include "dqsd/units.hpp"

namespace dqsd {

InputSignal constant_signal(const DqsdInputs& inputs) {
  return [inputs](double) { return inputs; };
}

InputSignal paper_section4_signal() {
  return [](double t) {
    constexpr double kKnot = units::kKnot_mps;
    constexpr double kDeg = units::kDegree_rad;
    const auto s = [t](double f) { return std::sin(f * units::kPi * t); };
    DqsdInputs in;
    in.navigator = {-0.5 * s(0.1) - 0.5, 0.5 * s(0.5) - 0.5, -0.5 * s(0.4) - 0.5};
    in.speed_mps = (15.0 + 10.0 * s(0.2)) * kKnot;
    in.rudder_order_rad = 35.0 * s(0.1) * kDeg;
    in.conditions = {0.5 * s(0.5) + 0.5, -0.5 * s(0.4) + 0.5, 0.5 * s(0.3) + 0.5,
                     -0.5 * s(0.2) + 0.5};
    return in;
  };
}

}  // namespace dqsd
