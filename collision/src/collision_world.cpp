#include "imitate/collision/collision_world.hpp"

#include "lever_bound.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>

#include "geometry_bounds.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"

namespace imitate {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// How the signed distance of an overlapping pair is found.
enum class DepthMethod {
  kDirect,   // FCL's unsigned capsule-capsule distance is already signed (analytic)
  kContact,  // a sphere is involved: FCL's analytic intersection reports the exact depth
  kEpa,      // a capsule's core segment inside a box: libccd's EPA (enable_signed_distance)
};
}  // namespace

bool CollisionWorldOptions::isValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (!(distance_tolerance > 0.0 && distance_tolerance < 1e-3))
    return fail("CollisionWorldOptions.distance_tolerance must be in (0, 1e-3) m");
  if (!(cull_margin >= 0.0 && std::isfinite(cull_margin)))
    return fail("CollisionWorldOptions.cull_margin must be >= 0 m");
  if (!(broad_phase_radius >= 0.0 && std::isfinite(broad_phase_radius)))
    return fail("CollisionWorldOptions.broad_phase_radius must be >= 0 m");
  if (broad_phase_min_obstacles < 0)
    return fail("CollisionWorldOptions.broad_phase_min_obstacles must be >= 0");
  return true;
}

// ---- immutable world ---------------------------------------------------------------------

struct CollisionWorld::Impl {
  struct Link {
    int body = -1;           // -1: the base; i: joint i's frame
    Eigen::Vector3d la, lb;  // (bounding) capsule segment in the body frame [m]
    Eigen::Isometry3d pose;  // FCL shape pose in the body frame (general shapes)
    double radius = 0.0;     // (bounding) capsule radius [m]
    double inflate = 0.0;    // radius added to the FCL shape's distances (capsule links)
    bool sphere = false;     // a sphere (about la)
    bool general = false;    // a box or cylinder: FCL decides, the capsule only bounds it
    bool cylinder = false;   // a cylinder (general)
    std::string name;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
  };
  // A self-collision pair of links (first < second), with its name "first|second".
  struct SelfPair {
    int first = 0, second = 0;
    bool round = false;  // both links spheres or capsules: closed-form signed distance
    std::string name;
  };
  struct Obs {
    ShapeType type = ShapeType::kBox;
    Eigen::Matrix3d rot_t;      // world -> local rotation
    Eigen::Vector3d center;     // [m, world]
    Eigen::Vector3d half;       // box half extents
    Eigen::Vector3d c1, c2;     // capsule segment ends (== center for a sphere) [m, world]
    double radius = 0.0;        // sphere / capsule radius
    double bound_radius = 0.0;  // bounding sphere about center
    std::unique_ptr<fcl::CollisionObjectd> object;
    // A capsule's core segment (radius 0), which boxes and cylinders are measured against.
    std::unique_ptr<fcl::CollisionObjectd> core;
  };

  ArmModel arm;
  ArmGeometry geometry;
  std::vector<Obstacle> obstacles;
  CollisionWorldOptions options;
  Eigen::MatrixXd lever;  // clearance entries (links, then self pairs) x joints
  std::vector<Link> links;
  std::vector<SelfPair> self;
  std::vector<Obs> obs;
  std::vector<DepthMethod> depth;  // links x obstacles, row-major
  // A self pair's lever row (see the constructor): the lever of `link` for the joints
  // j0 <= j < j1, the ones that move it and not the pair's other link; 0 elsewhere.
  struct SelfRow {
    int link = 0, j0 = 0, j1 = 0;
  };
  std::vector<SelfRow> self_rows;

  Impl(ArmModel a, ArmGeometry g, std::vector<Obstacle> o, const CollisionWorldOptions& opt)
      : arm(std::move(a)), geometry(std::move(g)), obstacles(std::move(o)), options(opt) {}

  DepthMethod depthMethod(int i, int j) const {
    return depth[static_cast<size_t>(i) * obs.size() + j];
  }

  // Cheap lower bound on the signed distance between link i (segment a-b, its radius) and
  // obstacle j: exact for sphere and capsule obstacles and for a sphere link against a box. For
  // a capsule against a box it is the larger of the gap between the segment's bounding box in
  // the obstacle frame and the box (valid while positive) and the signed distance to the box's
  // bounding sphere (valid always: a superset is at least as close and at least as deep).
  // A box or cylinder link is bounded through its bounding capsule (a, b, radius), which
  // contains it, so the capsule's bound is the shape's too.
  double cheapBound(int i, int j, const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    const Obs& o = obs[j];
    const double r = links[i].radius;
    switch (o.type) {
      case ShapeType::kSphere:
        return detail::segmentPointDistance(a, b, o.center) - r - o.radius;
      case ShapeType::kCapsule:
        return detail::segmentSegmentDistance(a, b, o.c1, o.c2) - r - o.radius;
      case ShapeType::kBox: {
        const Eigen::Vector3d la = o.rot_t * (a - o.center);
        if (links[i].sphere) {
          const double gap = detail::aabbBoxGap(la, la, o.half);
          if (gap > 0.0) return gap - r;
          return -r - (o.half - la.cwiseAbs()).minCoeff();  // centre inside: nearest face
        }
        const Eigen::Vector3d lb = o.rot_t * (b - o.center);
        const double gap = detail::aabbBoxGap(la.cwiseMin(lb), la.cwiseMax(lb), o.half);
        const double ball = detail::segmentPointDistance(a, b, o.center) - r - o.bound_radius;
        return gap > 0.0 ? std::max(gap - r, ball) : ball;
      }
    }
    return -kInf;
  }

  struct ClosedForm {
    double value;  // a lower bound on the signed distance, exact when `exact`
    bool exact;
    bool overlap;  // the pair certainly overlaps
  };
  // The tightest closed form of pair (i, j): cheapBound, except for a capsule against a box,
  // where the exact segment-box distance gives the exact signed distance while the segment
  // stays outside the box (and certain overlap when it enters).
  // With `nearest_t`, a capsule against a box also gives the parameter of the segment's point
  // nearest the box there (detail::segmentBoxNearest; the value is the same either way).
  ClosedForm closedForm(int i, int j, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        double cheap, double* nearest_t = nullptr) const {
    // (A general link's cheap bound is only its bounding capsule's: never exact here.)
    const Obs& o = obs[j];
    if (links[i].general) return {cheap, false, false};
    if (o.type != ShapeType::kBox || links[i].sphere) return {cheap, true, cheap < 0.0};
    const Eigen::Vector3d la = o.rot_t * (a - o.center), lb = o.rot_t * (b - o.center);
    double seg;
    if (nearest_t) {
      const detail::SegmentBoxNearest near = detail::segmentBoxNearest(la, lb, o.half);
      seg = std::sqrt(near.squared);
      *nearest_t = near.t;
    } else {
      seg = detail::segmentBoxDistance(la, lb, o.half);
    }
    if (seg > 0.0) {
      const double v = seg - links[i].radius;
      return {v, true, v < 0.0};
    }
    return {cheap, false, true};
  }
};

