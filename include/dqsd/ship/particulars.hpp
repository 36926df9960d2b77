#pragma once
// Principal particulars of a ship and its steering gear (SI units).
#include <string>

namespace dqsd::ship {

/// Rudder and steering gear. Eq. (13): T_E δ̇ + δ = δ₀ with |δ| <= max_rad and |δ̇| <= rate_rad_s.
struct RudderParticulars {
  double area_m2 = 0.0;          ///< movable rudder area A_R
  double height_m = 0.0;         ///< rudder span H_R (sets the aspect ratio H_R² / A_R)
  double max_rad = 0.0;          ///< |δ| limit, 35° in eq. (13)
  double rate_rad_s = 0.0;       ///< |δ̇| limit, 3°/s in eq. (13)
  double time_constant_s = 0.0;  ///< T_E, 2.5 s in eq. (13)
};

/// Stationary parameters Θ_Sta of the paper's Table 2, plus the rudder.
struct Particulars {
  std::string name;
  double length_m = 0.0;           ///< L, length between perpendiculars
  double beam_m = 0.0;             ///< B
  double draft_m = 0.0;            ///< d
  double displacement_m3 = 0.0;    ///< ∇
  double block_coefficient = 0.0;  ///< C_b
  double design_speed_mps = 0.0;   ///< u₀
  RudderParticulars rudder;
};

/// Throws std::invalid_argument naming the field and value when a particular is not finite, not
/// positive, or out of its physical range (C_b in (0, 1], rudder limit in (0°, 90°)).
void validate(const Particulars& particulars);

}  // namespace dqsd::ship
