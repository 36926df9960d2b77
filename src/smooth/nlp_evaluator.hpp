#pragma once
// The smoothing NLP in the form an interior-point solver wants: variables, bounds, objective,
// constraints, their sparse Jacobian and the Hessian of the Lagrangian, all exact (Jet2 over the
// templated model of smoothing_problem.hpp). No solver types: ipopt_adapter.cpp wraps it, the tests
// compare it with finite differences.
//
// Variables: [h, s_0, δc_0, s_1, δc_1, ..., s_{N-1}, δc_{N-1}, s_N]  (1 + 7 N + 6).
// Constraints: per interval k [6 defects, 1 rudder rate, its half-planes], then the goal.
#include <vector>

#include "jet.hpp"
#include "smoothing_problem.hpp"

namespace dqsd::smooth {

class NlpEvaluator {
 public:
  explicit NlpEvaluator(const SmoothingProblem& problem);

  int variables() const { return n_; }
  int constraints() const { return m_; }
  int jacobian_nonzeros() const { return static_cast<int>(jac_row_.size()); }
  int hessian_nonzeros() const { return static_cast<int>(hess_row_.size()); }

  static int h_index() { return 0; }
  static int state_index(int k, int j) { return 1 + kKnotSize * k + j; }
  static int order_index(int k) { return 1 + kKnotSize * k + kStateSize; }

  void bounds(std::vector<double>* x_lo, std::vector<double>* x_hi, std::vector<double>* g_lo,
              std::vector<double>* g_hi) const;
  std::vector<double> starting_point() const;

  double objective(const double* x) const;
  void objective_gradient(const double* x, double* grad) const;
  void constraint_values(const double* x, double* g) const;
  /// Sparsity (row, column), fixed at construction.
  const std::vector<int>& jacobian_rows() const { return jac_row_; }
  const std::vector<int>& jacobian_cols() const { return jac_col_; }
  void jacobian_values(const double* x, double* values) const;
  /// Lower triangle (row >= column) of σ ∇²f + Σ λ_i ∇²g_i.
  const std::vector<int>& hessian_rows() const { return hess_row_; }
  const std::vector<int>& hessian_cols() const { return hess_col_; }
  void hessian_values(const double* x, double sigma, const double* lambda, double* values) const;

  /// Typical magnitudes, for the solver's scaling: x and y in ship lengths, v and r in their
  /// non-dimensional forms (v/U, r L/U), h in its starting value; constraints alike.
  void scaling(double* objective, std::vector<double>* x_scale, std::vector<double>* g_scale) const;

  /// The knots, orders and h held in x.
  void unpack(const double* x, std::vector<std::array<double, kStateSize>>* knots,
              std::vector<double>* orders, double* h) const;

 private:
  using J = Jet2<kIntervalInputs>;  // outputs: over (x, y, ψ, v, r, δ, u, δc, h) of the interval
  using JD = Jet2<kDynamicInputs>;  // the dynamics: over (ψ, v, r, δ, u, δc, h)
  const SmoothingProblem& P_;
  int n_ = 0, m_ = 0;
  std::vector<int> row_of_interval_;  // first constraint row of interval k
  std::vector<int> jac_row_, jac_col_;
  std::vector<int> hess_row_, hess_col_;
  std::vector<std::array<int, J::kTri>> hess_slot_;  // [interval][local lower-triangle entry]
  int goal_slot_x_ = 0, goal_slot_y_ = 0;

  int global_of_local(int k, int i) const { return i < kKnotSize ? 1 + kKnotSize * k + i : 0; }
  void load(int k, const double* x, double* x0, double* y0, double* q) const;
  void load(int k, const double* x, J* x0, J* y0, JD* q) const;
  /// Every interval in jets (cached by x: Ipopt asks for the Jacobian and Hessian at one x).
  const std::vector<J>& jets(const double* x) const;
  mutable std::vector<double> jet_x_;
  mutable std::vector<J> jets_;  // per interval: 6 end, 1 cost, then its planes
  std::vector<int> jet_offset_;
};

}  // namespace dqsd::smooth