namespace {

std::shared_ptr<fcl::CollisionGeometryd> makeShape(const Obstacle& o) {
  switch (o.type) {
    case ShapeType::kBox:
      return std::make_shared<fcl::Boxd>(o.size.x(), o.size.y(), o.size.z());
    case ShapeType::kSphere:
      return std::make_shared<fcl::Sphered>(o.radius);
    case ShapeType::kCapsule:
      return std::make_shared<fcl::Capsuled>(o.radius, o.length);
  }
  return nullptr;
}

// Lever arm of joint j for a point at `local` in body `body`'s frame (see
// CollisionWorld::leverArms): 0 when joint j does not move the body; 1 for a prismatic joint
// (the point moves as far as the joint); for a revolute joint, a bound on the point's distance
// from joint j's origin: the offsets (and prismatic travels) of joints j+1..body, and |local|.
double pointLever(const ArmModel& arm, int j, int body, const Eigen::Vector3d& local) {
  if (body < j) return 0.0;
  const JointSpec& joint = arm.joints()[j];
  if (joint.type == JointType::kPrismatic) return 1.0;
  double sum = 0.0;
  for (int m = j + 1; m <= body; ++m) {
    const JointSpec& jm = arm.joints()[m];
    sum += jm.offset.norm();
    if (jm.type == JointType::kPrismatic) sum += std::max(std::abs(jm.lower), std::abs(jm.upper));
  }
  return sum + local.norm();
}

std::shared_ptr<fcl::CollisionGeometryd> makeLinkShape(const LinkShape& l) {
  if (l.type == LinkShapeType::kBox)
    return std::make_shared<fcl::Boxd>(l.size.x(), l.size.y(), l.size.z());
  return std::make_shared<fcl::Cylinderd>(l.radius, l.length);
}

}  // namespace

CollisionWorld::CollisionWorld(ArmModel arm, ArmGeometry geometry, std::vector<Obstacle> obstacles,
                               const CollisionWorldOptions& options) {
  std::string why;
  checkArgument(options.isValid(&why), why);
  checkArgument(geometry.isValid(arm, &why), why);
  std::set<std::string> names;
  for (const auto& o : obstacles) {
    checkArgument(o.isValid(&why), why);
    IMITATE_CHECK(names.insert(o.name).second,
                  "CollisionWorld: duplicate obstacle '" + o.name + "'");
  }
  auto impl =
      std::make_shared<Impl>(std::move(arm), std::move(geometry), std::move(obstacles), options);
  const ArmModel& a = impl->arm;
  const int n = a.dof();

  for (const auto& l : impl->geometry.links) {
    Impl::Link link;
    link.name = l.name;
    link.body = l.body;
    link.pose = l.pose;
    l.boundingCapsule(link.la, link.lb, link.radius);
    if (!l.isRound()) {
      link.general = true;
      link.cylinder = l.type == LinkShapeType::kCylinder;
      link.geometry = makeLinkShape(l);
      impl->links.push_back(std::move(link));
      continue;
    }
    const double len = (link.lb - link.la).norm();
    // A capsule of no length is a sphere.
    link.sphere = l.isSphere() || len < 1e-12;
    // A capsule link goes to FCL as its core segment (a capsule of radius 0), whose distances
    // GJK and EPA find exactly, polytope against polytope; the link's signed distance is the
    // segment's minus the radius, exactly. (GJK on FCL's round capsule stops ~1e-4 m short.)
    if (link.sphere) {
      link.geometry = std::make_shared<fcl::Sphered>(l.radius);
    } else {
      link.geometry = std::make_shared<fcl::Capsuled>(0.0, len);
      link.inflate = l.radius;
    }
    impl->links.push_back(std::move(link));
  }
  const int nl = static_cast<int>(impl->links.size());
  for (const auto& [first, second] : impl->geometry.self_pairs) {
    Impl::SelfPair pair;
    pair.first = first;
    pair.second = second;
    pair.round = !impl->links[first].general && !impl->links[second].general;
    pair.name = impl->links[first].name + "|" + impl->links[second].name;
    impl->self.push_back(std::move(pair));
  }
  const int np = static_cast<int>(impl->self.size());
  impl->lever.setZero(nl + np, n);
  for (int i = 0; i < nl; ++i) {
    const Impl::Link& l = impl->links[i];
    // Points of a box or cylinder lie up to the bounding radius beyond its bounding segment.
    const double extra = l.general ? l.radius : 0.0;
    for (int j = 0; j < n; ++j) {
      const double lever = std::max(pointLever(a, j, l.body, l.la), pointLever(a, j, l.body, l.lb));
      impl->lever(i, j) =
          lever > 0.0 && a.joints()[j].type == JointType::kRevolute ? lever + extra : lever;
    }
  }
  // Two links' distance changes by at most their relative displacement. A joint that moves both
  // links (one proximal to both bodies: on a serial chain, joint j moves body b iff j <= b)
  // moves them as one rigid body and leaves their distance alone; a joint that moves one of them
  // moves it relative to the other by at most that link's lever (a rotation about the joint's
  // axis preserves distances in every frame, so the world-frame lever bounds it in the other
  // link's frame too). For the Panda this drops the shoulder joints, whose levers are the arm's
  // whole reach, from most pairs' rows.
  // (So a pair's row is its more distal link's, for the joints past the other link's body.)
  for (int p = 0; p < np; ++p) {
    const int f = impl->self[p].first, s = impl->self[p].second;
    const int bf = impl->links[f].body, bs = impl->links[s].body;
    Impl::SelfRow row;
    row.link = bs > bf ? s : f;
    row.j0 = std::min(std::min(bf, bs) + 1, n);
    row.j1 = std::min(std::max(bf, bs) + 1, n);
    impl->self_rows.push_back(row);
    for (int j = 0; j < n; ++j) {
      const bool moves_f = j <= bf, moves_s = j <= bs;
      impl->lever(nl + p, j) = moves_f == moves_s ? 0.0
                               : moves_s          ? impl->lever(s, j)
                                                  : impl->lever(f, j);
    }
  }

  for (const auto& o : impl->obstacles) {
    Impl::Obs d;
    d.type = o.type;
    const Eigen::Isometry3d pose = o.pose();
    d.rot_t = pose.linear().transpose();
    d.center = o.center;
    d.radius = o.radius;
    d.bound_radius = o.boundingRadius();
    d.c1 = d.c2 = o.center;
    if (o.type == ShapeType::kBox) {
      d.half = 0.5 * o.size;
    } else if (o.type == ShapeType::kCapsule) {
      const Eigen::Vector3d axis = pose.linear().col(2) * (0.5 * o.length);
      d.c1 = o.center - axis;
      d.c2 = o.center + axis;
      d.half = Eigen::Vector3d(o.radius, o.radius, 0.5 * o.length + o.radius);
    } else {
      d.half = Eigen::Vector3d::Constant(o.radius);
    }
    d.object = std::make_unique<fcl::CollisionObjectd>(makeShape(o));
    d.object->setTransform(pose.linear(), pose.translation());
    d.object->computeAABB();
    if (o.type == ShapeType::kCapsule) {
      d.core =
          std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Capsuled>(0.0, o.length));
      d.core->setTransform(pose.linear(), pose.translation());
      d.core->computeAABB();
    }
    impl->obs.push_back(std::move(d));
  }
  for (int i = 0; i < nl; ++i) {
    for (const auto& o : impl->obs) {
      DepthMethod m = DepthMethod::kEpa;
      if (impl->links[i].general) {
        m = o.type == ShapeType::kSphere ? DepthMethod::kContact : DepthMethod::kEpa;
      } else if (impl->links[i].sphere || o.type == ShapeType::kSphere) {
        m = DepthMethod::kContact;
      } else if (o.type == ShapeType::kCapsule) {
        m = DepthMethod::kDirect;
      }
      impl->depth.push_back(m);
    }
  }
  impl_ = std::move(impl);
}

