#include <cmath>
#include <stdexcept>

#include "dqsd/ship/ship.hpp"

namespace dqsd::ship {
namespace {

constexpr double kKnot = 1852.0 / 3600.0;
constexpr double kDeg = M_PI / 180.0;

/// Eq. (13) gear: |δ| <= 35°, |δ̇| <= 3°/s, T_E = 2.5 s.
RudderParticulars paper_gear(double area_m2, double height_m) {
  return {area_m2, height_m, 35.0 * kDeg, 3.0 * kDeg, 2.5};
}

}  // namespace

Ship make_ship(const Particulars& particulars, DerivativeMethod method) {
  validate(particulars);
  Ship s;
  s.particulars = particulars;
  s.method = method;
  switch (method) {
    case DerivativeMethod::kijima1990: s.derivatives = kijima1990(particulars); break;
    case DerivativeMethod::clarke1983: s.derivatives = clarke1983(particulars); break;
    case DerivativeMethod::explicit_values:
      throw std::invalid_argument("make_ship: explicit derivatives must be given, not computed");
  }
  validate(s.derivatives, particulars.name);
  return s;
}

std::vector<std::string> preset_names() { return {"esso-osaka", "esso-osaka-crane1979"}; }

Ship preset(const std::string& name) {
  if (name == "esso-osaka") {
    // The paper's Table 1 (the Van Berlekom & Goddard 1972 tanker particulars, DESIGN.md §5.8).
    // Table 1 lacks the rudder: area from Crane (1979) trials ship, 119.8 m² (estimate); height
    // 0.76 d, the KVLCC2 ratio H_R/d = 15.8/20.8 (Yasukawa & Yoshimura 2015) (estimate).
    Particulars p{"esso-osaka", 304.8, 47.17, 18.46, 220000.0, 0.83, 16.0 * kKnot,
                  paper_gear(119.8, 0.76 * 18.46)};
    Ship s = make_ship(p, DerivativeMethod::kijima1990);
    s.estimated = {"rudder.area_m2 = 119.8 (Crane 1979 trials ship)",
                   "rudder.height_m = 0.76 d (KVLCC2 ratio)"};
    return s;
  }
  if (name == "esso-osaka-crane1979") {
    // Crane (1979) full-scale trials ship: L 325 m, B 53 m, d 21.73 m, C_b 0.831, A_R 119.8 m².
    // ∇ = C_b L B d; 16 kn approach speed as in the paper; rudder height 0.76 d (estimate).
    const double L = 325.0, B = 53.0, d = 21.73, cb = 0.831;
    Particulars p{"esso-osaka-crane1979", L, B, d, cb * L * B * d, cb, 16.0 * kKnot,
                  paper_gear(119.8, 0.76 * d)};
    Ship s = make_ship(p, DerivativeMethod::kijima1990);
    s.estimated = {"displacement_m3 = C_b L B d", "rudder.height_m = 0.76 d (KVLCC2 ratio)"};
    return s;
  }
  std::string names;
  for (const auto& n : preset_names()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown ship preset '" + name + "' (known: " + names + ")");
}

}  // namespace dqsd::ship
