#pragma once
// Circumstances Ω(x, y, t) and navigator state Ξ(t) from a scenario.
#include <optional>
#include <string>
#include <vector>

#include "dqsd/core/circumstance_submodel.hpp"
#include "dqsd/core/human_submodel.hpp"
#include "dqsd/domain/polygon.hpp"

namespace dqsd::world {

/// Some of the four circumstance values; the others are left as they are.
struct CircumstanceOverride {
  std::optional<double> visibility, wind, wave, congestion;
  void apply(Circumstances& c) const;
};

struct ConditionChange {
  double t_s = 0.0;  ///< from this time on
  CircumstanceOverride values;
};

struct ConditionZone {
  std::string name;
  domain::Polygon polygon_W;  ///< counter-clockwise
  CircumstanceOverride values;
};

/// Ω(x, y, t): the base values, changed by the schedule entries whose time has come (in order),
/// then by every zone containing the point (in order). `congestion_auto` replaces ω₄ by the
/// traffic density around the point (World computes it: min(1, N/10) for N targets within 3 nm;
/// a stated convention, not from the paper).
struct ConditionField {
  Circumstances base;
  std::vector<ConditionChange> schedule;
  std::vector<ConditionZone> zones;
  bool congestion_auto = false;

  Circumstances at(const Eigen::Vector2d& p_W, double t_s) const;
};

/// Ξ(t): piecewise constant; entry i holds from its t_s until the next entry's.
struct NavigatorSchedule {
  struct Entry {
    double t_s = 0.0;
    NavigatorState state;
  };
  std::vector<Entry> entries;  ///< sorted by t_s; the first applies before its time too

  NavigatorState at(double t_s) const;
};

}  // namespace dqsd::world
