#pragma once
// The part of the world a route picture shows (issue #32 item 4): the route with its start and
// goal, and every target's track while the target is within the observation range of the own
// ship until it would run aground, widened on its short side to an aspect ratio of at most
// kMaxPictureAspect. The chart is drawn over the whole frame but does not set it: an open-sea
// encounter is framed on the ships meeting, not on a strip along the route.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "dqsd/plan/trajectory.hpp"
#include "dqsd/world/routeing_index.hpp"
#include "dqsd/world/scenario.hpp"

namespace dqsd::io {

/// The longer side of a route picture's frame is at most this many times the shorter.
constexpr double kMaxPictureAspect = 2.0;

/// A W-frame rectangle (x north, y east).
struct PictureFrame {
  Eigen::Vector2d lo_W{0.0, 0.0}, hi_W{0.0, 0.0};
  double north_m() const { return hi_W.x() - lo_W.x(); }
  double east_m() const { return hi_W.y() - lo_W.y(); }
  /// max(east, north) / min(east, north).
  double aspect() const;
  bool contains(const Eigen::Vector2d& p_W) const;
};

/// The frame of the route's picture. The own ship's track is `route` (by its knots' times); an
/// empty route stands for the straight line from the start to the goal at the own ship's speed
/// (a scenario drawn alone). `also` (e.g. the planner's route before smoothing) is framed too.
/// A target counts while its distance to the own ship at the same instant is at most
/// observation_range_m (sampled at least every 10 s, at 400 instants or more), up to the first
/// instant it is on the chart's land (a ferry's constant-course prediction that runs on across
/// the coast is drawn, but not framed beyond it). The extent is
/// padded by 5 % and 2 km on every side, then its short side is widened about its middle to
/// reach kMaxPictureAspect. observation_range_m not finite or negative: std::invalid_argument.
PictureFrame picture_frame(const world::Scenario& scenario, const plan::Trajectory& route,
                           double observation_range_m, const plan::Trajectory& also = {});

/// The direction arrows a route picture and the browser replay draw on the chart's directed
/// routeing areas (lanes, one-way fairways): at three points along each area's axis (its middle
/// and 30 % of its extent either side) that lie inside it, from tail to head, 8 % of the extent
/// or max_half_m either side of the point, whichever is less; two arrows from the point, one
/// each way, for a two-way area.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> routeing_arrows(
    const world::RouteingIndex& index, double max_half_m);

}  // namespace dqsd::io
