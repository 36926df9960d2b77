#include "dqsd/core/ship_submodel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dqsd/motion/turning.hpp"

namespace dqsd {

std::string to_string(ManoeuvreMethod method) {
  return method == ManoeuvreMethod::analytic ? "analytic eq. (11)-(12)"
                                             : "simulated turn, nonlinear yaw model";
}

ShipSubmodel::ShipSubmodel(ship::Ship ship, ShipSubmodelOptions options)
    : ship_(std::move(ship)),
      options_(options),
      gear_(ship::SteeringGear::of(ship_.particulars.rudder)) {
  if (!(options_.alpha > 0.0 && options_.alpha <= 1.0)) {
    throw std::invalid_argument("COLREGs factor alpha must be in (0, 1] (eq. 15), got " +
                                std::to_string(options_.alpha));
  }
  stable_ = ship::nomoto_parameters(ship_.derivatives, ship_.particulars.length_m,
                                    ship_.particulars.design_speed_mps)
                .course_stable();
  if (stable_) return;
  const int ns = options_.table_speed_count, nd = options_.table_rudder_count;
  table_.resize(static_cast<std::size_t>(ns * nd));
  for (int i = 0; i < ns; ++i) {
    const double v = options_.table_min_speed_mps +
                     (options_.table_max_speed_mps - options_.table_min_speed_mps) * i / (ns - 1);
    for (int j = 0; j < nd; ++j) {
      // Uniform in 1/δ: A_d and D go roughly as 1/δ (eq. 11-12), so they are nearly linear there.
      const double inv = 1.0 / gear_.max_rad +
                         (1.0 / options_.small_rudder_rad - 1.0 / gear_.max_rad) * j / (nd - 1);
      table_[static_cast<std::size_t>(i * nd + j)] = simulated_turn(v, 1.0 / inv, true);
    }
  }
}

ShipSubmodel::TurnGeometry ShipSubmodel::analytic_turn(double speed_mps, double rudder_rad) const {
  const auto n = ship::nomoto_parameters(ship_.derivatives, ship_.particulars.length_m, speed_mps);
  const double kd = std::abs(n.K_per_s * rudder_rad);
  TurnGeometry g;
  g.turning_diameter_m = 2.0 * speed_mps / kd;  // eq. (11)
  g.advance_m = speed_mps * (n.T1_plus_T2_s - n.T3_s + 0.5 * gear_.rudder_time_t1(rudder_rad) +
                             1.0 / kd);  // eq. (12)
  return g;
}

ShipSubmodel::TurnGeometry ShipSubmodel::simulated_turn(double speed_mps, double rudder_rad,
                                                        bool nonlinear) const {
  const motion::SwayYawModel model(
      ship_, speed_mps, nonlinear ? motion::YawTerms::with_nonlinear : motion::YawTerms::linear);
  motion::TurningOptions opt;
  opt.step_s = options_.simulation_step_s;
  opt.stop_at_90 = true;
  const motion::TurningCircle turn = motion::simulate_turning_circle(model, rudder_rad, opt);
  const double r_guess = turn.steady_yaw_rate_radps;
  const motion::SteadyTurn steady = motion::solve_steady_turn(model, rudder_rad, 0.0, r_guess);
  if (!steady.converged || steady.r_radps * rudder_rad <= 0.0 || turn.advance_m <= 0.0) {
    throw std::runtime_error(
        "ship '" + ship_.particulars.name + "': simulated turn did not settle at speed " +
        std::to_string(speed_mps) + " m/s, rudder " + std::to_string(rudder_rad) + " rad");
  }
  TurnGeometry g;
  g.advance_m = turn.advance_m;
  g.turning_diameter_m = 2.0 * std::hypot(speed_mps, steady.v_mps) / std::abs(steady.r_radps);
  return g;
}

ShipSubmodel::TurnGeometry ShipSubmodel::interpolate(double speed_mps, double rudder_rad) const {
  const int ns = options_.table_speed_count, nd = options_.table_rudder_count;
  const auto locate = [](double value, double lo, double hi, int count, int& index, double& w) {
    const double u = std::clamp((value - lo) / (hi - lo), 0.0, 1.0) * (count - 1);
    index = std::min(static_cast<int>(u), count - 2);
    w = u - index;
  };
  int i = 0, j = 0;
  double wi = 0.0, wj = 0.0;
  locate(speed_mps, options_.table_min_speed_mps, options_.table_max_speed_mps, ns, i, wi);
  locate(1.0 / rudder_rad, 1.0 / gear_.max_rad, 1.0 / options_.small_rudder_rad, nd, j, wj);
  const auto at = [&](int a, int b) { return table_[static_cast<std::size_t>(a * nd + b)]; };
  const TurnGeometry g00 = at(i, j), g01 = at(i, j + 1), g10 = at(i + 1, j), g11 = at(i + 1, j + 1);
  const auto mix = [&](double a, double b, double c, double d) {
    return (1 - wi) * ((1 - wj) * a + wj * b) + wi * ((1 - wj) * c + wj * d);
  };
  return {mix(g00.advance_m, g01.advance_m, g10.advance_m, g11.advance_m),
          mix(g00.turning_diameter_m, g01.turning_diameter_m, g10.turning_diameter_m,
              g11.turning_diameter_m)};
}

ShipSubmodelOutput ShipSubmodel::evaluate(double speed_mps, double rudder_order_rad) const {
  if (!std::isfinite(speed_mps) || speed_mps <= 0.0) {
    throw std::invalid_argument("ship submodel: speed must be finite and > 0 m/s, got " +
                                std::to_string(speed_mps));
  }
  if (!std::isfinite(rudder_order_rad)) {
    throw std::invalid_argument("ship submodel: rudder order must be finite, got " +
                                std::to_string(rudder_order_rad));
  }
  ShipSubmodelOutput out;
  // §5.5: below Δ the domain is the one at Δ; above the limit the gear clamps the order.
  out.rudder_used_rad =
      std::clamp(std::abs(rudder_order_rad), options_.small_rudder_rad, gear_.max_rad);
  out.t1_s = gear_.rudder_time_t1(out.rudder_used_rad);
  out.nomoto = ship::nomoto_parameters(ship_.derivatives, ship_.particulars.length_m, speed_mps);
  TurnGeometry g;
  if (stable_) {
    out.method = ManoeuvreMethod::analytic;
    g = analytic_turn(speed_mps, out.rudder_used_rad);
  } else {
    out.method = ManoeuvreMethod::simulated_turn;
    g = interpolate(speed_mps, out.rudder_used_rad);
  }
  out.advance_m = g.advance_m;
  out.turning_diameter_m = g.turning_diameter_m;
  const double L = ship_.particulars.length_m, B = ship_.particulars.beam_m;
  out.Q = {L + g.advance_m,                                   // eq. (15) R_fore
           L + 0.5 * g.turning_diameter_m,                    // eq. (15) R_aft
           B + 0.5 * g.turning_diameter_m,                    // eq. (15) R_starb
           B + 0.5 * options_.alpha * g.turning_diameter_m};  // eq. (15) R_port
  return out;
}

}  // namespace dqsd