CollisionWorld::CollisionWorld(const Scene& scene, const CollisionWorldOptions& options)
    : CollisionWorld(scene.arm, scene.geometry, scene.allObstacles(), options) {}

const ArmModel& CollisionWorld::arm() const { return impl_->arm; }
const ArmGeometry& CollisionWorld::geometry() const { return impl_->geometry; }
const std::vector<Obstacle>& CollisionWorld::obstacles() const { return impl_->obstacles; }
const CollisionWorldOptions& CollisionWorld::options() const { return impl_->options; }
int CollisionWorld::linkCount() const { return static_cast<int>(impl_->links.size()); }
int CollisionWorld::selfPairCount() const { return static_cast<int>(impl_->self.size()); }
int CollisionWorld::clearanceCount() const { return linkCount() + selfPairCount(); }
const std::string& CollisionWorld::clearanceName(int k) const {
  checkArgument(k >= 0 && k < clearanceCount(),
                "CollisionWorld::clearanceName: index out of range");
  return k < linkCount() ? impl_->links[k].name : impl_->self[k - linkCount()].name;
}
int CollisionWorld::obstacleCount() const { return static_cast<int>(impl_->obs.size()); }
const Eigen::MatrixXd& CollisionWorld::leverArms() const { return impl_->lever; }

double CollisionWorld::displacementBound(const Eigen::Ref<const Eigen::VectorXd>& from,
                                         const Eigen::Ref<const Eigen::VectorXd>& to) const {
  checkSize("CollisionWorld::displacementBound from", impl_->lever.cols(), from.size());
  checkSize("CollisionWorld::displacementBound to", impl_->lever.cols(), to.size());
  double bound = 0.0;  // over the links only: a self pair's row bounds a relative motion
  for (int i = 0; i < linkCount(); ++i)
    bound = std::max(bound, detail::linkDisplacement(impl_->lever, i, from, to));
  return bound;
}

// ---- per-thread workspace ----------------------------------------------------------------

struct CollisionWorkspace::Impl {
  explicit Impl(std::shared_ptr<const CollisionWorld::Impl> w)
      : world(std::move(w)),
        arm(world->arm),
        a(world->links.size()),
        b(world->links.size()),
        ready(world->links.size(), 0),
        prepared_q(world->arm.dof()),
        bounds(world->obs.size()),
        all(world->obs.size()),
        near(world->links.size() * kSlots * world->obs.size()),
        near_count(world->links.size() * kSlots, 0),
        far_min(world->links.size() * kSlots, kInf),
        far_arg(world->links.size() * kSlots, -1),
        part_valid(world->links.size() * kSlots, 0),
        part_q(world->links.size() * kSlots * world->arm.dof()),
        part_lever(world->links.size() * kSlots * world->arm.dof()),
        current(world->links.size(), 0),
        victim(world->links.size(), 0) {
    axis_world.resize(world->arm.dof());
    origin_world.resize(world->arm.dof());
    if (static_cast<int>(world->obs.size()) < world->options.broad_phase_min_obstacles) {
      nearest.assign(world->links.size() * world->obs.size(), 0.0);
      nearest_stamp.assign(nearest.size(), -1);
      link_cheap.assign(nearest.size(), 0.0);
      link_cheap_stamp.assign(world->links.size(), -1);
    }
    for (size_t j = 0; j < all.size(); ++j) all[j] = static_cast<int>(j);
    for (const auto& l : world->links)
      links.push_back(std::make_unique<fcl::CollisionObjectd>(l.geometry));
    dreq.enable_nearest_points = true;
    dreq.enable_signed_distance = false;
    dreq.gjk_solver_type = fcl::GST_LIBCCD;
    dreq.distance_tolerance = world->options.distance_tolerance;
    dreq_signed = dreq;
    dreq_signed.enable_signed_distance = true;
    creq.num_max_contacts = 1;
    creq.enable_contact = false;
    creq.gjk_solver_type = fcl::GST_LIBCCD;
    creq_contact = creq;
    creq_contact.enable_contact = true;
    cres.clear();
  }

  // Forward kinematics and the link segments of posture q; FCL transforms are set lazily.
  void prepare(const Eigen::Ref<const Eigen::VectorXd>& q) {
    checkSize("CollisionWorld query q", world->arm.dof(), q.size());
    // The same posture again (a refresh's clearances, then its lever arms): all is current.
    if (prepared) {
      bool same = true;
      for (int j = 0; j < q.size() && same; ++j) same = q[j] == prepared_q[j];
      if (same) return;
    }
    world->arm.forwardKinematics(q, arm);
    prepared_q = q;
    prepared = true;
    axes_ready = false;
    ++stamp;
    for (size_t i = 0; i < a.size(); ++i) {
      const CollisionWorld::Impl::Link& l = world->links[i];
      const Eigen::Isometry3d& frame = l.body < 0 ? world->arm.base() : arm.frames[l.body];
      a[i] = frame * l.la;
      b[i] = frame * l.lb;
      ready[i] = 0;
    }
  }

