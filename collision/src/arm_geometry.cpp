#include "imitate/collision/arm_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace imitate {

namespace {
// Largest change of a capsule's length over the test postures that still counts as rigid [m].
constexpr double kRigidTolerance = 1e-9;
}  // namespace

ArmGeometry ArmGeometry::hoap3() {
  ArmGeometry g;
  g.links = {{"upper_arm", 2, 3, kHoap3UpperArmRadius},
             {"forearm", 3, 4, kHoap3ForearmRadius},
             {"hand", 4, 4, kHoap3HandRadius}};
  return g;
}

int ArmGeometry::find(const std::string& name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

double ArmGeometry::handRadius(const ArmModel& arm) const {
  double r = 0.0;
  for (const auto& l : links)
    if (l.from_point == arm.dof() || l.to_point == arm.dof()) r = std::max(r, l.radius);
  return r;
}

bool ArmGeometry::isValid(const ArmModel& arm, std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (links.empty()) return fail("ArmGeometry needs at least one link");
  std::set<std::string> names;
  const int n = arm.dof();
  for (const auto& l : links) {
    if (l.name.empty()) return fail("ArmGeometry: a link has an empty name");
    if (!names.insert(l.name).second) return fail("ArmGeometry: duplicate link '" + l.name + "'");
    if (l.from_point < 0 || l.from_point > n || l.to_point < 0 || l.to_point > n)
      return fail("ArmGeometry: link '" + l.name + "' needs points in 0.." + std::to_string(n));
    if (!(std::isfinite(l.radius) && l.radius > 0.0))
      return fail("ArmGeometry: link '" + l.name + "' needs a positive radius");
  }
  // Rigidity: the segment length at every corner of the joint box (and the centre) must agree.
  ArmData data(arm);
  const JointLimits& lim = arm.limits();
  std::vector<double> length(links.size(), -1.0);
  Eigen::VectorXd q(n);
  for (int corner = 0; corner <= (1 << n); ++corner) {
    for (int j = 0; j < n; ++j) {
      const double lo = std::isfinite(lim.lower[j]) ? lim.lower[j] : -M_PI;
      const double hi = std::isfinite(lim.upper[j]) ? lim.upper[j] : M_PI;
      q[j] = corner == (1 << n) ? 0.5 * (lo + hi) : ((corner >> j) & 1 ? hi : lo);
    }
    arm.forwardKinematics(q, data);
    for (size_t i = 0; i < links.size(); ++i) {
      const double len =
          (data.points.col(links[i].to_point) - data.points.col(links[i].from_point)).norm();
      if (length[i] < 0.0) {
        length[i] = len;
      } else if (std::abs(len - length[i]) > kRigidTolerance) {
        return fail("ArmGeometry: link '" + links[i].name +
                    "' joins points on different rigid bodies (its length changes with the "
                    "posture)");
      }
    }
  }
  return true;
}

}  // namespace imitate
