#pragma once
// The one place that includes Ipopt (docs/design.md §3). Ipopt 3.11's MUMPS is not thread-safe, so
// solve_nlp holds a process-wide mutex for the duration of each solve: smoothers in several
// threads work, but their Ipopt solves run one at a time (docs/design.md §8).
#include <chrono>
#include <vector>

#include "dqsd/smooth/smoother.hpp"
#include "leg_nlp.hpp"
#include "nlp_evaluator.hpp"

namespace dqsd::smooth {

struct IpoptSettings {
  int max_iterations = 300;
  double tolerance = 1e-6;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

struct IpoptOutcome {
  bool converged = false;  ///< Solve_Succeeded or Solved_To_Acceptable_Level
  SolverStatus status = SolverStatus::not_run;
  int iterations = 0;
  double objective = 0.0;
  std::vector<double> x;  ///< the last iterate (empty if Ipopt never evaluated one)
};

IpoptOutcome solve_nlp(const NlpEvaluator& nlp, const IpoptSettings& settings);
IpoptOutcome solve_nlp(const LegNlp& nlp, const IpoptSettings& settings);

}  // namespace dqsd::smooth
