// Scene validation shared by validateScene and the YAML loader, which supplies the source
// position of each field. Internal to imitate::collision.
#pragma once

#include <functional>
#include <string>

#include "imitate/collision/scene.hpp"

namespace imitate::detail {

/// Returns the message prefix ("file:line:col: ") for a field path such as "obstacles[2].size".
using FieldLocator = std::function<std::string(const std::string& field)>;

/// Throws InputError "<where(field)><field>: <problem>" for the first inconsistency found.
void checkScene(const Scene& scene, const FieldLocator& where);

/// Height of the default target above the box's top face [m] (a scene default).
double targetAboveBox();

/// The field path of start i (0-based) for the way the task's starts are given.
std::string startField(const ReachingTask& task, int i);

}  // namespace imitate::detail
