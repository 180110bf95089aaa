// The URDF/SRDF arm loader (urdf_arm.hpp). urdfdom parses the URDF; the SRDF, and the line
// numbers and document order urdfdom does not keep, come from urdf_xml.cpp (tinyxml2).
#include "imitate/collision/urdf_arm.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "embedded_robots.hpp"
#include "imitate/core/error.hpp"
#include "urdf_xml.hpp"

namespace imitate {

namespace {

using detail::at;

// urdfdom says why it rejects a file through console_bridge's process-wide output handler.
// While urdfdom parses, this one collects the errors for the InputError instead of printing
// them. It is never destroyed: console_bridge keeps a pointer to it as its "previous" handler.
class ErrorCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      messages_ += (messages_.empty() ? "" : "; ") + text;
  }
  std::string take() { return std::exchange(messages_, std::string()); }

 private:
  std::string messages_;
};

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& text, std::string& errors) {
  static std::mutex mutex;
  static ErrorCollector* const collector = new ErrorCollector;
  const std::lock_guard<std::mutex> lock(mutex);
  console_bridge::OutputHandler* const previous = console_bridge::getOutputHandler();
  const console_bridge::LogLevel level = console_bridge::getLogLevel();
  console_bridge::useOutputHandler(collector);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    collector->log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, __FILE__, __LINE__);
    model.reset();
  }
  console_bridge::setLogLevel(level);
  console_bridge::useOutputHandler(previous);
  errors = collector->take();
  return model;
}

Eigen::Vector3d vec(const urdf::Vector3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

bool finite(const urdf::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) &&
         std::isfinite(p.position.z) && std::isfinite(p.rotation.x) &&
         std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) && std::isfinite(p.rotation.w);
}

// A rigid transform that remembers whether it is exactly the identity, so that composing with
// it does no arithmetic (a URDF's numbers reach the model unchanged where nothing is folded).
struct Frame {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  bool identity = true;

  // An urdf origin: its xyz as written, and exactly the identity rotation for rpy = 0 (urdfdom
  // turns rpy into a quaternion, which is then exactly (0, 0, 0, 1)).
  static Frame of(const urdf::Pose& p) {
    Frame f;
    const urdf::Rotation& r = p.rotation;
    const bool no_rotation = r.x == 0.0 && r.y == 0.0 && r.z == 0.0;
    if (!no_rotation) f.pose.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
    f.pose.translation() = vec(p.position);
    f.identity = no_rotation && f.pose.translation().isZero(0.0);
    return f;
  }
  static Frame of(const Eigen::Isometry3d& pose) { return {pose, false}; }

  Frame operator*(const Frame& o) const {
    if (o.identity) return *this;
    if (identity) return o;
    return {pose * o.pose, false};
  }
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const { return identity ? p : pose * p; }
};

bool movable(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
         j.type == urdf::Joint::PRISMATIC;
}

const char* typeName(const urdf::Joint& j) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

