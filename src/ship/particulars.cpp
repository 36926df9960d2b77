#include "dqsd/ship/particulars.hpp"

#include <cmath>
#include <stdexcept>

#include "dqsd/units.hpp"

namespace dqsd::ship {
namespace {

void require(bool ok, const Particulars& p, const std::string& field, double value,
             const std::string& rule) {
  if (!ok) {
    throw std::invalid_argument("ship '" + p.name + "': " + field + " = " + std::to_string(value) +
                                " is invalid (" + rule + ")");
  }
}

void require_positive(const Particulars& p, const std::string& field, double value) {
  require(std::isfinite(value) && value > 0.0, p, field, value, "must be finite and > 0");
}

}  // namespace

void validate(const Particulars& p) {
  require_positive(p, "length_m", p.length_m);
  require_positive(p, "beam_m", p.beam_m);
  require_positive(p, "draft_m", p.draft_m);
  require_positive(p, "displacement_m3", p.displacement_m3);
  require_positive(p, "block_coefficient", p.block_coefficient);
  require(p.block_coefficient <= 1.0, p, "block_coefficient", p.block_coefficient, "must be <= 1");
  require_positive(p, "design_speed", p.design_speed_mps);
  require_positive(p, "rudder.area_m2", p.rudder.area_m2);
  require_positive(p, "rudder.height_m", p.rudder.height_m);
  require_positive(p, "rudder.max", p.rudder.max_rad);
  require(p.rudder.max_rad < 0.5 * units::kPi, p, "rudder.max (rad)", p.rudder.max_rad,
          "must be < 90°");
  require_positive(p, "rudder.rate", p.rudder.rate_rad_s);
  require_positive(p, "rudder.time_constant_s", p.rudder.time_constant_s);
}

}  // namespace dqsd::ship