  // FCL shapes are centred on their origin; a capsule lies along its local z.
  void placeLink(int i) {
    if (ready[i]) return;
    ready[i] = 1;
    const CollisionWorld::Impl::Link& l = world->links[i];
    if (l.general) {
      const Eigen::Isometry3d& frame = l.body < 0 ? world->arm.base() : arm.frames[l.body];
      const Eigen::Isometry3d pose = frame * l.pose;
      links[i]->setTransform(pose.linear(), pose.translation());
      return;
    }
    if (l.sphere) {
      links[i]->setTransform(Eigen::Matrix3d::Identity(), a[i]);
      return;
    }
    const Eigen::Vector3d dir = (b[i] - a[i]).normalized();
    const Eigen::Matrix3d rot =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir).toRotationMatrix();
    links[i]->setTransform(rot, 0.5 * (a[i] + b[i]));
  }

  // Signed distance of pair (i, j) by FCL; an overlapping pair costs an extra depth query
  // unless `depth` is false, when it gives -inf.
  double pairDistance(int i, int j, bool depth, Eigen::Vector3d* p_link, Eigen::Vector3d* p_obs) {
    placeLink(i);
    // A box or cylinder against a capsule obstacle: against its core segment, the capsule's
    // radius subtracted afterwards, as for capsule links (exact; libccd's EPA against the round
    // capsule aborts on an assertion at some overlaps, and its GJK stops short).
    const CollisionWorld::Impl::Obs& o = world->obs[j];
    const bool core = world->links[i].general && o.core;
    const fcl::CollisionObjectd* obstacle = core ? o.core.get() : o.object.get();
    ++narrow;
    dres.clear();
    fcl::distance(links[i].get(), obstacle, dreq, dres);
    double d = dres.min_distance;
    Eigen::Vector3d pa = dres.nearest_points[0], pb = dres.nearest_points[1];
    const DepthMethod method = world->depthMethod(i, j);
    if (d < 0.0 && method != DepthMethod::kDirect) {  // the FCL shapes overlap
      if (!depth) return -kInf;
      ++narrow;
      if (method == DepthMethod::kContact) {
        cres.clear();
        fcl::collide(links[i].get(), obstacle, creq_contact, cres);
        if (cres.numContacts() == 0) {  // the two FCL routines disagree at a touching pair
          d = 0.0;
          pa = pb = a[i];
        } else {  // the normal points from the link into the obstacle
          const fcl::Contactd& c = cres.getContact(0);
          d = -c.penetration_depth;
          pa = c.pos + 0.5 * c.penetration_depth * c.normal;
          pb = c.pos - 0.5 * c.penetration_depth * c.normal;
        }
      } else {
        dres.clear();
        fcl::distance(links[i].get(), obstacle, dreq_signed, dres);
        d = std::min(dres.min_distance, 0.0);
        pa = dres.nearest_points[0];
        pb = dres.nearest_points[1];
      }
    }
    const double r = world->links[i].inflate;
    if (r > 0.0) {
      // From the core segment to the capsule: the signed distance drops by r, and the capsule's
      // nearest (deepest) point lies r beyond the segment's, toward the obstacle when apart and
      // away from its surface point when overlapping.
      const Eigen::Vector3d dir = pb - pa;
      const double len = dir.norm();
      if (len > 0.0) pa += ((d >= 0.0 ? r : -r) / len) * dir;
      d -= r;
    }
    if (core) {  // the same from the obstacle's core segment to the capsule
      const Eigen::Vector3d dir = pa - pb;
      const double len = dir.norm();
      if (len > 0.0) pb += ((d >= 0.0 ? o.radius : -o.radius) / len) * dir;
      d -= o.radius;
    }
    if (p_link) *p_link = pa;
    if (p_obs) *p_obs = pb;
    return d;
  }

  bool pairCollides(int i, int j) {
    placeLink(i);
    ++narrow;
    const fcl::CollisionObjectd* obstacle = world->obs[j].object.get();
    if (world->links[i].sphere || world->links[i].general) {
      cres.clear();
      return fcl::collide(links[i].get(), obstacle, creq, cres) > 0;
    }
    // The capsule touches iff its core segment is within its radius (-1: they overlap).
    dres.clear();
    fcl::distance(links[i].get(), obstacle, dreq, dres);
    return dres.min_distance <= world->links[i].inflate;
  }

  // Self pair p: a lower bound on its signed distance (exact for two round links), from the
  // links' (bounding) capsules.
  double selfBound(int p) const {
    const CollisionWorld::Impl::SelfPair& sp = world->self[p];
    const int i = sp.first, k = sp.second;
    return detail::segmentSegmentDistance(a[i], b[i], a[k], b[k]) - world->links[i].radius -
           world->links[k].radius;
  }

  // Self pair p's signed distance by FCL (round links as their core segments or spheres, the
  // radii subtracted afterwards); -inf for an overlap when `depth` is false.
  double selfDistance(int p, bool depth) {
    const CollisionWorld::Impl::SelfPair& sp = world->self[p];
    const int i = sp.first, k = sp.second;
    placeLink(i);
    placeLink(k);
    ++narrow;
    dres.clear();
    fcl::distance(links[i].get(), links[k].get(), dreq, dres);
    double d = dres.min_distance;
    const double inflate = world->links[i].inflate + world->links[k].inflate;
    if (d < 0.0) {  // the FCL shapes overlap
      if (!depth) return -kInf;
      ++narrow;
      if (world->links[i].sphere || world->links[k].sphere ||
          (world->links[i].cylinder && world->links[k].cylinder)) {
        // As DepthMethod::kContact: FCL's analytic sphere intersections give the exact depth;
        // two cylinders get libccd's MPR depth. (libccd's EPA aborts on an assertion at some
        // overlaps of a sphere and a capsule's core segment, and of two cylinders.)
        cres.clear();
        fcl::collide(links[i].get(), links[k].get(), creq_contact, cres);
        d = cres.numContacts() > 0 ? -cres.getContact(0).penetration_depth : 0.0;
      } else {
        dres.clear();
        fcl::distance(links[i].get(), links[k].get(), dreq_signed, dres);
        d = std::min(dres.min_distance, 0.0);
      }
    }
    return d - inflate;
  }

  // Self pair p's clearance entry: exact below `horizon` (closed form for round pairs when
  // allowed, FCL otherwise), the bound above it.
  double selfBest(int p, double horizon, bool depth, bool cull, bool closed_form) {
    ++pairs;
    if (!cull) return selfDistance(p, depth);
    const double bound = selfBound(p);
    if (bound >= horizon) return bound;
    if (closed_form && world->self[p].round) return bound;
    return selfDistance(p, depth);
  }

  bool selfCollides(int p, bool cull, bool closed_form, double margin) {
    ++pairs;
    if (cull) {
      const double bound = selfBound(p);
      if (bound > margin) return false;
      if (closed_form && world->self[p].round && bound < -margin) return true;
    }
    const CollisionWorld::Impl::SelfPair& sp = world->self[p];
    if (world->links[sp.first].inflate + world->links[sp.second].inflate > 0.0)
      return selfDistance(p, false) <= 0.0;
    placeLink(sp.first);
    placeLink(sp.second);
    ++narrow;
    cres.clear();
    return fcl::collide(links[sp.first].get(), links[sp.second].get(), creq, cres) > 0;
  }

  // ---- broad phase (see the header's "Culling") ----
  // Each link keeps kSlots partitions, made at different postures (a rollout from the same start
  // passes the same places again). Partition k (k = link * kSlots + slot): the obstacles whose
  // cheap bound at posture part_q(k) was at most the radius it was made with ("near", in index
  // order), and the smallest bound over the others ("far").
  static constexpr int kSlots = 8;
  static constexpr double kLipschitz = 1.7320508075688774;  // sqrt(3), rounded up

  // Makes partition k of link i at the prepared posture; the bounds of every pair of link i go
  // to `bounds`.
  void rebuild(int i, int k, double radius) {
    const int m = static_cast<int>(world->obs.size()), n = static_cast<int>(prepared_q.size());
    ++rebuilds;
    pairs += m;
    int* list = near.data() + static_cast<size_t>(k) * m;
    int count = 0;
    double fmin = kInf;
    int farg = -1;
    for (int j = 0; j < m; ++j) {
      bounds[j] = world->cheapBound(i, j, a[i], b[i]);
      if (!(bounds[j] > radius)) {  // (a NaN bound stays near: it is looked at every time)
        list[count++] = j;
      } else if (bounds[j] < fmin) {
        fmin = bounds[j];
        farg = j;
      }
    }
    near_count[k] = count;
    far_min[k] = fmin;
    far_arg[k] = farg;
    std::copy(prepared_q.data(), prepared_q.data() + n, part_q.data() + static_cast<size_t>(k) * n);
    // Link i's row of CollisionWorld::postureLevers at this posture (the same arithmetic).
    double* row = part_lever.data() + static_cast<size_t>(k) * n;
    const CollisionWorld::Impl::Link& l = world->links[i];
    const int moving = std::min(l.body, n - 1) + 1;  // the joints that move the link
    const double extra = l.general ? l.radius : 0.0;
    for (int j = 0; j < n; ++j) {
      const JointSpec& joint = world->arm.joints()[j];
      if (j >= moving) {
        row[j] = 0.0;
      } else if (joint.type == JointType::kPrismatic) {
        row[j] = 1.0;
      } else {
        const Eigen::Vector3d origin = arm.frames[j].translation();
        const Eigen::Vector3d axis = arm.frames[j].linear() * joint.axis;
        const Eigen::Vector3d da = a[i] - origin, db = b[i] - origin;
        const double pa = da.dot(axis), pb = db.dot(axis);
        row[j] =
            std::sqrt(std::max({da.squaredNorm() - pa * pa, db.squaredNorm() - pb * pb, 0.0})) +
            extra;
      }
    }
    part_valid[k] = 1;
  }

  // A lower bound on link i's signed distance to every far obstacle of its partition k at the
  // prepared posture: the far obstacles' smallest bound at the partition's posture, less sqrt(3)
  // times a bound on how far the link's points have moved since: the smaller of the lever-arm bound
  // (leverArms) and the posture bound at the partition's posture (postureLevers), both valid
  // for the straight move between the two postures (-inf without a partition, +inf without far
  // obstacles).
  double farBound(int i, int k) const {
    if (!part_valid[k]) return -kInf;
    if (far_arg[k] < 0) return kInf;
    const int n = static_cast<int>(prepared_q.size());
    const double* p = part_q.data() + static_cast<size_t>(k) * n;
    const double* r = part_lever.data() + static_cast<size_t>(k) * n;
    double plain = 0.0, first = 0.0, second = 0.0, prefix = 0.0;
    for (int j = 0; j < n; ++j) {
      const double move = std::abs(prepared_q[j] - p[j]), lever = world->lever(i, j);
      plain += lever * move;
      first += r[j] * move;
      second += lever * move * prefix;  // joints before j move the axis of j with the point
      prefix += move;
    }
    // It also bounds the far obstacles' cheap bounds at the prepared posture where it is > 0:
    // a cheap bound falls by at most sqrt(3) times the points' motion while it stays positive
    // (a box's per-axis gaps each move by at most as much as the points, so their norm by at
    // most sqrt(3) times; the bounding-sphere and the segment distances are 1-Lipschitz).
    return far_min[k] - kLipschitz * std::min(plain, first + second);
  }

  // The obstacles link i must look at for a query that far obstacles cannot affect when their
  // signed distances are all >= `need`: the near list of a partition that proves that (`far`
  // is then the proof's bound, `far_j` its obstacle), every obstacle otherwise (far = +inf).
  // The partition used last is tried first, then the link's others; when none proves it, one
  // is remade at the prepared posture, with radius `radius` (`fresh` then says that `bounds`
  // holds every pair's bound at this posture).
  struct Candidates {
    const int* list;
    int count;
    bool fresh;
    double far;
    int far_j;
  };
  Candidates candidates(int i, double need, double radius) {
    const int m = static_cast<int>(world->obs.size());
    Candidates c{all.data(), m, false, kInf, -1};
    const int base = i * kSlots;
    int k = base + current[i];
    double lb = farBound(i, k);
    for (int s = 0; s < kSlots && !(lb >= need); ++s) {
      if (base + s == k || !part_valid[base + s]) continue;
      const double other = farBound(i, base + s);
      if (other >= need) {
        k = base + s;
        lb = other;
      }
    }
    if (!(lb >= need)) {
      k = base + victim[i];
      victim[i] = (victim[i] + 1) % kSlots;
      rebuild(i, k, radius);
      c.fresh = true;
      lb = far_arg[k] < 0 ? kInf : far_min[k];
    }
    current[i] = k - base;
    if (lb >= need) {
      c.list = near.data() + static_cast<size_t>(k) * m;
      c.count = near_count[k];
      c.far = lb;
      c.far_j = far_arg[k];
      if (!c.fresh) {
        pairs += c.count;
        skips += m - c.count;
      }
    } else if (!c.fresh) {
      pairs += m;
    }
    return c;
  }

  // Link i's smallest value over the obstacles: exact for pairs whose bound is below `horizon`
  // (from FCL, or from an exact closed form when `closed_form`), the bound otherwise; pairs
  // whose bound cannot beat the best so far are skipped. Ties go to the lower obstacle index,
  // with or without culling. With `broad` (and cull), only the near obstacles of link i's
  // partition are looked at when the far ones are provably at least `horizon` + cull_margin
  // away; their lower bound then joins the minimum (so it only matters above the horizon).
  double linkBest(int i, double horizon, bool depth, bool cull, bool closed_form, bool broad,
                  int* best_j, Eigen::Vector3d* p_link, Eigen::Vector3d* p_obs) {
    const int m = static_cast<int>(world->obs.size());
    double best = kInf;
    int bj = -1;
    Eigen::Vector3d pl, po;
    auto take = [&](double d, int j, bool points) {
      if (d < best || (d == best && j < bj)) {
        best = d;
        bj = j;
        if (points && p_link) *p_link = pl;
        if (points && p_obs) *p_obs = po;
      }
    };
    auto exact = [&](int j) {
      take(pairDistance(i, j, depth, p_link ? &pl : nullptr, p_obs ? &po : nullptr), j, true);
    };
    if (!cull) {
      pairs += m;
      for (int j = 0; j < m; ++j) exact(j);
    } else if (m > 0) {
      const double margin = world->options.cull_margin;
      Candidates c{all.data(), m, false, kInf, -1};
      // With the broad phase, values are capped at `cap` = max(horizon, 0) + cull_margin +
      // broad_phase_radius (above the horizon, so exact values are untouched): every obstacle
      // whose cheap bound is below the cap is looked at, so the capped value depends on q alone,
      // not on which partition served the query.
      const double cap = std::max(horizon, 0.0) + margin + world->options.broad_phase_radius;
      if (broad && std::isfinite(cap)) {
        // (1e-9 m: the cheap bounds' rounding, so that an obstacle left out is surely above it.)
        c = candidates(i, cap + 1e-9, cap + world->options.broad_phase_radius);
      } else {
        pairs += m;
      }
      if (c.count > 0) {
        int first = c.list[0];
        for (int k = 0; k < c.count; ++k) {
          const int j = c.list[k];
          if (!c.fresh) bounds[j] = world->cheapBound(i, j, a[i], b[i]);
          if (bounds[j] < bounds[first]) first = j;
        }
        if (track_nearest && !broad) {  // (every obstacle's bound, for linkPlanes)
          std::copy_n(bounds.data(), m, link_cheap.data() + static_cast<size_t>(i) * m);
          link_cheap_stamp[i] = stamp;
        }
        auto consider = [&](int j) {
          if (bounds[j] > best + margin) return;  // cannot beat or tie the best
          if (bounds[j] >= horizon) return take(bounds[j], j, false);  // far: the bound will do
          const CollisionWorld::Impl::ClosedForm cf =
              world->closedForm(i, j, a[i], b[i], bounds[j], nearestT(i, j));
          if (cf.value > best + margin) return;
          if (cf.value >= horizon) return take(cf.value, j, false);
          if (closed_form && cf.exact) return take(cf.value, j, false);
          if (closed_form && cf.overlap && !depth) return take(-kInf, j, false);
          exact(j);
        };
        consider(first);
        for (int k = 0; k < c.count; ++k)
          if (c.list[k] != first) consider(c.list[k]);
      }
      // Far obstacles' cheap bounds are >= cap: the cap stands in for them (a bound >= horizon).
      if (broad && std::isfinite(cap) && cap < best) {
        best = cap;
        bj = c.far_j;
      }
    }
    if (best_j) *best_j = bj;
    return best;
  }

  std::shared_ptr<const CollisionWorld::Impl> world;
  ArmData arm;
  std::vector<Eigen::Vector3d> a, b;  // link segment ends [m, world]
  std::vector<char> ready;            // FCL transform of link i is current
  // The joints' axes and origins in world coordinates at the prepared posture (linkPlanes),
  // made on first use (axes_ready).
  bool axes_ready = false;
  // Per link and box obstacle: the parameter of the link segment's point nearest the box, as
  // the closed form found it at the prepared posture (linkPlanes reuses it): valid where
  // nearest_stamp equals stamp, which each new posture advances. Kept once linkPlanes has run
  // (track_nearest), in worlds without the broad phase (the only ones it serves).
  long stamp = 0;
  bool track_nearest = false;
  std::vector<double> nearest;
  std::vector<long> nearest_stamp;
  // Per link and obstacle, the same way: the cheap bound linkBest computed for every obstacle
  // at the prepared posture (valid where link_cheap_stamp[link] equals stamp), for linkPlanes.
  std::vector<double> link_cheap;
  std::vector<long> link_cheap_stamp;
  double* nearestT(int i, int j) {
    if (!track_nearest) return nullptr;
    const size_t k = static_cast<size_t>(i) * world->obs.size() + j;
    nearest_stamp[k] = stamp;
    return &nearest[k];
  }
  const double* knownNearestT(int i, int j) const {
    if (!track_nearest) return nullptr;
    const size_t k = static_cast<size_t>(i) * world->obs.size() + j;
    return nearest_stamp[k] == stamp ? &nearest[k] : nullptr;
  }
  std::vector<Eigen::Vector3d> axis_world, origin_world;
  void prepareAxes() {
    if (axes_ready) return;
    const int n = world->arm.dof();
    for (int j = 0; j < n; ++j) {
      axis_world[j] = arm.frames[j].linear() * world->arm.joints()[j].axis;
      origin_world[j] = arm.frames[j].translation();
    }
    axes_ready = true;
  }
  bool prepared = false;  // arm, a, b are of posture prepared_q
  Eigen::VectorXd prepared_q;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> links;
  Eigen::VectorXd bounds;  // one link's bound per obstacle
  // The broad phase: kSlots partitions per link (partition k = link * kSlots + slot, see
  // rebuild).
  std::vector<int> all;            // 0, 1, ..., obstacles - 1
  std::vector<int> near;           // partitions x obstacles: k's near list in row k, by index
  std::vector<int> near_count;     // per partition: the length of its near list
  std::vector<double> far_min;     // per partition: the far obstacles' smallest bound
  std::vector<int> far_arg;        // per partition: that obstacle, -1 when none is far
  std::vector<char> part_valid;    // per partition: it has been made
  std::vector<double> part_q;      // partitions x joints: k's posture in row k
  std::vector<double> part_lever;  // partitions x joints: k's postureLevers row there
  std::vector<int> current;        // per link: the slot used last
  std::vector<int> victim;         // per link: the slot remade next (round robin)
  fcl::DistanceRequestd dreq, dreq_signed;
  fcl::DistanceResultd dres;
  fcl::CollisionRequestd creq, creq_contact;
  fcl::CollisionResultd cres;
  long narrow = 0;
  long pairs = 0;
  long skips = 0;     // pairs the broad phase settled without looking at them
  long rebuilds = 0;  // partitions made
};

