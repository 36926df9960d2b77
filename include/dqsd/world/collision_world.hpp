#pragma once
// The static chart as collision geometry (FCL in src/world/collision_world.cpp only).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dqsd/domain/polygon.hpp"
#include "dqsd/world/map.hpp"

namespace dqsd::world {

/// Convex pieces of every map area (convex_decomposition) as FCL convex prisms in a dynamic AABB
/// tree (broad phase), queried with the own hull and the own domain. The tree is only read by
/// queries; what a query poses (the hull, a box) lives in a Probe. The queries without a Probe
/// use the CollisionWorld's own and are not thread-safe; with one Probe per thread (World has its
/// own), several threads may query one CollisionWorld.
class CollisionWorld {
 public:
  /// The objects a query poses: the own hull and a box (FCL inside).
  class Probe {
   public:
    ~Probe();
    Probe(Probe&&) noexcept;
    Probe& operator=(Probe&&) noexcept;

   private:
    friend class CollisionWorld;
    struct Impl;
    explicit Probe(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
  };

  /// hull_B: the own hull in its body frame (convex, counter-clockwise).
  CollisionWorld(const Map& map, const domain::Polygon& hull_B);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// A new Probe for this world's hull (one per thread).
  Probe make_probe() const;

  /// Index of an area the hull at (p_W, psi) overlaps, if any.
  std::optional<std::size_t> hull_contact(const Eigen::Vector2d& p_W, double psi_rad) const;
  std::optional<std::size_t> hull_contact(Probe& probe, const Eigen::Vector2d& p_W,
                                          double psi_rad) const;

  /// Distance from the hull to the nearest area (0 in contact; +inf for an empty map).
  double clearance_m(const Eigen::Vector2d& p_W, double psi_rad) const;
  double clearance_m(Probe& probe, const Eigen::Vector2d& p_W, double psi_rad) const;

  /// The convex pieces that overlap a convex region (W frame), by FCL's GJK; in index order (so
  /// that results never depend on where FCL's objects sit in memory).
  std::vector<std::size_t> pieces_overlapping(const domain::Polygon& convex_W) const;

  /// The convex pieces whose bounding boxes overlap the box [lo_W, hi_W] (FCL's broad phase only;
  /// no allocation of shapes per query).
  std::vector<std::size_t> pieces_near(const Eigen::Vector2d& lo_W,
                                       const Eigen::Vector2d& hi_W) const;
  std::vector<std::size_t> pieces_near(Probe& probe, const Eigen::Vector2d& lo_W,
                                       const Eigen::Vector2d& hi_W) const;

  std::size_t piece_count() const;
  const domain::Polygon& piece(std::size_t i) const;
  std::size_t area_of_piece(std::size_t i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dqsd::world