std::string quotedList(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

// Where a link hangs: its frame in the frame of its body (-1: the base).
struct Placement {
  int body = -1;
  Frame frame;
  int order = 0;  // document order of the link (traversal order without an index)
};

class Loader {
 public:
  Loader(const std::string& urdf_text, std::string urdf_source, const std::string& srdf_text,
         std::string srdf_source, const UrdfArmOptions& options)
      : urdf_source_(std::move(urdf_source)),
        srdf_source_(std::move(srdf_source)),
        options_(options) {
    std::string errors;
    model_ = parseWithUrdfdom(urdf_text, errors);
    if (!model_)
      throw InputError(at(urdf_source_, 0) + "the URDF does not parse" +
                       (errors.empty() ? std::string() : " (urdfdom: " + errors + ")"));
    // urdfdom drops a <collision> (or <visual>) it cannot read, logs an error and carries on.
    if (!errors.empty())
      throw InputError(at(urdf_source_, 0) + "urdfdom rejected part of the URDF: " + errors);
    index_ = detail::indexUrdf(urdf_text);
    if (!srdf_text.empty()) srdf_ = detail::parseSrdf(srdf_text, srdf_source_);
  }

  UrdfArm load() {
    checkSrdfNames();
    const std::string base = baseLink();
    const std::string tip = tipLink(base);
    buildChain(base, tip);
    attachOffChain();
    ArmGeometry geometry;
    geometry.links = shapes();
    std::optional<ArmModel> arm;
    try {
      arm.emplace(model_->getName(), joints_, tip_.pose, options_.base);
    } catch (const std::invalid_argument& e) {
      throw InputError(at(urdf_source_, 0) + e.what());
    }
    if (options_.self_collision) geometry.self_pairs = selfPairs(geometry);
    std::string why;
    if (!geometry.isValid(*arm, &why)) throw InputError(at(urdf_source_, 0) + why);
    UrdfArm result{std::move(*arm), std::move(geometry), postures(), {},
                   urdf_source_,    srdf_source_};
    for (const auto& d : srdf_.disabled) result.disabled_pairs.emplace_back(d.link1, d.link2);
    return result;
  }

 private:
  std::string atJoint(const std::string& name) const {
    return at(urdf_source_, index_.jointLine(name)) + "joint '" + name + "': ";
  }
  std::string atLink(const std::string& name) const {
    return at(urdf_source_, index_.linkLine(name)) + "link '" + name + "': ";
  }
  std::string robot() const { return "robot '" + model_->getName() + "'"; }
  std::string robotOfUrdf() const { return robot() + " of " + urdf_source_; }

  // ---- SRDF ---------------------------------------------------------------------------------

  void checkSrdfNames() {
    auto checkLink = [&](const std::string& link, int line, const std::string& what) {
      if (!model_->getLink(link))
        throw InputError(at(srdf_source_, line) + what + ": link '" + link + "' is not a link of " +
                         robotOfUrdf());
    };
    for (const auto& s : srdf_.group_states) {
      for (const auto& v : s.values) {
        const auto j = model_->getJoint(v.joint);
        const std::string where = at(srdf_source_, v.line) + "group_state '" + s.name + "': ";
        if (!j)
          throw InputError(where + "joint '" + v.joint + "' is not a joint of " + robotOfUrdf());
        if ((j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::PRISMATIC) && j->limits &&
            (v.value < j->limits->lower || v.value > j->limits->upper)) {
          std::ostringstream os;
          os << where << "joint '" << v.joint << "': value " << v.value
             << " is outside its limits [" << j->limits->lower << ", " << j->limits->upper << "]";
          throw InputError(os.str());
        }
        if (s.name == "default") default_values_[v.joint] = v.value;
      }
    }
    for (const auto& e : srdf_.end_effectors)
      checkLink(e.parent_link, e.line, "end_effector '" + e.name + "'");
    for (const auto& d : srdf_.disabled) {
      checkLink(d.link1, d.line, "disable_collisions");
      checkLink(d.link2, d.line, "disable_collisions");
    }
  }

  // ---- the chain ----------------------------------------------------------------------------

  urdf::LinkConstSharedPtr link(const std::string& name) const { return model_->getLink(name); }

  std::string baseLink() const {
    if (options_.base_link.empty()) return model_->getRoot()->name;
    if (!link(options_.base_link))
      throw InputError(at(urdf_source_, 0) + "base link '" + options_.base_link +
                       "' is not a link of " + robot());
    return options_.base_link;
  }

  bool below(const std::string& name, const std::string& base) const {
    for (auto l = link(name); l; l = l->getParent())
      if (l->name == base) return true;
    return false;
  }

  // Leaves below `l`, with the number of movable non-mimic joints on the way from `base`.
  void leaves(const urdf::Link& l, int count, std::vector<std::pair<std::string, int>>& out) const {
    if (l.child_joints.empty()) out.emplace_back(l.name, count);
    for (const auto& j : l.child_joints)
      leaves(*link(j->child_link_name), count + (movable(*j) && !j->mimic ? 1 : 0), out);
  }

  std::string tipLink(const std::string& base) const {
    if (!options_.tip_link.empty()) {
      if (!link(options_.tip_link))
        throw InputError(at(urdf_source_, 0) + "tip link '" + options_.tip_link +
                         "' is not a link of " + robot());
      return options_.tip_link;
    }
    // The SRDF's end effectors below the base.
    std::vector<std::string> parents;
    for (const auto& e : srdf_.end_effectors)
      if (below(e.parent_link, base) &&
          std::find(parents.begin(), parents.end(), e.parent_link) == parents.end())
        parents.push_back(e.parent_link);
    if (parents.size() == 1) return parents.front();
    if (parents.size() > 1)
      throw InputError(at(srdf_source_, 0) + "end effectors on links " + quotedList(parents) +
                       ": set the tip link");
    std::vector<std::pair<std::string, int>> found;
    leaves(*link(base), 0, found);
    int most = 0;
    for (const auto& f : found) most = std::max(most, f.second);
    std::vector<std::string> best;
    for (const auto& f : found)
      if (f.second == most) best.push_back(f.first);
    if (best.size() > 1)
      throw InputError(at(urdf_source_, 0) + "no tip link given: the leaves " + quotedList(best) +
                       " below '" + base + "' are each reached through " + std::to_string(most) +
                       " movable joints; set the tip link");
    return best.front();
  }

  // The chain's joints become joints_, fixed ones folding into the next origin or into tip_;
  // every chain link gets its placement.
  void buildChain(const std::string& base, const std::string& tip) {
    std::vector<urdf::JointConstSharedPtr> chain;
    for (auto l = link(tip); l->name != base;) {
      const auto& j = l->parent_joint;
      if (!j)
        throw InputError(at(urdf_source_, 0) + "chain does not connect: '" + tip +
                         "' is not below '" + base + "'");
      chain.push_back(j);
      l = link(j->parent_link_name);
    }
    std::reverse(chain.begin(), chain.end());
    Frame pending;  // from the current body's frame to the current link's
    int body = -1;
    place(base, body, pending);
    for (const auto& j : chain) {
      on_chain_.insert(j->name);
      const Frame origin = origin_of(*j);
      if (j->type == urdf::Joint::FIXED) {
        pending = pending * origin;
      } else {
        joints_.push_back(jointSpec(*j, pending * origin));
        body = static_cast<int>(joints_.size()) - 1;
        pending = Frame();
      }
      place(j->child_link_name, body, pending);
    }
    if (joints_.empty())
      throw InputError(at(urdf_source_, 0) + "the chain '" + base + "' -> '" + tip +
                       "' has no movable (revolute, continuous or prismatic) joint");
    tip_ = pending;
  }

  Frame origin_of(const urdf::Joint& j) const {
    if (!finite(j.parent_to_joint_origin_transform))
      throw InputError(atJoint(j.name) + "<origin> is not finite");
    return Frame::of(j.parent_to_joint_origin_transform);
  }

  Eigen::Vector3d axis_of(const urdf::Joint& j) const {
    const Eigen::Vector3d axis = vec(j.axis);
    if (!axis.allFinite() || axis.norm() == 0.0)
      throw InputError(atJoint(j.name) + "<axis> must be a finite non-zero vector");
    return axis;
  }

  JointSpec jointSpec(const urdf::Joint& j, const Frame& origin) const {
    if (!movable(j))
      throw InputError(atJoint(j.name) + "a " + typeName(j) +
                       " joint on the chain is not supported (revolute, continuous, prismatic "
                       "and fixed are)");
    if (j.mimic)
      throw InputError(atJoint(j.name) + "a mimic joint (of '" + j.mimic->joint_name +
                       "') on the chain is not supported");
    JointSpec s;
    s.name = j.name;
    s.offset = origin.pose.translation();
    s.rotation = origin.pose.linear();
    s.axis = axis_of(j);
    s.type = j.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
    if (j.type == urdf::Joint::CONTINUOUS) {
      s.lower = -std::numeric_limits<double>::infinity();
      s.upper = std::numeric_limits<double>::infinity();
      return s;
    }
    if (!j.limits) throw InputError(atJoint(j.name) + "a " + typeName(j) + " joint needs <limit>");
    s.lower = j.limits->lower;
    s.upper = j.limits->upper;
    if (!std::isfinite(s.lower) || !std::isfinite(s.upper) || !(s.lower < s.upper)) {
      std::ostringstream os;
      os << atJoint(j.name) << "<limit> needs finite lower < upper, got lower " << s.lower
         << ", upper " << s.upper;
      throw InputError(os.str());
    }
    return s;
  }

  void place(const std::string& name, int body, const Frame& frame) {
    const auto it = index_.link_order.find(name);
    const int order =
        it != index_.link_order.end() ? it->second : static_cast<int>(placements_.size());
    placements_.emplace(name, Placement{body, frame, order});
    placed_.push_back(name);
  }

  // ---- links off the chain ------------------------------------------------------------------

  // A joint off the chain frozen: the SRDF default, a mimic's master through it, else 0
  // clamped into the limits.
  double frozenValue(const urdf::Joint& j, int depth = 0) const {
    if (j.mimic) {
      const auto master = model_->getJoint(j.mimic->joint_name);
      if (!master)
        throw InputError(atJoint(j.name) + "<mimic> names unknown joint '" + j.mimic->joint_name +
                         "'");
      if (depth > static_cast<int>(model_->joints_.size()))
        throw InputError(atJoint(j.name) + "<mimic> joints form a cycle");
      if (!std::isfinite(j.mimic->multiplier) || !std::isfinite(j.mimic->offset))
        throw InputError(atJoint(j.name) + "<mimic> is not finite");
      return j.mimic->multiplier * frozenValue(*master, depth + 1) + j.mimic->offset;
    }
    if (const auto it = default_values_.find(j.name); it != default_values_.end())
      return it->second;
    if ((j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::PRISMATIC) && j.limits)
      return std::max(j.limits->lower, std::min(j.limits->upper, 0.0));
    return 0.0;
  }

  Frame frozenMotion(const urdf::Joint& j) const {
    if (!movable(j)) return Frame();  // fixed, and floating or planar at their origin
    const double v = frozenValue(j);
    const Eigen::Vector3d axis = axis_of(j).normalized();
    if (v == 0.0) return Frame();
    if (j.type == urdf::Joint::PRISMATIC)
      return Frame::of(Eigen::Isometry3d(Eigen::Translation3d(v * axis)));
    return Frame::of(Eigen::Isometry3d(Eigen::AngleAxisd(v, axis)));
  }

  void attach(const urdf::Joint& j, const Placement& parent) {
    const Frame frame = parent.frame * origin_of(j) * frozenMotion(j);
    place(j.child_link_name, parent.body, frame);
    const Placement placement = placements_.at(j.child_link_name);
    for (const auto& child : link(j.child_link_name)->child_joints) attach(*child, placement);
  }

  void attachOffChain() {
    const std::vector<std::string> chain_links = placed_;
    for (const auto& name : chain_links)
      for (const auto& j : link(name)->child_joints)
        if (!on_chain_.count(j->name)) attach(*j, placements_.at(name));
  }

  // ---- shapes -------------------------------------------------------------------------------

  struct Element {
    const urdf::Collision* collision = nullptr;
    Frame origin;  // in the link's frame
    int line = 0;
  };

  std::vector<Element> elements(const urdf::Link& l) const {
    const auto written = index_.collision_lines.find(l.name);
    if (index_.ok && written != index_.collision_lines.end() &&
        written->second.size() != l.collision_array.size())
      throw InputError(atLink(l.name) + "urdfdom read " + std::to_string(l.collision_array.size()) +
                       " of its " + std::to_string(written->second.size()) +
                       " <collision> elements");
    std::vector<Element> out;
    for (size_t k = 0; k < l.collision_array.size(); ++k) {
      const urdf::Collision& c = *l.collision_array[k];
      const int line = index_.collisionLine(l.name, static_cast<int>(k));
      const std::string where = at(urdf_source_, line) + "link '" + l.name + "': ";
      if (!c.geometry) throw InputError(where + "<collision> without <geometry>");
      if (!finite(c.origin)) throw InputError(where + "<collision> <origin> is not finite");
      auto positive = [&](double v, const char* what) {
        if (!std::isfinite(v) || !(v > 0.0)) {
          std::ostringstream os;
          os << where << what << " must be positive and finite, got " << v;
          throw InputError(os.str());
        }
      };
      switch (c.geometry->type) {
        case urdf::Geometry::SPHERE:
          positive(static_cast<const urdf::Sphere&>(*c.geometry).radius, "sphere radius");
          break;
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*c.geometry);
          positive(b.dim.x, "box size x");
          positive(b.dim.y, "box size y");
          positive(b.dim.z, "box size z");
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
          positive(cy.radius, "cylinder radius");
          positive(cy.length, "cylinder length");
          break;
        }
        case urdf::Geometry::MESH:
          throw InputError(where + "mesh geometry '" +
                           static_cast<const urdf::Mesh&>(*c.geometry).filename +
                           "' is not supported (use spheres, boxes, cylinders or capsules)");
        default:
          throw InputError(where + "unknown <collision> geometry");
      }
      out.push_back({&c, Frame::of(c.origin), line});
    }
    return out;
  }

  // The sphere (not yet used) of `radius` whose centre is nearest `point`, within the
  // tolerance; -1 if none.
  int matchSphere(const std::vector<Element>& es, const std::vector<bool>& used,
                  const Eigen::Vector3d& point, double radius) const {
    const double tol = options_.capsule_tolerance;
    int best = -1;
    double best_distance = 0.0;
    for (size_t k = 0; k < es.size(); ++k) {
      if (used[k] || es[k].collision->geometry->type != urdf::Geometry::SPHERE) continue;
      const double r = static_cast<const urdf::Sphere&>(*es[k].collision->geometry).radius;
      const double d = (es[k].origin.pose.translation() - point).norm();
      if (std::abs(r - radius) <= tol && d <= tol && (best < 0 || d < best_distance)) {
        best = static_cast<int>(k);
        best_distance = d;
      }
    }
    return best;
  }

  // The link's shapes in its body's frame, each with the index of its first element.
  std::vector<std::pair<int, LinkShape>> linkShapes(const urdf::Link& l, const Placement& p) const {
    const std::vector<Element> es = elements(l);
    std::vector<bool> used(es.size(), false);
    std::vector<std::pair<int, LinkShape>> out;
    // Capsules first: a cylinder with a sphere of its radius on each end-cap centre.
    for (size_t k = 0; k < es.size(); ++k) {
      if (es[k].collision->geometry->type != urdf::Geometry::CYLINDER) continue;
      const auto& cy = static_cast<const urdf::Cylinder&>(*es[k].collision->geometry);
      const Eigen::Isometry3d& pose = es[k].origin.pose;
      used[k] = true;
      const int s1 =
          matchSphere(es, used, pose * Eigen::Vector3d(0, 0, -0.5 * cy.length), cy.radius);
      if (s1 >= 0) used[s1] = true;
      const int s2 =
          s1 < 0 ? -1
                 : matchSphere(es, used, pose * Eigen::Vector3d(0, 0, 0.5 * cy.length), cy.radius);
      if (s2 < 0) {
        used[k] = false;
        if (s1 >= 0) used[s1] = false;
        continue;
      }
      used[s2] = true;
      // The sphere centres as written; a is the one nearer the link frame's origin (the one
      // written first on a tie).
      int ia = std::min(s1, s2), ib = std::max(s1, s2);
      if (es[ib].origin.pose.translation().norm() < es[ia].origin.pose.translation().norm())
        std::swap(ia, ib);
      const double radius =
          std::max({cy.radius, static_cast<const urdf::Sphere&>(*es[ia].collision->geometry).radius,
                    static_cast<const urdf::Sphere&>(*es[ib].collision->geometry).radius});
      out.emplace_back(std::min({static_cast<int>(k), s1, s2}),
                       LinkShape::capsule("", p.body, p.frame * es[ia].origin.pose.translation(),
                                          p.frame * es[ib].origin.pose.translation(), radius));
    }
    for (size_t k = 0; k < es.size(); ++k) {
      if (used[k]) continue;
      const urdf::Geometry& g = *es[k].collision->geometry;
      const Eigen::Isometry3d pose = (p.frame * es[k].origin).pose;
      const int first = static_cast<int>(k);
      if (g.type == urdf::Geometry::SPHERE) {
        out.emplace_back(first,
                         LinkShape::sphere("", p.body, p.frame * es[k].origin.pose.translation(),
                                           static_cast<const urdf::Sphere&>(g).radius));
      } else if (g.type == urdf::Geometry::BOX) {
        out.emplace_back(
            first, LinkShape::box("", p.body, pose, vec(static_cast<const urdf::Box&>(g).dim)));
      } else {
        const auto& cy = static_cast<const urdf::Cylinder&>(g);
        out.emplace_back(first, LinkShape::cylinder("", p.body, pose, cy.radius, cy.length));
      }
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    for (size_t k = 0; k < out.size(); ++k) {
      out[k].second.name = out.size() == 1 ? l.name : l.name + "#" + std::to_string(k);
      out[k].second.link = l.name;
    }
    return out;
  }

  std::vector<LinkShape> shapes() const {
    std::vector<const std::string*> names;
    for (const auto& n : placed_) names.push_back(&n);
    std::stable_sort(names.begin(), names.end(), [&](const auto* x, const auto* y) {
      const Placement& a = placements_.at(*x);
      const Placement& b = placements_.at(*y);
      return a.body != b.body ? a.body < b.body : a.order < b.order;
    });
    std::vector<LinkShape> out;
    for (const auto* n : names)
      for (auto& s : linkShapes(*link(*n), placements_.at(*n))) out.push_back(std::move(s.second));
    if (out.empty())
      throw InputError(at(urdf_source_, 0) + "the arm's links have no <collision> shapes");
    return out;
  }

  std::vector<std::pair<int, int>> selfPairs(const ArmGeometry& g) const {
    std::set<std::pair<std::string, std::string>> disabled;
    for (const auto& d : srdf_.disabled) {
      disabled.emplace(d.link1, d.link2);
      disabled.emplace(d.link2, d.link1);
    }
    std::vector<std::pair<int, int>> pairs;
    const int n = static_cast<int>(g.links.size());
    for (int i = 0; i < n; ++i)
      for (int k = i + 1; k < n; ++k) {
        const LinkShape& a = g.links[i];
        const LinkShape& b = g.links[k];
        if (a.linkName() == b.linkName() || std::abs(a.body - b.body) <= 1) continue;
        if (disabled.count({a.linkName(), b.linkName()})) continue;
        pairs.emplace_back(i, k);
      }
    return pairs;
  }

  // ---- postures -----------------------------------------------------------------------------

  std::map<std::string, Eigen::VectorXd> postures() const {
    std::map<std::string, Eigen::VectorXd> out;
    const int n = static_cast<int>(joints_.size());
    for (const auto& s : srdf_.group_states) {
      auto [it, fresh] = out.try_emplace(s.name, Eigen::VectorXd(n));
      Eigen::VectorXd& q = it->second;
      if (fresh)
        for (int i = 0; i < n; ++i)
          q[i] = std::max(joints_[i].lower, std::min(joints_[i].upper, 0.0));
      for (const auto& v : s.values)
        for (int i = 0; i < n; ++i)
          if (joints_[i].name == v.joint) q[i] = v.value;
    }
    return out;
  }

  std::string urdf_source_;
  std::string srdf_source_;
  UrdfArmOptions options_;
  urdf::ModelInterfaceSharedPtr model_;
  detail::UrdfIndex index_;
  detail::Srdf srdf_;
  std::map<std::string, double> default_values_;  // SRDF "default" group_state
  std::vector<JointSpec> joints_;
  Frame tip_;
  std::set<std::string> on_chain_;               // chain joint names
  std::map<std::string, Placement> placements_;  // every link at or below the base
  std::vector<std::string> placed_;              // their names, chain links first
};

