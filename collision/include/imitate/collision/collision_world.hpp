// Collision queries of the arm against a scene's obstacles: does a posture collide, and how far
// is it from the obstacles (signed: negative distances are penetration depths).
//
// CollisionWorld is immutable and may be shared by any number of threads; each thread owns a
// CollisionWorkspace (the moving FCL objects and all scratch), so queries take no lock. FCL
// (0.7, libccd solver) stays behind the implementation: this header does not include it.
//
// Narrow phase: FCL. A sphere link is an fcl::Sphered; a capsule link goes to FCL as its core
// segment (an fcl::Capsuled of radius 0, centred on its origin along local z, placed from the
// link's two end points) and its radius is subtracted afterwards, which is exact for signed
// distances; a box or cylinder link meets a capsule obstacle's core segment in the same way.
// GJK/EPA then work on polytopes and converge exactly, where GJK against a round capsule stops
// up to 1e-4 m short (measured), and libccd's EPA aborts on an assertion at some overlaps of
// round shapes. Penetration depths come from FCL's analytic sphere intersections, its
// capsule-capsule distance, libccd's EPA (signed distance on: the GST_INDEP solver aborts on
// penetrating shapes, so it is never used), or, for two cylinders, libccd's MPR (FCL's contact
// query).
//
// Culling: before any FCL call, every link-obstacle pair that is looked at gets a cheap lower
// bound on its signed distance (the link segment's box in the obstacle's frame, bounding spheres,
// and exact segment-point and segment-segment distances for sphere and capsule obstacles), then,
// where it is close, the exact segment-box distance. Pairs these prove irrelevant are skipped,
// which never changes an answer (`QueryOptions::cull = false` checks that). With
// `QueryOptions::closed_form` the closed forms also settle collides() and linkClearances()
// where they are exact, so FCL only sees what no closed form decides.
//
// Broad phase (cull on, in worlds with at least CollisionWorldOptions::broad_phase_min_obstacles
// obstacles; collides() and linkClearances()/refineClearances(); distance() always looks at
// every pair): so that a query need not look at every obstacle, the workspace keeps,
// per link, a few partitions of the obstacles, each made at some posture p: the "near" ones,
// whose cheap bound at p was at most a radius, and the smallest cheap bound over the others
// ("far"). At a query posture q, the link's points have moved by at most d = min(lever-arm
// bound, posture-lever bound at p) (see leverArms and postureLevers) since p, so every far
// obstacle's cheap bound (and signed distance) at q is at least (far minimum - sqrt(3) d) while
// that is positive (a box's per-axis gaps each move by at most d). collides() looks at the near
// obstacles only when that is above cull_margin. linkClearances() caps its values at
// cap = max(horizon, 0) + cull_margin + broad_phase_radius (above the horizon, so exact values
// are untouched) and looks at the near obstacles only when that proves every far cheap bound to
// be >= cap; the capped value is then the same as from every obstacle. Otherwise a partition is
// remade at q (one bound per obstacle, which the query then uses; radius: cap +
// broad_phase_radius, or broad_phase_radius + cull_margin for collides()). The partition used
// last is tried first, then the link's others (eight, remade round robin: the rollouts from one
// start pass the same places again). The partitions are an optimisation only: for any sequence
// of postures, every value is bit for bit that of a fresh workspace (so a rollout does not
// depend on the workspace's history), and collides() gives the same answer; against culling
// off, values below the horizon are exact and those above it lower bounds >= horizon, as
// before, only capped. CollisionWorkspace::broadPhaseSkips() and broadPhaseRebuilds() count its
// work. Self-collision pairs are not part of it.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "imitate/collision/arm_geometry.hpp"
#include "imitate/collision/obstacle.hpp"
#include "imitate/core/arm_model.hpp"

