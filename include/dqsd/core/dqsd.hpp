#pragma once
// The Dynamic Quaternion Ship Domain, eq. (6): DQSD(t) = f(C(Ω(t)) Q(Θ(t)), k(Ξ(t))).
#include "dqsd/core/circumstance_submodel.hpp"
#include "dqsd/core/human_submodel.hpp"
#include "dqsd/core/ship_submodel.hpp"
#include "dqsd/domain/qsd.hpp"

namespace dqsd {

/// Everything the DQSD depends on at one instant.
struct DqsdInputs {
  double speed_mps = 0.0;         ///< V, Θ_Dyn
  double rudder_order_rad = 0.0;  ///< δ₀, Θ_Dyn
  NavigatorState navigator;       ///< Ξ
  Circumstances conditions;       ///< Ω
};

struct DqsdParameters {
  ShipSubmodelOutput ship;  ///< Q(Θ) and how it was obtained
  double C = 1.0;           ///< C(Ω), eq. (24)
  double k = 1.0;           ///< k(Ξ), eq. (21)

  /// The scalable quaternion C·Q of eq. (6).
  domain::Radii radii() const { return ship.Q.scaled(C); }
  domain::Qsd domain() const { return domain::Qsd(radii(), k); }
};

/// The three submodels together. Immutable after construction; evaluate() is thread-safe.
class DqsdModel {
 public:
  explicit DqsdModel(ShipSubmodel ship, HumanSubmodel human = HumanSubmodel(),
                     CircumstanceSubmodel circumstance = CircumstanceSubmodel());

  DqsdParameters evaluate(const DqsdInputs& in) const;

  const ShipSubmodel& ship_submodel() const { return ship_; }
  const HumanSubmodel& human_submodel() const { return human_; }
  const CircumstanceSubmodel& circumstance_submodel() const { return circumstance_; }

 private:
  ShipSubmodel ship_;
  HumanSubmodel human_;
  CircumstanceSubmodel circumstance_;
};

}  // namespace dqsd
