#pragma once
// A ship: particulars plus the hydrodynamic derivatives its motion models use.
#include <string>
#include <vector>

#include "dqsd/ship/derivatives.hpp"
#include "dqsd/ship/particulars.hpp"

namespace dqsd::ship {

struct Ship {
  Particulars particulars;
  Derivatives derivatives;
  DerivativeMethod method = DerivativeMethod::kijima1990;
  /// Values that are estimates rather than data of the source, in words (shown by the CLI/README).
  std::vector<std::string> estimated;
};

/// A ship whose derivatives come from a regression (validates the particulars).
Ship make_ship(const Particulars& particulars, DerivativeMethod method);

/// The preset names: "esso-osaka" (default, the paper's Table 1) and "esso-osaka-crane1979".
std::vector<std::string> preset_names();

/// A preset by name; throws std::invalid_argument listing the names for an unknown one.
Ship preset(const std::string& name);

/// The default ship of the CLI and the paper: "esso-osaka".
inline const char* default_preset_name() { return "esso-osaka"; }

}  // namespace dqsd::ship
