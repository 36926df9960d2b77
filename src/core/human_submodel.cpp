#include "dqsd/core/human_submodel.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dqsd {

void validate(const NavigatorState& xi) {
  const std::pair<const char*, double> parts[] = {
      {"skill", xi.skill}, {"physical", xi.physical}, {"mental", xi.mental}};
  for (const auto& [name, value] : parts) {
    if (!std::isfinite(value) || value < -1.0 || value > 0.0) {
      throw std::invalid_argument(std::string("navigator ") + name + " = " + std::to_string(value) +
                                  " is outside [-1, 0] (paper Table 2)");
    }
  }
}

HumanSubmodel::HumanSubmodel(std::array<double, 3> gamma) {
  double eta = 0.0;  // η = ‖Γ‖₁, eq. (21)
  for (double g : gamma) {
    if (!std::isfinite(g) || g <= 0.0) {
      throw std::invalid_argument("human submodel weight gamma must be > 0 (eq. 20), got " +
                                  std::to_string(g));
    }
    eta += g;
  }
  for (std::size_t i = 0; i < 3; ++i) gamma_over_eta_[i] = gamma[i] / eta;
}

double HumanSubmodel::reliability(const NavigatorState& xi) const {
  validate(xi);
  // ρ/η with ρ = -Γᵀ Ξ (eq. 20 and §5.1), β = 1.
  const double rho_over_eta = -(gamma_over_eta_[0] * xi.skill + gamma_over_eta_[1] * xi.physical +
                                gamma_over_eta_[2] * xi.mental);
  return std::exp(std::exp(-rho_over_eta) - 1.0);  // eq. (19)
}

double HumanSubmodel::k(const NavigatorState& xi) const {
  return 1.0 / reliability(xi);
}  // eq. (21)

}  // namespace dqsd