namespace imitate {

struct Scene;
class CollisionWorld;

struct CollisionWorldOptions {
  /// Tolerance of FCL's GJK (distance) and EPA (penetration depth) iterations [m].
  double distance_tolerance = 1e-7;
  /// A pair is culled only when its lower bound beats the test by this much [m]: more than
  /// FCL's own error, so culling cannot change an answer.
  double cull_margin = 1e-5;
  /// The broad phase's slack [m] (see "Broad phase" above): linkClearances() values are capped
  /// this far above horizon + cull_margin, and partitions reach this far beyond the cap (for
  /// collides(), beyond the margin). Larger: fewer capped values and longer-lived partitions,
  /// but longer near lists. Never changes a collides() answer or an exact value.
  double broad_phase_radius = 0.05;
  /// The broad phase runs in worlds with at least this many obstacles; with fewer, every query
  /// looks at every obstacle (no partitions, no cap), as the bookkeeping costs more than it
  /// saves there (callgrind, start 23: the Panda scene's 3 obstacles 607k -> 639k instructions
  /// per rollout with it; the 8-obstacle clutter 404k -> 380k, 32 obstacles 615k -> 433k).
  int broad_phase_min_obstacles = 6;
  bool isValid(std::string* error) const;
};

/// Switches of one query.
struct QueryOptions {
  bool cull = true;  ///< skip pairs that bounding volumes prove irrelevant (same answers)
  /// With cull: let exact closed forms (sphere and capsule obstacles, spheres against boxes, a
  /// segment outside a box) decide collides() and give linkClearances() values, so FCL only
  /// sees what they cannot settle (depth inside a box, pairs within cull_margin of touching).
  /// distance() always reports FCL's values.
  bool closed_form = true;
};

/// One link's distance to its nearest obstacle.
struct LinkDistance {
  std::string_view name;  ///< the link's name (a view into the world, which must outlive it)
  /// Signed distance to the nearest obstacle [m]; negative: penetration depth; +inf: none.
  double distance = std::numeric_limits<double>::infinity();
  int obstacle = -1;               ///< index into CollisionWorld::obstacles(), -1 if none
  std::string_view obstacle_name;  ///< its name (a view into the world)
  Eigen::Vector3d point_on_link = Eigen::Vector3d::Zero();      ///< nearest/deepest [m, world]
  Eigen::Vector3d point_on_obstacle = Eigen::Vector3d::Zero();  ///< nearest/deepest [m, world]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< capsule segment start [m, world]
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  ///< capsule segment end (== a: sphere) [m, world]
  double radius = 0.0;                          ///< capsule radius [m]
};

/// One self-collision pair's signed distance.
struct SelfDistance {
  std::string_view first, second;  ///< the two link shapes' names (views into the world)
  double distance = std::numeric_limits<double>::infinity();  ///< [m]; negative: penetration
};

/// Result of CollisionWorld::distance.
struct DistanceResult {
  /// Smallest signed distance over the links [m]; +inf without obstacles.
  double distance = std::numeric_limits<double>::infinity();
  int link = -1;      ///< the nearest link (index into geometry().links), -1 if none
  int obstacle = -1;  ///< the nearest obstacle (index into obstacles()), -1 if none
  std::string_view link_name;
  std::string_view obstacle_name;
  std::vector<LinkDistance> links;  ///< one entry per link, in geometry().links order
  /// Self-collision pairs, in geometry().self_pairs order, and their smallest distance [m]
  /// (+inf without pairs). `distance` above is against the obstacles only.
  std::vector<SelfDistance> self;
  double self_distance = std::numeric_limits<double>::infinity();
  int narrow_phase = 0;  ///< FCL distance calls the query made (measures culling)
};

/// Per-thread scratch of a CollisionWorld. Movable, not copyable.
class CollisionWorkspace {
 public:
  explicit CollisionWorkspace(const CollisionWorld& world);
  ~CollisionWorkspace();
  CollisionWorkspace(CollisionWorkspace&&) noexcept;
  CollisionWorkspace& operator=(CollisionWorkspace&&) noexcept;
  CollisionWorkspace(const CollisionWorkspace&) = delete;
  CollisionWorkspace& operator=(const CollisionWorkspace&) = delete;

  /// Total FCL narrow-phase calls (distance and collide) made with this workspace.
  long narrowPhaseCalls() const;
  /// Link-obstacle pairs looked at so far (culled or not): pairs whose bound was computed, or
  /// that went to FCL without culling. Pairs the broad phase skipped are not counted here.
  long pairTests() const;
  /// Link-obstacle pairs the broad phase settled without looking at them (far obstacles of a
  /// link's partition, see "Culling" above), over all cull-on collides(), linkClearances() and
  /// refineClearances() queries made with this workspace.
  long broadPhaseSkips() const;
  /// Link partitions the broad phase (re)made so far: each costs one bound per obstacle.
  long broadPhaseRebuilds() const;

  struct Impl;

 private:
  friend class CollisionWorld;
  std::unique_ptr<Impl> impl_;
};

class CollisionWorld {
 public:
  /// Throws std::invalid_argument for invalid geometry, obstacles or options.
  CollisionWorld(ArmModel arm, ArmGeometry geometry, std::vector<Obstacle> obstacles,
                 const CollisionWorldOptions& options = {});
  /// The scene's arm, geometry and allObstacles().
  explicit CollisionWorld(const Scene& scene, const CollisionWorldOptions& options = {});

  const ArmModel& arm() const;
  const ArmGeometry& geometry() const;
  const std::vector<Obstacle>& obstacles() const;
  const CollisionWorldOptions& options() const;
  int linkCount() const;
  int obstacleCount() const;
  /// Self-collision pairs (geometry().self_pairs).
  int selfPairCount() const;
  /// Entries of a clearance vector (linkClearances): one per link (its clearance to the
  /// obstacles), then one per self-collision pair (the pair's signed distance).
  int clearanceCount() const;
  /// Name of clearance entry k: the link's, or "first|second" for a self pair.
  const std::string& clearanceName(int k) const;
  /// clearanceCount() x n matrix. Link rows: entry (i, j) bounds the distance of every point of
  /// link i's core (a sphere's centre, a capsule's segment, all of a box or cylinder) from joint
  /// j's axis [m] (1 for a prismatic joint j; 0 when joint j does not move link i), so a
  /// joint-space straight move dq moves every such point by at most sum_j L(i, j) |dq_j|, and
  /// link i's signed distances change by at most as much (a round link's are its core's minus
  /// its radius; its surface points may move further). A self pair's row bounds how much the
  /// pair's distance can change: the lever of the link that joint j moves relative to the other
  /// (0 for a joint that moves both links or neither).
  const Eigen::MatrixXd& leverArms() const;
  /// Upper bound on the displacement of any arm point (of a link's core, see leverArms) for the
  /// joint-space straight move from `from` to `to` (dim n, rad): max over the link rows i of
  /// sum_j L(i, j) |to_j - from_j| [m].
  double displacementBound(const Eigen::Ref<const Eigen::VectorXd>& from,
                           const Eigen::Ref<const Eigen::VectorXd>& to) const;

