#include "dqsd/world/target_domain.hpp"

#include <algorithm>

#include "dqsd/domain/wang_qsd.hpp"

namespace dqsd::world {

TargetDomain::TargetDomain(const TargetShip& target, const ShipSubmodel* ship_model,
                           const HumanSubmodel& human, double max_C) {
  const double speed = std::max(target.speed_mps, kMinDomainSpeed_mps);
  Q_ = ship_model ? ship_model->evaluate(speed, 0.0).Q
                  : domain::wang_radii(target.length_m, speed / units::kKnot_mps);  // eq. (4)-(5)
  k_ = human.k(target.navigator);
  reach_bound_m_ = max_C * std::max({Q_.fore_m, Q_.aft_m, Q_.starb_m, Q_.port_m});
}

}  // namespace dqsd::world