CollisionWorkspace::CollisionWorkspace(const CollisionWorld& world)
    : impl_(std::make_unique<Impl>(world.impl_)) {}
CollisionWorkspace::~CollisionWorkspace() = default;
CollisionWorkspace::CollisionWorkspace(CollisionWorkspace&&) noexcept = default;
CollisionWorkspace& CollisionWorkspace::operator=(CollisionWorkspace&&) noexcept = default;
long CollisionWorkspace::narrowPhaseCalls() const { return impl_->narrow; }
long CollisionWorkspace::pairTests() const { return impl_->pairs; }
long CollisionWorkspace::broadPhaseSkips() const { return impl_->skips; }
long CollisionWorkspace::broadPhaseRebuilds() const { return impl_->rebuilds; }

// ---- queries -----------------------------------------------------------------------------

namespace {
void checkWorkspace(const CollisionWorld::Impl* world, const CollisionWorkspace::Impl& ws) {
  checkArgument(ws.world.get() == world, "CollisionWorld: the workspace belongs to another world");
}
}  // namespace

bool CollisionWorld::collides(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionWorkspace& ws,
                              const QueryOptions& options) const {
  CollisionWorkspace::Impl& w = *ws.impl_;
  checkWorkspace(impl_.get(), w);
  w.prepare(q);
  const int nl = linkCount(), m = obstacleCount();
  const double margin = impl_->options.cull_margin;
  const bool broad = m >= impl_->options.broad_phase_min_obstacles;
  for (int i = 0; i < nl && m > 0; ++i) {
    if (!options.cull) {
      w.pairs += m;
      for (int j = 0; j < m; ++j)
        if (w.pairCollides(i, j)) return true;
      continue;
    }
    // Far obstacles more than the margin away cannot touch (and after a rebuild, the far ones'
    // bounds exceed the radius, which is above the margin): only the near list is looked at.
    // Below broad_phase_min_obstacles, every obstacle is (no partitions).
    CollisionWorkspace::Impl::Candidates c{};
    if (broad) {
      c = w.candidates(i, std::nextafter(margin, kInf), impl_->options.broad_phase_radius + margin);
    } else {
      w.pairs += m;
    }
    const int count = broad ? c.count : m;
    for (int k = 0; k < count; ++k) {
      const int j = broad ? c.list[k] : k;
      const double cheap = broad && c.fresh ? w.bounds[j] : impl_->cheapBound(i, j, w.a[i], w.b[i]);
      if (cheap > margin) continue;
      const Impl::ClosedForm cf = impl_->closedForm(i, j, w.a[i], w.b[i], cheap);
      if (cf.value > margin) continue;
      // Decided in closed form unless within the margin of touching.
      if (options.closed_form && ((cf.exact && cf.value < -margin) || (!cf.exact && cf.overlap)))
        return true;
      if (w.pairCollides(i, j)) return true;
    }
  }
  for (int p = 0; p < selfPairCount(); ++p)
    if (w.selfCollides(p, options.cull, options.closed_form, margin)) return true;
  return false;
}

