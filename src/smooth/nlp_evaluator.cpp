#include "nlp_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace dqsd::smooth {

NlpEvaluator::NlpEvaluator(const SmoothingProblem& problem) : P_(problem) {
  const int N = P_.intervals;
  n_ = 1 + kKnotSize * N + kStateSize;
  int row = 0;
  for (int k = 0; k < N; ++k) {
    row_of_interval_.push_back(row);
    for (int j = 0; j < kStateSize; ++j) {
      for (int i = 0; i < kIntervalInputs; ++i) {
        jac_row_.push_back(row + j);
        jac_col_.push_back(global_of_local(k, i));
      }
      jac_row_.push_back(row + j);
      jac_col_.push_back(state_index(k + 1, j));
    }
    row += kStateSize;
    jac_row_.push_back(row);  // rudder rate: δc_k - δ_k
    jac_col_.push_back(order_index(k));
    jac_row_.push_back(row);
    jac_col_.push_back(state_index(k, kRudder));
    ++row;
    for (int p = 0, np = P_.plane_count(k); p < np; ++p, ++row) {
      for (int i = 0; i < kIntervalInputs; ++i) {
        jac_row_.push_back(row);
        jac_col_.push_back(global_of_local(k, i));
      }
    }
  }
  row_of_interval_.push_back(row);
  jac_row_.push_back(row);  // goal
  jac_col_.push_back(state_index(N, 0));
  jac_row_.push_back(row);
  jac_col_.push_back(state_index(N, 1));
  m_ = row + 1;

  std::map<std::pair<int, int>, int> slot;
  const auto slot_of = [&](int a, int b) {
    const auto key = std::make_pair(std::max(a, b), std::min(a, b));
    const auto it = slot.find(key);
    if (it != slot.end()) return it->second;
    const int s = static_cast<int>(hess_row_.size());
    slot.emplace(key, s);
    hess_row_.push_back(key.first);
    hess_col_.push_back(key.second);
    return s;
  };
  hess_slot_.resize(static_cast<std::size_t>(N));
  for (int k = 0; k < N; ++k) {
    std::size_t e = 0;
    for (int a = 0; a < kIntervalInputs; ++a) {
      for (int b = 0; b <= a; ++b, ++e)
        hess_slot_[static_cast<std::size_t>(k)][e] =
            slot_of(global_of_local(k, a), global_of_local(k, b));
    }
  }
  goal_slot_x_ = slot_of(state_index(N, 0), state_index(N, 0));
  goal_slot_y_ = slot_of(state_index(N, 1), state_index(N, 1));

  int offset = 0;
  for (int k = 0; k < N; ++k) {
    jet_offset_.push_back(offset);
    offset += kStateSize + 1 + P_.plane_count(k);
  }
  jet_offset_.push_back(offset);
}

void NlpEvaluator::bounds(std::vector<double>* x_lo, std::vector<double>* x_hi,
                          std::vector<double>* g_lo, std::vector<double>* g_hi) const {
  const int N = P_.intervals;
  x_lo->assign(static_cast<std::size_t>(n_), -1e20);
  x_hi->assign(static_cast<std::size_t>(n_), 1e20);
  (*x_lo)[0] = P_.h_lo_s;
  (*x_hi)[0] = P_.h_hi_s;
  for (int k = 0; k <= N; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    if (k == 0) {
      for (int j = 0; j < kStateSize; ++j) {
        (*x_lo)[static_cast<std::size_t>(state_index(0, j))] =
            (*x_hi)[static_cast<std::size_t>(state_index(0, j))] =
                P_.knots[0][static_cast<std::size_t>(j)];
      }
    } else {
      (*x_lo)[static_cast<std::size_t>(state_index(k, 0))] = P_.box_lo_W[ku].x();
      (*x_hi)[static_cast<std::size_t>(state_index(k, 0))] = P_.box_hi_W[ku].x();
      (*x_lo)[static_cast<std::size_t>(state_index(k, 1))] = P_.box_lo_W[ku].y();
      (*x_hi)[static_cast<std::size_t>(state_index(k, 1))] = P_.box_hi_W[ku].y();
      (*x_lo)[static_cast<std::size_t>(state_index(k, kRudder))] = -P_.max_rudder_rad;
      (*x_hi)[static_cast<std::size_t>(state_index(k, kRudder))] = P_.max_rudder_rad;
      (*x_lo)[static_cast<std::size_t>(state_index(k, kSurge))] =
          0.05 * P_.speed_mps;  // ahead, never astern
      (*x_hi)[static_cast<std::size_t>(state_index(k, kSurge))] = 2.0 * P_.speed_mps;
    }
    if (k < N) {
      (*x_lo)[static_cast<std::size_t>(order_index(k))] = -P_.max_rudder_rad;
      (*x_hi)[static_cast<std::size_t>(order_index(k))] = P_.max_rudder_rad;
    }
  }
  g_lo->assign(static_cast<std::size_t>(m_), 0.0);
  g_hi->assign(static_cast<std::size_t>(m_), 0.0);
  const double rate_limit = P_.max_rate_radps * P_.gear_time_constant_s;
  for (int k = 0; k < N; ++k) {
    const int r = row_of_interval_[static_cast<std::size_t>(k)];
    (*g_lo)[static_cast<std::size_t>(r + kStateSize)] = -rate_limit;
    (*g_hi)[static_cast<std::size_t>(r + kStateSize)] = rate_limit;
    for (int p = r + kStateSize + 1; p < row_of_interval_[static_cast<std::size_t>(k + 1)]; ++p) {
      (*g_hi)[static_cast<std::size_t>(p)] = 1e20;  // half-planes: >= 0
    }
  }
  (*g_lo)[static_cast<std::size_t>(m_ - 1)] = -1e20;
  (*g_hi)[static_cast<std::size_t>(m_ - 1)] = P_.goal_radius_m * P_.goal_radius_m;
}