std::string readFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the " + what + " file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the " + what + " file");
  return text.str();
}

}  // namespace

UrdfArm parseUrdfArm(const std::string& urdf_text, const std::string& urdf_source,
                     const std::string& srdf_text, const std::string& srdf_source,
                     const UrdfArmOptions& options) {
  checkArgument(std::isfinite(options.capsule_tolerance) && options.capsule_tolerance >= 0.0,
                "UrdfArmOptions: capsule_tolerance must be finite and non-negative");
  return Loader(urdf_text, urdf_source, srdf_text, srdf_source, options).load();
}

UrdfArm loadUrdfArm(const std::string& urdf_path, const std::string& srdf_path,
                    const UrdfArmOptions& options) {
  const std::string urdf = readFile(urdf_path, "URDF");
  const std::string srdf = srdf_path.empty() ? std::string() : readFile(srdf_path, "SRDF");
  if (!srdf_path.empty() && srdf.empty()) throw InputError(srdf_path + ": the SRDF file is empty");
  return parseUrdfArm(urdf, urdf_path, srdf, srdf_path, options);
}

UrdfArm pandaArm(const UrdfArmOptions& options) {
  UrdfArmOptions o = options;
  if (o.base_link.empty()) o.base_link = "panda_link0";
  if (o.tip_link.empty()) o.tip_link = "panda_hand_tcp";
  const std::string source = "<builtin panda>";
  return parseUrdfArm(std::string(detail::pandaUrdf()), source, std::string(detail::pandaSrdf()),
                      source, o);
}

}  // namespace imitate