  CollisionWorkspace makeWorkspace() const { return CollisionWorkspace(*this); }

  /// Whether posture q (dim n, rad) makes any link overlap any obstacle, or a self-collision
  /// pair overlap (touching counts). Allocation-free.
  bool collides(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionWorkspace& ws,
                const QueryOptions& options = {}) const;

  /// Signed distances of posture q (dim n, rad): per link and overall, with the nearest
  /// obstacle. Allocation-free once `out.links` has linkCount() entries (it is resized).
  void distance(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionWorkspace& ws,
                DistanceResult& out, const QueryOptions& options = {}) const;
  DistanceResult distance(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionWorkspace& ws,
                          const QueryOptions& options = {}) const;

  /// Clearances of posture q (dim n, rad) into `out` (dim clearanceCount(), m: the links against
  /// the obstacles, then the self-collision pairs), cheap where
  /// it may be: out[i] is link i's exact signed distance when that is below `horizon`, and
  /// otherwise a lower bound of it that is itself >= horizon. With `penetration_depth` false
  /// an overlapping pair counts as -infinity instead of paying for its depth (EPA). Exact
  /// values come from FCL, or, with QueryOptions::closed_form, from a closed form where one
  /// exists (FCL then only sees a capsule's depth inside a box); with cull off every pair is
  /// exact and from FCL. Allocation-free.
  void linkClearances(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionWorkspace& ws,
                      double horizon, bool penetration_depth, Eigen::Ref<Eigen::VectorXd> out,
                      const QueryOptions& options = {}) const;
  /// Lever arms at posture q (dim n, rad), a tighter companion of leverArms(): a
  /// clearanceCount() x n matrix R whose link entry (i, j) bounds the distance of every point of
  /// link i's core (plus a box's or cylinder's bounding radius) from joint j's axis *at q* (1 for
  /// a prismatic joint; 0 when joint j does not move the link), and whose self-pair rows follow
  /// leverArms()' rule (the moved link's entry for a joint that moves one link of the pair, else
  /// 0). For a joint-space straight move from q by dq, row i's points (or pair distance) move by
  /// at most sum_j |dq_j| (R(i, j) + sum_{k > j} L(i, k) |dq_k|), L = leverArms(): joints beyond j
  /// move a point by at most L(i, k) |dq_k| relative to joint j's axis, and joints before j move
  /// both alike. Allocation-free.
  void postureLevers(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionWorkspace& ws,
                     Eigen::Ref<Eigen::MatrixXd> out) const;
  /// Separating half-spaces of link i (a sphere or capsule link) at posture q (dim n, rad), for
  /// a directional certificate of the moves from q (the contact model's, scene_contact.hpp).
  /// For each obstacle (at most `max_planes`, the nearest) whose cheap bound at q is below
  /// `horizon`, a unit normal u and a point c with the obstacle inside {x : u.(x - c) <= 0}
  /// (c is the obstacle's point nearest a point of the link's core; convexity does the rest),
  /// written as the plane's signed offsets `offsets[2p + e]` = u.(E_e - c) - radius of the core's
  /// two ends E_0, E_1 (the same point twice for a sphere) and their slopes
  /// `slopes[(2p + e) n + j]` = u.(d E_e / d q_j) at q (the joint's axis crossed with the end's
  /// offset from it; the axis itself for a prismatic joint). Every point of the core stays on the
  /// far side by at least the smaller end's offset, so for a move dq the link's signed distance to
  /// the obstacle is at least min_e (offsets + slopes . dq) less the linearisation's remainder
  /// (see SceneContactModel). `far` gets the smallest cheap bound over the obstacles without a
  /// plane (+inf when there are none). Returns the number of planes, or -1 when the link has no
  /// such form here: a box or cylinder link, a world that uses the broad phase, or an obstacle
  /// below the horizon that the link's core meets. Allocation-free.
  int linkPlanes(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionWorkspace& ws, int i,
                 double horizon, int max_planes, double* offsets, double* slopes,
                 double& far) const;
  /// As linkClearances, for the links whose known lower bound `bounds[i]` (at q, m) is below
  /// `horizon`; the others keep theirs (and when none is below, not even forward kinematics
  /// runs). The contact model refreshes its clearance cache with it.
  void refineClearances(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionWorkspace& ws,
                        double horizon, bool penetration_depth, Eigen::Ref<Eigen::VectorXd> bounds,
                        const QueryOptions& options = {}) const;

  struct Impl;

 private:
  friend class CollisionWorkspace;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace imitate