std::vector<double> NlpEvaluator::starting_point() const {
  std::vector<double> x(static_cast<std::size_t>(n_), 0.0);
  x[0] = P_.h0_s;
  for (int k = 0; k <= P_.intervals; ++k) {
    for (int j = 0; j < kStateSize; ++j) {
      x[static_cast<std::size_t>(state_index(k, j))] =
          P_.knots[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)];
    }
    if (k < P_.intervals)
      x[static_cast<std::size_t>(order_index(k))] = P_.orders[static_cast<std::size_t>(k)];
  }
  return x;
}

void NlpEvaluator::load(int k, const double* x, double* x0, double* y0, double* q) const {
  *x0 = x[global_of_local(k, 0)];
  *y0 = x[global_of_local(k, 1)];
  for (int i = 0; i < kDynamicInputs; ++i) q[i] = x[global_of_local(k, i + 2)];
}

void NlpEvaluator::load(int k, const double* x, J* x0, J* y0, JD* q) const {
  *x0 = J::variable(x[global_of_local(k, 0)], 0);
  *y0 = J::variable(x[global_of_local(k, 1)], 1);
  for (int i = 0; i < kDynamicInputs; ++i) q[i] = JD::variable(x[global_of_local(k, i + 2)], i);
}

double NlpEvaluator::objective(const double* x) const {
  double f = 0.0;
  std::vector<double> planes;
  for (int k = 0; k < P_.intervals; ++k) {
    double x0 = 0.0, y0 = 0.0, q[kDynamicInputs], end[kStateSize], cost = 0.0;
    load(k, x, &x0, &y0, q);
    planes.resize(static_cast<std::size_t>(P_.plane_count(k)));
    evaluate_interval(P_, k, x0, y0, q, end, &cost, planes.data());
    f += cost;
  }
  return f;
}

void NlpEvaluator::constraint_values(const double* x, double* g) const {
  const int N = P_.intervals;
  for (int k = 0; k < N; ++k) {
    const int r = row_of_interval_[static_cast<std::size_t>(k)];
    double x0 = 0.0, y0 = 0.0, q[kDynamicInputs], end[kStateSize], cost = 0.0;
    load(k, x, &x0, &y0, q);
    evaluate_interval(P_, k, x0, y0, q, end, &cost, g + r + kStateSize + 1);
    for (int j = 0; j < kStateSize; ++j) g[r + j] = end[j] - x[state_index(k + 1, j)];
    g[r + kStateSize] = x[order_index(k)] - x[state_index(k, kRudder)];
  }
  const double dx = x[state_index(N, 0)] - P_.goal_W.x(), dy = x[state_index(N, 1)] - P_.goal_W.y();
  g[m_ - 1] = dx * dx + dy * dy;
}

const std::vector<NlpEvaluator::J>& NlpEvaluator::jets(const double* x) const {
  if (!jet_x_.empty() && std::equal(jet_x_.begin(), jet_x_.end(), x)) return jets_;
  jet_x_.assign(x, x + n_);
  jets_.resize(static_cast<std::size_t>(jet_offset_.back()));
  for (int k = 0; k < P_.intervals; ++k) {
    J x0, y0;
    JD q[kDynamicInputs];
    load(k, x, &x0, &y0, q);
    J* out = jets_.data() + jet_offset_[static_cast<std::size_t>(k)];
    evaluate_interval(P_, k, x0, y0, q, out, out + kStateSize, out + kStateSize + 1);
  }
  return jets_;
}

