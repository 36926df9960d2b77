#pragma once
// A small smoothing NLP with random half-planes and domain terms of every kind, for the derivative
// tests and the evaluation benchmark (no world needed: the NLP is plain data).
#include <random>

#include "dqsd/motion/sway_yaw_model.hpp"
#include "smoothing_problem.hpp"

namespace dqsd::smooth::testing {

inline SmoothingProblem random_problem(const motion::SwayYawModel& model,
                                       const ship::Particulars& part, int intervals, int substeps,
                                       unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SmoothingProblem P;
  P.model = &model;
  P.speed_mps = model.speed_mps();
  P.length_m = part.length_m;
  P.beam_m = part.beam_m;
  P.max_rudder_rad = part.rudder.max_rad;
  P.max_rate_radps = part.rudder.rate_rad_s;
  P.gear_time_constant_s = part.rudder.time_constant_s;
  P.intervals = intervals;
  P.substeps = substeps;
  P.margin_m = 3.0;
  P.goal_W = {20000.0, 500.0};
  P.goal_radius_m = 500.0;
  P.w = {1.0, 600.0, 0.1, 0.1};
  P.h0_s = 20.0;
  P.h_lo_s = 10.0;
  P.h_hi_s = 30.0;
  P.sub.assign(static_cast<std::size_t>(intervals),
               std::vector<SubPoint>(static_cast<std::size_t>(substeps)));
  for (int k = 0; k <= intervals; ++k) {
    const double x = k * P.h0_s * P.speed_mps;
    P.knots.push_back({x, 10.0 * u(rng), 0.2 * u(rng), 0.3 * u(rng), 0.003 * u(rng), 0.3 * u(rng),
                       P.speed_mps * (1.0 + 0.2 * u(rng))});
    P.box_lo_W.emplace_back(x - 600.0, -600.0);
    P.box_hi_W.emplace_back(x + 600.0, 600.0);
    if (k < intervals) P.orders.push_back(0.3 * u(rng));
  }
  for (int k = 0; k < intervals; ++k) {
    for (int i = 0; i < substeps; ++i) {
      SubPoint& sp = P.sub[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
      const double x = (k + (i + 1.0) / substeps) * P.h0_s * P.speed_mps;
      const double t = (k + (i + 1.0) / substeps) * P.h0_s;
      for (int q = 0; q < 2; ++q) {
        HalfPlane hp;
        hp.n_W = Eigen::Vector2d(u(rng), u(rng)).normalized();
        hp.b_m = hp.n_W.dot(Eigen::Vector2d(x, 0.0)) - 400.0 * (1.5 + u(rng));
        hp.b_rate_mps = q == 1 ? 3.0 * u(rng) : 0.0;
        hp.t_ref_s = t;
        sp.planes.push_back(hp);
      }
      for (TermKind kind :
           {TermKind::area_in_own, TermKind::target_in_own, TermKind::own_in_target}) {
        DomainTerm d;
        d.kind = kind;
        d.fore_m = 1500.0 + 500.0 * u(rng);
        d.aft_m = 400.0 + 100.0 * u(rng);
        d.starb_m = 700.0 + 200.0 * u(rng);
        d.port_m = 500.0 + 100.0 * u(rng);
        d.k = 2.0 + u(rng);
        if (kind != TermKind::own_in_target) {  // the own domain's radii depend on the rudder
          d.fore_slope = 40.0 + 10.0 * u(rng);
          d.aft_slope = 10.0 + 2.0 * u(rng);
          d.starb_slope = 20.0 + 5.0 * u(rng);
          d.port_slope = 15.0 + 5.0 * u(rng);
        }
        // Intruders beside the path, never at a domain's centre (there the gauge is a cone, not
        // differentiable; in a real problem that would be a collision, which the constraints
        // exclude).
        const auto beside = [&]() {
          const double a = u(rng);
          return (a >= 0.0 ? 1.0 : -1.0) * (400.0 + 300.0 * std::abs(a));
        };
        d.target_p_W = Eigen::Vector2d(x + 300.0 * u(rng), beside());
        d.target_v_W = Eigen::Vector2d(4.0 * u(rng), 4.0 * u(rng));
        d.target_psi_rad = 3.0 * u(rng);
        d.point = kind == TermKind::area_in_own ? Eigen::Vector2d(x + 400.0 * u(rng), beside())
                                                : Eigen::Vector2d(100.0 * u(rng), 20.0 * u(rng));
        d.t_ref_s = t;
        sp.terms.push_back(d);
      }
    }
  }
  return P;
}

}  // namespace dqsd::smooth::testing
