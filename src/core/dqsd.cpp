#include "dqsd/core/dqsd.hpp"

namespace dqsd {

DqsdModel::DqsdModel(ShipSubmodel ship, HumanSubmodel human, CircumstanceSubmodel circumstance)
    : ship_(std::move(ship)), human_(human), circumstance_(std::move(circumstance)) {}

DqsdParameters DqsdModel::evaluate(const DqsdInputs& in) const {
  DqsdParameters p;
  p.ship = ship_.evaluate(in.speed_mps, in.rudder_order_rad);  // eq. (14)-(15)
  p.k = human_.k(in.navigator);                                // eq. (21)
  p.C = circumstance_.C(in.conditions);                        // eq. (24)
  return p;
}

}  // namespace dqsd