void NlpEvaluator::objective_gradient(const double* x, double* grad) const {
  std::fill(grad, grad + n_, 0.0);
  const auto& js = jets(x);
  for (int k = 0; k < P_.intervals; ++k) {
    const J& cost =
        js[static_cast<std::size_t>(jet_offset_[static_cast<std::size_t>(k)] + kStateSize)];
    for (int i = 0; i < kIntervalInputs; ++i)
      grad[global_of_local(k, i)] += cost.g[static_cast<std::size_t>(i)];
  }
}

void NlpEvaluator::jacobian_values(const double* x, double* values) const {
  const auto& js = jets(x);
  const int N = P_.intervals;
  std::size_t e = 0;
  for (int k = 0; k < N; ++k) {
    const J* out = js.data() + jet_offset_[static_cast<std::size_t>(k)];
    for (int j = 0; j < kStateSize; ++j) {
      for (int i = 0; i < kIntervalInputs; ++i) values[e++] = out[j].g[static_cast<std::size_t>(i)];
      values[e++] = -1.0;
    }
    values[e++] = 1.0;
    values[e++] = -1.0;
    for (int p = 0, np = P_.plane_count(k); p < np; ++p) {
      for (int i = 0; i < kIntervalInputs; ++i)
        values[e++] = out[kStateSize + 1 + p].g[static_cast<std::size_t>(i)];
    }
  }
  values[e++] = 2.0 * (x[state_index(N, 0)] - P_.goal_W.x());
  values[e++] = 2.0 * (x[state_index(N, 1)] - P_.goal_W.y());
}

void NlpEvaluator::hessian_values(const double* x, double sigma, const double* lambda,
                                  double* values) const {
  std::fill(values, values + hess_row_.size(), 0.0);
  const auto& js = jets(x);
  for (int k = 0; k < P_.intervals; ++k) {
    const J* out = js.data() + jet_offset_[static_cast<std::size_t>(k)];
    const int r = row_of_interval_[static_cast<std::size_t>(k)];
    std::array<double, J::kTri> h{};
    const auto add = [&h](const J& f, double w) {
      if (w == 0.0) return;
      for (std::size_t e = 0; e < h.size(); ++e) h[e] += w * f.h[e];
    };
    for (int j = 0; j < kStateSize; ++j) add(out[j], lambda[r + j]);
    add(out[kStateSize], sigma);
    for (int p = 0, np = P_.plane_count(k); p < np; ++p)
      add(out[kStateSize + 1 + p], lambda[r + kStateSize + 1 + p]);
    const auto& slots = hess_slot_[static_cast<std::size_t>(k)];
    for (std::size_t e = 0; e < h.size(); ++e) values[slots[e]] += h[e];
  }
  values[goal_slot_x_] += 2.0 * lambda[m_ - 1];
  values[goal_slot_y_] += 2.0 * lambda[m_ - 1];
}

void NlpEvaluator::scaling(double* objective, std::vector<double>* x_scale,
                           std::vector<double>* g_scale) const {
  const double L = P_.length_m, U = P_.speed_mps;
  const double state[kStateSize] = {1.0 / L, 1.0 / L, 1.0, 1.0 / U, L / U, 1.0, 1.0 / U};
  x_scale->assign(static_cast<std::size_t>(n_), 1.0);
  (*x_scale)[0] = 1.0 / P_.h0_s;
  for (int k = 0; k <= P_.intervals; ++k) {
    for (int j = 0; j < kStateSize; ++j)
      (*x_scale)[static_cast<std::size_t>(state_index(k, j))] = state[j];
  }
  g_scale->assign(static_cast<std::size_t>(m_), 1.0 / L);  // half-planes, in metres
  for (int k = 0; k < P_.intervals; ++k) {
    const int r = row_of_interval_[static_cast<std::size_t>(k)];
    for (int j = 0; j < kStateSize; ++j) (*g_scale)[static_cast<std::size_t>(r + j)] = state[j];
    (*g_scale)[static_cast<std::size_t>(r + kStateSize)] = 1.0;
  }
  (*g_scale)[static_cast<std::size_t>(m_ - 1)] = 1.0 / (P_.goal_radius_m * P_.goal_radius_m);
  *objective = 1.0 / std::max(1.0, P_.h0_s * P_.intervals * std::max(P_.w.time, 1e-3));
}

void NlpEvaluator::unpack(const double* x, std::vector<std::array<double, kStateSize>>* knots,
                          std::vector<double>* orders, double* h) const {
  knots->assign(static_cast<std::size_t>(P_.intervals + 1), {});
  orders->assign(static_cast<std::size_t>(P_.intervals), 0.0);
  *h = x[0];
  for (int k = 0; k <= P_.intervals; ++k) {
    for (int j = 0; j < kStateSize; ++j)
      (*knots)[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] = x[state_index(k, j)];
    if (k < P_.intervals) (*orders)[static_cast<std::size_t>(k)] = x[order_index(k)];
  }
}

}  // namespace dqsd::smooth
