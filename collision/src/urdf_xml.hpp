// The XML side of the URDF loader, on tinyxml2: the SRDF reader (group_state, end_effector and
// disable_collisions; everything else in an SRDF is ignored) and an index of a URDF's links and
// joints (document order and line numbers, which urdfdom's model does not keep) for the
// loader's ordering and messages. Internal to imitate::collision; urdf_arm.cpp checks the names
// against the URDF.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace imitate::detail {

struct SrdfJointValue {
  std::string joint;
  double value = 0.0;  ///< finite
  int line = 0;
};

struct SrdfGroupState {
  std::string name;
  std::string group;
  int line = 0;
  std::vector<SrdfJointValue> values;  ///< in document order
};

struct SrdfEndEffector {
  std::string name;
  std::string parent_link;
  int line = 0;
};

struct SrdfDisabledPair {
  std::string link1;
  std::string link2;
  int line = 0;
};

struct Srdf {
  std::vector<SrdfGroupState> group_states;
  std::vector<SrdfEndEffector> end_effectors;
  std::vector<SrdfDisabledPair> disabled;
};

/// Throws InputError "<source>[:line]: ..." when the text is not XML, its root is not <robot>,
/// a used element lacks a required attribute, or a joint value is not one finite number.
Srdf parseSrdf(const std::string& text, const std::string& source);

/// "<source>:<line>: " (or "<source>: " when line <= 0).
std::string at(const std::string& source, int line);

/// Where a URDF's links and joints are written. Empty (ok false) when tinyxml2 rejects the
/// text; the loader then names elements without line numbers.
struct UrdfIndex {
  bool ok = false;
  std::map<std::string, int> link_line;   ///< <link name=...> line
  std::map<std::string, int> link_order;  ///< 0, 1, ... in document order
  std::map<std::string, int> joint_line;  ///< <joint name=...> line
  /// Line of each <collision> of each link, in document order.
  std::map<std::string, std::vector<int>> collision_lines;

  int linkLine(const std::string& name) const;
  int jointLine(const std::string& name) const;
  int collisionLine(const std::string& link, int k) const;
};

UrdfIndex indexUrdf(const std::string& text);

}  // namespace imitate::detail
