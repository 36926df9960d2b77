#pragma once
// The paper's Figures 1-6 for a ship, and a comparison with the classic domains (PNG and SVG).
#include <string>
#include <vector>

#include "dqsd/core/dqsd.hpp"

namespace dqsd::io {

struct FigureOptions {
  double scale = 1.0;  ///< 1: 1200 px wide figures
  bool text = true;    ///< false: geometry only (the golden test)
};

/// Writes figure1 … figure6 and comparison (.png and .svg) into dir; returns the stems written.
///  1: R_fore, R_aft, R_starb, R_port over V ∈ [5, 25] kn × δ₀ ∈ [5°, 35°] (heat maps), Ξ = 0, Ω =
///  (1,0,0,0) 2: k over each pair of skill, physical, mental (the third at -0.5) 3: C over each of
///  the six pairs of the four circumstances (the other two at 0.5) 4: stationary DQSD shapes for Ξ
///  ∈ {0, -0.2, -1}, V ∈ {15, 20, 25} kn, Ω ∈ {(1,0,0,0), (0,1,1,1)}, δ₀ = 35° 5: Q(t) and k(t)
///  under the Section 4 signals, t ∈ [0, 20] s 6: ten DQSD shapes along the time axis under the
///  same signals comparison: Fujii-Tanaka, Goodwin, Coldwell, Kijima-Furukawa, Wang's QSD and the
///  DQSD at 16 kn, 35°
std::vector<std::string> write_figures(const DqsdModel& model, const std::string& dir,
                                       const FigureOptions& options = {});

/// One figure by stem ("figure1" … "figure6", "comparison").
void write_figure(const DqsdModel& model, const std::string& stem, const std::string& dir,
                  const FigureOptions& options = {});

}  // namespace dqsd::io
