#include "dqsd/ship/derivatives.hpp"

#include <cmath>
#include <stdexcept>

#include "dqsd/units.hpp"

namespace dqsd::ship {

std::string to_string(DerivativeMethod method) {
  switch (method) {
    case DerivativeMethod::explicit_values:
      return "explicit";
    case DerivativeMethod::kijima1990:
      return "kijima1990";
    case DerivativeMethod::clarke1983:
      return "clarke1983";
  }
  return "unknown";
}

double nondimensional_mass(const Particulars& p) {
  return 2.0 * p.displacement_m3 / (p.length_m * p.length_m * p.draft_m);
}

namespace {
// Named constants of common_mass_terms(), each with its source in the header.
constexpr double kYawGyrationRadiusOverL = 0.25;
constexpr double kSurgeAddedMassRatio = 0.05;
constexpr double kHullRudderInteraction_aH = 0.312;
constexpr double kHullRudderInteraction_xH = -0.464;
constexpr double kRudderPosition_xR = -0.5;
}  // namespace

void common_mass_terms(const Particulars& p, Derivatives& d) {
  const double L = p.length_m, B = p.beam_m, T = p.draft_m, Cb = p.block_coefficient;
  const double F = units::kPi * T / L;
  d.m = nondimensional_mass(p);
  d.Izz = d.m * kYawGyrationRadiusOverL * kYawGyrationRadiusOverL;
  d.mx = kSurgeAddedMassRatio * d.m;
  d.my = F * (1.0 + 0.16 * Cb * B / T - 5.1 * (B / L) * (B / L));
  d.Jzz = F * (1.0 / 12.0 + 0.017 * Cb * B / T - 0.33 * B / L);
  const double aspect = p.rudder.height_m * p.rudder.height_m / p.rudder.area_m2;
  const double f_alpha = 6.13 * aspect / (aspect + 2.25);
  const double area_ratio = p.rudder.area_m2 / (L * T);
  d.Ydelta = -(1.0 + kHullRudderInteraction_aH) * f_alpha * area_ratio;
  d.Ndelta = -(kRudderPosition_xR + kHullRudderInteraction_aH * kHullRudderInteraction_xH) *
             f_alpha * area_ratio;
}

NonlinearDerivatives kijima1990_nonlinear(const Particulars& p) {
  const double L = p.length_m, B = p.beam_m, T = p.draft_m, Cb = p.block_coefficient;
  const double cbl = Cb * B / L;
  NonlinearDerivatives n;
  n.Y_bb = 2.5 * T * (1.0 - Cb) / B + 0.5;
  n.Y_rr = 0.343 * T * Cb / B - 0.07;
  n.Y_bbr = 1.5 * T * Cb / B - 0.65;
  n.Y_brr = 5.95 * T * (1.0 - Cb) / B;
  n.N_bb = -0.96 * T * (1.0 - Cb) / B + 0.066;
  n.N_rr = 0.5 * cbl - 0.09;
  n.N_bbr = -(57.5 * cbl * cbl - 18.4 * cbl + 1.6);
  n.N_brr = -(0.5 * T * Cb / B - 0.05);
  return n;
}

Derivatives kijima1990(const Particulars& p) {
  validate(p);
  Derivatives d;
  common_mass_terms(p, d);
  const double k = 2.0 * p.draft_m / p.length_m;
  const double cbl = p.block_coefficient * p.beam_m / p.length_m;
  d.Yv = -(0.5 * units::kPi * k + 1.4 * cbl);
  d.Yr = (d.m + d.mx) - 1.5 * cbl;
  d.Nv = -k;
  d.Nr = -0.54 * k + k * k;
  d.nonlinear = kijima1990_nonlinear(p);
  return d;
}

Derivatives clarke1983(const Particulars& p) {
  validate(p);
  Derivatives d;
  common_mass_terms(p, d);
  const double L = p.length_m, B = p.beam_m, T = p.draft_m, Cb = p.block_coefficient;
  const double F = units::kPi * T / L;
  d.Yv = -F * (1.0 + 0.4 * Cb * B / T);
  d.Yr = -F * (-0.5 + 2.2 * B / L - 0.080 * B / T);
  d.Nv = -F * (0.5 + 2.4 * T / L);
  d.Nr = -F * (0.25 + 0.039 * B / T - 0.56 * B / L);
  d.nonlinear = kijima1990_nonlinear(p);
  return d;
}

void validate(const Derivatives& d, const std::string& ship_name) {
  const auto fail = [&](const std::string& field, double value, const std::string& rule) {
    throw std::invalid_argument("ship '" + ship_name + "': derivatives." + field + " = " +
                                std::to_string(value) + " is invalid (" + rule + ")");
  };
  const std::pair<const char*, double> all[] = {
      {"m", d.m},     {"mx", d.mx},         {"my", d.my},        {"Izz", d.Izz},
      {"Jzz", d.Jzz}, {"Yv", d.Yv},         {"Yr", d.Yr},        {"Nv", d.Nv},
      {"Nr", d.Nr},   {"Ydelta", d.Ydelta}, {"Ndelta", d.Ndelta}};
  for (const auto& [field, value] : all) {
    if (!std::isfinite(value)) fail(field, value, "must be finite");
  }
  if (d.m <= 0.0) fail("m", d.m, "must be > 0");
  if (d.Izz <= 0.0) fail("Izz", d.Izz, "must be > 0");
  if (d.m + d.my <= 0.0) fail("my", d.my, "m + my must be > 0");
  if (d.Izz + d.Jzz <= 0.0) fail("Jzz", d.Jzz, "Izz + Jzz must be > 0");
  if (d.Yv >= 0.0) fail("Yv", d.Yv, "sway damping must be < 0");
  if (d.Nr >= 0.0) fail("Nr", d.Nr, "yaw damping must be < 0");
  if (d.Ndelta == 0.0) fail("Ndelta", d.Ndelta, "the rudder must produce a yaw moment");
}

}  // namespace dqsd::ship
