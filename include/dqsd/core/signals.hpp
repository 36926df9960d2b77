#pragma once
// Input signals Ω(t), Θ(t), Ξ(t) as functions of time.
#include <functional>

#include "dqsd/core/dqsd.hpp"

namespace dqsd {

/// The DQSD's inputs as a function of time t (s).
using InputSignal = std::function<DqsdInputs(double t_s)>;

/// Inputs held constant.
InputSignal constant_signal(const DqsdInputs& inputs);

/// The time-varying signals of the paper's Section 4 (t in seconds, as printed there):
///   Ξ(t) = [-0.5 sin(0.1πt) - 0.5, 0.5 sin(0.5πt) - 0.5, -0.5 sin(0.4πt) - 0.5],
///   V(t) = 15 + 10 sin(0.2πt) kn,  δ₀(t) = 35 sin(0.1πt) deg,
///   Ω(t) = [0.5 sin(0.5πt) + 0.5, -0.5 sin(0.4πt) + 0.5, 0.5 sin(0.3πt) + 0.5, -0.5 sin(0.2πt) +
///   0.5].
InputSignal paper_section4_signal();

}  // namespace dqsd