void CollisionWorld::distance(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionWorkspace& ws,
                              DistanceResult& out, const QueryOptions& options) const {
  CollisionWorkspace::Impl& w = *ws.impl_;
  checkWorkspace(impl_.get(), w);
  w.prepare(q);
  const int nl = linkCount();
  const long narrow0 = w.narrow;
  out.links.resize(nl);
  out.distance = kInf;
  out.link = out.obstacle = -1;
  out.link_name = out.obstacle_name = std::string_view();
  for (int i = 0; i < nl; ++i) {
    LinkDistance& ld = out.links[i];
    const Impl::Link& link = impl_->links[i];
    ld.name = link.name;
    ld.a = w.a[i];
    ld.b = w.b[i];
    ld.radius = link.radius;
    ld.point_on_link = ld.point_on_obstacle = w.a[i];
    ld.distance = w.linkBest(i, kInf, true, options.cull, false, false, &ld.obstacle,
                             &ld.point_on_link, &ld.point_on_obstacle);
    ld.obstacle_name = ld.obstacle >= 0 ? std::string_view(impl_->obstacles[ld.obstacle].name)
                                        : std::string_view();
    if (ld.distance < out.distance) {
      out.distance = ld.distance;
      out.link = i;
      out.obstacle = ld.obstacle;
      out.link_name = ld.name;
      out.obstacle_name = ld.obstacle_name;
    }
  }
  out.self.resize(selfPairCount());
  out.self_distance = kInf;
  for (int p = 0; p < selfPairCount(); ++p) {
    SelfDistance& sd = out.self[p];
    const Impl::SelfPair& sp = impl_->self[p];
    sd.first = impl_->links[sp.first].name;
    sd.second = impl_->links[sp.second].name;
    sd.distance = options.cull && sp.round ? w.selfBound(p) : w.selfDistance(p, true);
    out.self_distance = std::min(out.self_distance, sd.distance);
  }
  out.narrow_phase = static_cast<int>(w.narrow - narrow0);
}

