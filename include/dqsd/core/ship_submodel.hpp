#pragma once
// The ship submodel Q(Θ) of the DQSD: eq. (11)-(15) with docs/design.md §5.4-5.7.
#include <string>
#include <vector>

#include "dqsd/domain/qsd.hpp"
#include "dqsd/ship/nomoto.hpp"
#include "dqsd/ship/ship.hpp"
#include "dqsd/ship/steering_gear.hpp"
#include "dqsd/units.hpp"

namespace dqsd {

/// How A_d and D were obtained.
enum class ManoeuvreMethod {
  analytic,        ///< eq. (11)-(12): the linear model is course-stable at this speed
  simulated_turn,  ///< a simulated turn of the yaw model with Kijima's nonlinear terms (§5.7)
};
std::string to_string(ManoeuvreMethod method);

struct ShipSubmodelOutput {
  domain::Radii Q;                  ///< eq. (15), before the zoom C
  double advance_m = 0.0;           ///< A_d
  double turning_diameter_m = 0.0;  ///< D
  double t1_s = 0.0;                ///< t₁ of eq. (12) at the rudder used
  double rudder_used_rad = 0.0;     ///< max(|δ₀|, Δ), clamped to the rudder limit (§5.5)
  ship::NomotoParameters nomoto;    ///< eq. (10) at this speed
  ManoeuvreMethod method = ManoeuvreMethod::analytic;
};

struct ShipSubmodelOptions {
  double alpha = 0.75;                        ///< COLREGs factor of eq. (15), docs/design.md §5.6
  double small_rudder_rad = units::deg(5.0);  ///< Δ of §3.1 and docs/design.md §5.5
  /// Grid of the simulated-turn table (course-unstable ships): speeds and rudder angles.
  double table_min_speed_mps = 2.0 * units::kKnot_mps;
  double table_max_speed_mps = 32.0 * units::kKnot_mps;
  int table_speed_count = 16;
  int table_rudder_count = 13;  ///< from the rudder limit to Δ, uniform in 1/|δ₀|
  double simulation_step_s = 0.5;
};

/// Q(Θ(t)) for one ship. Course-stable at a speed: eq. (11)-(12) in closed form. Course-unstable:
/// A_d is the advance at 90° of a simulated turn (yaw model with Kijima's second-order terms,
/// steering gear of eq. 13), D the diameter 2V/|r| of its steady turn; both are tabulated on a
/// (speed, 1/|δ₀|) grid when the submodel is built and interpolated bilinearly, so that an update
/// costs no simulation. Speeds outside the grid use its nearest edge.
class ShipSubmodel {
 public:
  explicit ShipSubmodel(ship::Ship ship, ShipSubmodelOptions options = {});

  ShipSubmodelOutput evaluate(double speed_mps, double rudder_order_rad) const;

  /// A_d and D by direct simulation (no table), for any ship; used to build the table and by tests.
  struct TurnGeometry {
    double advance_m = 0.0;
    double turning_diameter_m = 0.0;
  };
  TurnGeometry simulated_turn(double speed_mps, double rudder_rad, bool nonlinear) const;

  /// Eq. (11)-(12) in closed form (meaningful when the linear model is course-stable).
  TurnGeometry analytic_turn(double speed_mps, double rudder_rad) const;

  const ship::Ship& ship() const { return ship_; }
  const ShipSubmodelOptions& options() const { return options_; }

 private:
  ship::Ship ship_;
  ShipSubmodelOptions options_;
  ship::SteeringGear gear_;
  bool stable_ = true;  // course stability does not depend on speed (C' is non-dimensional)
  std::vector<TurnGeometry> table_;  // [speed index * rudder count + rudder index]
  TurnGeometry interpolate(double speed_mps, double rudder_rad) const;
};

}  // namespace dqsd
