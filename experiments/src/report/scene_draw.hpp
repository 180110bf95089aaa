// The scene of DIR/scene.json (read by the collision layer, scene.hpp) as line segments for the
// figures. Internal to the report.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "results.hpp"

namespace imitate::report {

using Segment = std::pair<Point, Point>;

struct SceneDraw {
  bool loaded = false;
  std::string note;  ///< why it was not loaded, or what was left out
  std::vector<std::vector<Segment>> shapes;
  std::vector<std::string> names;
  std::optional<Point> target;
};

/// Reads DIR/scene.json. Never throws: a missing or invalid file gives no shapes and a note.
/// Shapes larger than the task (a table, a wall: over 0.5 m from centre to corner) are left out.
SceneDraw loadSceneDraw(const std::string& dir);

/// The shapes' segments as gnuplot `vectors` data: x y z dx dy dz per line.
std::string segmentsData(const std::vector<std::vector<Segment>>& shapes);

}  // namespace imitate::report