DistanceResult CollisionWorld::distance(const Eigen::Ref<const Eigen::VectorXd>& q,
                                        CollisionWorkspace& ws, const QueryOptions& options) const {
  DistanceResult out;
  distance(q, ws, out, options);
  return out;
}

void CollisionWorld::linkClearances(const Eigen::Ref<const Eigen::VectorXd>& q,
                                    CollisionWorkspace& ws, double horizon, bool penetration_depth,
                                    Eigen::Ref<Eigen::VectorXd> out,
                                    const QueryOptions& options) const {
  checkSize("CollisionWorld::linkClearances out", clearanceCount(), out.size());
  out.setConstant(-kInf);
  refineClearances(q, ws, horizon, penetration_depth, out, options);
}

void CollisionWorld::postureLevers(const Eigen::Ref<const Eigen::VectorXd>& q,
                                   CollisionWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> out) const {
  CollisionWorkspace::Impl& w = *ws.impl_;
  checkWorkspace(impl_.get(), w);
  const int n = arm().dof(), nl = linkCount(), nc = clearanceCount();
  checkSize("CollisionWorld::postureLevers rows", nc, out.rows());
  checkSize("CollisionWorld::postureLevers cols", n, out.cols());
  w.prepare(q);
  constexpr int kMaxJoints = 32;
  checkArgument(n <= kMaxJoints, "CollisionWorld::postureLevers: at most 32 joints");
  // Joint origins and axes in world coordinates, one array per coordinate (padded to an even
  // length), so that a link's entries are computed two joints at a time (SIMD packets of two).
  // Each entry is the same arithmetic as Vector3d's: (x0 + x1) + x2 for a dot product or a
  // squared norm.
  alignas(16) double ox[kMaxJoints], oy[kMaxJoints], oz[kMaxJoints];
  alignas(16) double ux[kMaxJoints], uy[kMaxJoints], uz[kMaxJoints];
  alignas(16) double lever[kMaxJoints];
  bool prismatic[kMaxJoints];
  for (int j = 0; j < n; ++j) {
    const JointSpec& joint = impl_->arm.joints()[j];
    const Eigen::Vector3d origin = w.arm.frames[j].translation();
    const Eigen::Vector3d axis = w.arm.frames[j].linear() * joint.axis;
    w.axis_world[j] = axis;  // (linkPlanes' prepareAxes: the same values)
    w.origin_world[j] = origin;
    ox[j] = origin.x();
    oy[j] = origin.y();
    oz[j] = origin.z();
    ux[j] = axis.x();
    uy[j] = axis.y();
    uz[j] = axis.z();
    prismatic[j] = joint.type == JointType::kPrismatic;
  }
  w.axes_ready = true;
  if (n % 2) ox[n] = oy[n] = oz[n] = ux[n] = uy[n] = uz[n] = 0.0;
  out.setZero();
  double* data = out.data();
  const Eigen::Index stride = out.outerStride();
  using Pair = Eigen::Array2d;
  using In = Eigen::Map<const Pair, Eigen::Aligned16>;
  for (int i = 0; i < nl; ++i) {
    const Impl::Link& l = impl_->links[i];
    const int m = std::min(l.body, n - 1) + 1;  // the joints that move the link
    const double extra = l.general ? l.radius : 0.0;
    // The distance from a line is convex along a segment: the core's largest is at an end.
    const Pair ax = Pair::Constant(w.a[i].x()), ay = Pair::Constant(w.a[i].y()),
               az = Pair::Constant(w.a[i].z());
    const Pair bx = Pair::Constant(w.b[i].x()), by = Pair::Constant(w.b[i].y()),
               bz = Pair::Constant(w.b[i].z());
    for (int j = 0; j < m; j += 2) {
      const Pair jx = In(ox + j), jy = In(oy + j), jz = In(oz + j);
      const Pair vx = In(ux + j), vy = In(uy + j), vz = In(uz + j);
      const Pair dax = ax - jx, day = ay - jy, daz = az - jz;
      const Pair dbx = bx - jx, dby = by - jy, dbz = bz - jz;
      const Pair pa = (dax * vx + day * vy) + daz * vz;
      const Pair pb = (dbx * vx + dby * vy) + dbz * vz;
      const Pair na = (dax * dax + day * day) + daz * daz;
      const Pair nb = (dbx * dbx + dby * dby) + dbz * dbz;
      Eigen::Map<Pair, Eigen::Aligned16>(lever + j) =
          (na - pa * pa).max(nb - pb * pb).max(0.0).sqrt() + extra;
    }
    double* entry = data + i;
    for (int j = 0; j < m; ++j, entry += stride) *entry = prismatic[j] ? 1.0 : lever[j];
  }
  for (int p = 0; p < nc - nl; ++p) {
    const Impl::SelfRow& row = impl_->self_rows[p];
    const double* from = data + row.j0 * stride + row.link;
    double* to = data + row.j0 * stride + nl + p;
    for (int j = row.j0; j < row.j1; ++j, from += stride, to += stride) *to = *from;
  }
}

