#pragma once
// Dubins curves (Dubins 1957): the shortest paths of bounded curvature between two poses, as one
// of six words of arcs (L, R) and a straight (S), with the closed forms of Shkel & Lumelsky (2001),
// "Classification of the Dubins set", Robotics and Autonomous Systems 34. Written here because
// OMPL 1.5.2's DubinsStateSpace (built with assertions in Debian) aborts on an internal assertion
// of its LSL word for some pose pairs, seen in RRT*'s nearest-neighbour queries. Poses (x, y, θ)
// with θ measured from +x towards +y.
#include <array>

namespace dqsd::plan::detail {

struct DubinsPath {
  std::array<char, 3> word{'L', 'S', 'L'};  ///< segment kinds
  std::array<double, 3> length{0, 0, 0};    ///< segment lengths in turning radii
  bool valid = false;
  double total() const { return length[0] + length[1] + length[2]; }
};

struct Pose2 {
  double x = 0.0, y = 0.0, theta = 0.0;
};

/// The shortest of the six words from a to b with turning radius rho (lengths in radii).
DubinsPath shortest_dubins(const Pose2& a, const Pose2& b, double rho);

/// The pose at arc length s (metres) along the path from a.
Pose2 dubins_point(const Pose2& a, const DubinsPath& path, double rho, double s_m);

}  // namespace dqsd::plan::detail
