#include "dqsd/core/circumstance_submodel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dqsd {

void validate(const Circumstances& omega) {
  const std::pair<const char*, double> parts[] = {{"visibility", omega.visibility},
                                                  {"wind", omega.wind},
                                                  {"wave", omega.wave},
                                                  {"congestion", omega.congestion}};
  for (const auto& [name, value] : parts) {
    if (!std::isfinite(value) || value < 0.0 || value > 1.0) {
      throw std::invalid_argument(std::string("circumstance ") + name + " = " +
                                  std::to_string(value) + " is outside [0, 1] (paper Table 2)");
    }
  }
}

FuzzyRuleBase FuzzyRuleBase::paper_default() {
  constexpr double kSigma = 0.5;                                          // §3.3
  constexpr std::array<double, 5> kB = {0.6, 0.8, 1.0, 1.2, 1.4};         // §3.3 singletons
  constexpr std::array<double, 4> kAdverseCentre = {0.0, 1.0, 1.0, 1.0};  // §5.2
  FuzzyRuleBase base;
  for (std::size_t i = 0; i < 4; ++i) {
    base.sets[i] = {FuzzySet{1.0 - kAdverseCentre[i], kSigma}, FuzzySet{kAdverseCentre[i], kSigma}};
  }
  for (int mask = 0; mask < 16; ++mask) {
    FuzzyRule rule;
    int adverse = 0;
    for (int i = 0; i < 4; ++i) {
      rule.antecedent[static_cast<std::size_t>(i)] = (mask >> i) & 1;
      adverse += (mask >> i) & 1;
    }
    rule.consequent = kB[static_cast<std::size_t>(adverse)];
    base.rules.push_back(rule);
  }
  return base;
}

CircumstanceSubmodel::CircumstanceSubmodel(FuzzyRuleBase rules) : base_(std::move(rules)) {
  for (std::size_t i = 0; i < 4; ++i) {
    if (base_.sets[i].empty() || base_.sets[i].size() > kMaxSetsPerInput) {
      throw std::invalid_argument("fuzzy input " + std::to_string(i) + " needs 1 to " +
                                  std::to_string(kMaxSetsPerInput) + " sets, has " +
                                  std::to_string(base_.sets[i].size()));
    }
    for (const FuzzySet& set : base_.sets[i]) {
      if (!std::isfinite(set.centre) || !std::isfinite(set.sigma) || set.sigma <= 0.0) {
        throw std::invalid_argument("fuzzy set of input " + std::to_string(i) +
                                    " needs a finite centre and sigma > 0, got sigma " +
                                    std::to_string(set.sigma));
      }
    }
  }
  for (const FuzzyRule& rule : base_.rules) {
    for (std::size_t i = 0; i < 4; ++i) {
      const int j = rule.antecedent[i];
      if (j < 0 || j >= static_cast<int>(base_.sets[i].size())) {
        throw std::invalid_argument("fuzzy rule refers to set " + std::to_string(j) + " of input " +
                                    std::to_string(i) + ", which does not exist");
      }
    }
  }
  if (base_.rules.empty()) throw std::invalid_argument("fuzzy rule base has no rules");
}

double CircumstanceSubmodel::C(const Circumstances& omega) const {
  validate(omega);
  const std::array<double, 4> w = omega.as_array();
  // Memberships first (eq. 22), once per set, then the rule activations (eq. 25).
  std::array<std::array<double, kMaxSetsPerInput>, 4> mu{};
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < base_.sets[i].size(); ++j) {
      const FuzzySet& s = base_.sets[i][j];
      mu[i][j] = std::exp(-(w[i] - s.centre) * (w[i] - s.centre) / (s.sigma * s.sigma));
    }
  }
  double num = 0.0, den = 0.0;
  for (const FuzzyRule& rule : base_.rules) {
    double phi = 1.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const auto j = static_cast<std::size_t>(rule.antecedent[i]);
      phi *= mu[i][j];
    }
    num += rule.consequent * phi;  // eq. (24)
    den += phi;
  }
  return num / den;
}

double CircumstanceSubmodel::max_C() const {
  double c = -std::numeric_limits<double>::infinity();
  for (const FuzzyRule& rule : base_.rules) c = std::max(c, rule.consequent);
  return c;
}

}  // namespace dqsd