void CollisionWorld::refineClearances(const Eigen::Ref<const Eigen::VectorXd>& q,
                                      CollisionWorkspace& ws, double horizon,
                                      bool penetration_depth, Eigen::Ref<Eigen::VectorXd> bounds,
                                      const QueryOptions& options) const {
  CollisionWorkspace::Impl& w = *ws.impl_;
  checkWorkspace(impl_.get(), w);
  checkSize("CollisionWorld::refineClearances bounds", clearanceCount(), bounds.size());
  const int nl = linkCount(), nc = clearanceCount();
  const bool broad = obstacleCount() >= impl_->options.broad_phase_min_obstacles;
  bool any = false;
  for (int i = 0; i < nc; ++i) any = any || !(bounds[i] >= horizon);
  if (!any) return;  // not even forward kinematics
  w.prepare(q);
  for (int i = 0; i < nc; ++i) {
    if (bounds[i] >= horizon) continue;
    bounds[i] =
        i < nl ? w.linkBest(i, horizon, penetration_depth, options.cull, options.closed_form, broad,
                            nullptr, nullptr, nullptr)
               : w.selfBest(i - nl, horizon, penetration_depth, options.cull, options.closed_form);
  }
}

}  // namespace imitate

namespace imitate {

int CollisionWorld::linkPlanes(const Eigen::Ref<const Eigen::VectorXd>& q, CollisionWorkspace& ws,
                               int i, double horizon, int max_planes, double* offsets,
                               double* slopes, double& far) const {
  CollisionWorkspace::Impl& w = *ws.impl_;
  checkWorkspace(impl_.get(), w);
  checkArgument(i >= 0 && i < linkCount(), "CollisionWorld::linkPlanes: no such link");
  far = kInf;
  const int m = obstacleCount(), n = arm().dof();
  const Impl::Link& l = impl_->links[i];
  if (l.general || m >= impl_->options.broad_phase_min_obstacles) return -1;
  w.prepare(q);
  w.prepareAxes();
  w.track_nearest = !w.nearest.empty();
  const Eigen::Vector3d& e0 = w.a[i];
  const Eigen::Vector3d& e1 = l.sphere ? w.a[i] : w.b[i];
  double* bounds = w.bounds.data();
  const bool known_bounds = w.link_cheap_stamp[i] == w.stamp;  // (linkBest's, this posture)
  for (int j = 0; j < m; ++j) {
    bounds[j] = known_bounds ? w.link_cheap[static_cast<size_t>(i) * m + j]
                             : impl_->cheapBound(i, j, w.a[i], w.b[i]);
    if (std::isnan(bounds[j])) return -1;
  }
  const int moving = std::min(l.body, n - 1) + 1;  // the joints that move the link
  int planes = 0;
  while (planes < max_planes) {
    int j = -1;  // the nearest obstacle below the horizon without a plane yet
    for (int k = 0; k < m; ++k)
      if (bounds[k] < horizon && (j < 0 || bounds[k] < bounds[j])) j = k;
    if (j < 0) break;
    const Impl::Obs& o = impl_->obs[j];
    // A point p of the link's core (nearest the obstacle, for a tight plane), the obstacle's
    // point c nearest p and the normal u = (p - c) / |p - c|: the obstacle is convex, so it lies
    // in {x : u.(x - c) <= 0} whichever p was taken.
    Eigen::Vector3d u = Eigen::Vector3d::Zero(), c = Eigen::Vector3d::Zero();
    switch (o.type) {
      case ShapeType::kSphere:
      case ShapeType::kCapsule: {
        const detail::SegmentSegmentNearest near =
            detail::segmentSegmentNearest(e0, e1, o.c1, o.c2);
        const Eigen::Vector3d p = e0 + near.s * (e1 - e0);
        const Eigen::Vector3d axis = o.c2 - o.c1;
        const double len2 = axis.squaredNorm();
        const double t = len2 > 0.0 ? std::clamp((p - o.c1).dot(axis) / len2, 0.0, 1.0) : 0.0;
        const Eigen::Vector3d core = o.c1 + t * axis;  // the core's point nearest p
        const Eigen::Vector3d d = p - core;
        const double len = d.norm();
        if (!(len > o.radius)) return -1;  // p inside the obstacle
        u = d / len;
        c = core + o.radius * u;
        break;
      }
      case ShapeType::kBox: {
        const Eigen::Vector3d la = o.rot_t * (e0 - o.center), lb = o.rot_t * (e1 - o.center);
        const double* known = w.knownNearestT(i, j);  // (the refresh's closed form found it)
        const double t = known ? *known : detail::segmentBoxNearest(la, lb, o.half).t;
        const Eigen::Vector3d pl = la + t * (lb - la);
        const Eigen::Vector3d cl = pl.cwiseMax(-o.half).cwiseMin(o.half);  // the box's nearest
        const Eigen::Vector3d d = pl - cl;
        const double len = d.norm();
        if (!(len > 0.0)) return -1;  // the core meets the box
        u = o.rot_t.transpose() * (d / len);
        c = o.center + o.rot_t.transpose() * cl;
        break;
      }
    }
    offsets[2 * planes] = u.dot(e0 - c) - l.radius;
    offsets[2 * planes + 1] = u.dot(e1 - c) - l.radius;
    double* row0 = slopes + static_cast<Eigen::Index>(2 * planes) * n;
    double* row1 = row0 + n;
    for (int k = 0; k < n; ++k) {
      if (k >= moving) {
        row0[k] = row1[k] = 0.0;
      } else if (arm().joints()[k].type == JointType::kPrismatic) {
        row0[k] = row1[k] = u.dot(w.axis_world[k]);
      } else {
        // u.(w x (E - o)) = (E - o).(u x w)
        const Eigen::Vector3d uw = u.cross(w.axis_world[k]);
        row0[k] = uw.dot(e0 - w.origin_world[k]);
        row1[k] = uw.dot(e1 - w.origin_world[k]);
      }
    }
    bounds[j] = kInf;  // has its plane
    ++planes;
  }
  for (int j = 0; j < m; ++j) far = std::min(far, bounds[j]);
  return planes;
}

}  // namespace imitate
