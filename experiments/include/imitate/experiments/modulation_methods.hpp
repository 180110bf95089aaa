// Reactive obstacle avoidance by DS modulation (collision/modulation.hpp) as methods of the
// harness, scored by the same Problem (contact model, reward, success rule) as every other:
//
// "modulation": one rollout of the model's own means with the modulation filter in the DS step,
// no learning (zero trials of adaptation). Its outcome is success, "stalled" (the arm came to
// rest short of the goal without contact: a local minimum of the modulation; the properties
// stall_hand_x/y/z, stall_clearance, stall_obstacle and stall_final_distance say where), or
// no_solution (contact, or still moving at the end of the horizon).
//
// "modulation+<method>" for every learning method of the registry (e.g. modulation+cmaes,
// modulation+nac): <method> adapts the GMM's velocity means while the modulation runs in every
// one of its rollouts. Its status is <method>'s; the properties add "stalled" (the best
// rollout's stall, 0/1) and the control-point count.
//
// Options: the modulation's own (modulationOptionTable(): rho, margin, distance_scale,
// influence, points_per_link, hand_weight, link_weight, damping, goal_radius) and stall_speed
// [rad/s] (the final joint speed below which a failed rollout counts as stalled); for the
// hybrids every other key goes to <method>. The method needs the Problem's scene contact model
// (requirements()): the obstacles and the arm's link geometry come from its collision world.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "imitate/core/method.hpp"

namespace imitate {

struct ModulationOptions;

/// "modulation" and "modulation+<m>" for every learning method m.
std::vector<std::string> modulationMethodNames();

/// Builds `name` with `options`; nullptr when `name` is not a modulation method. Throws
/// InputError for an unknown method after "modulation+", an unknown key or a bad value.
std::unique_ptr<Method> makeModulationMethod(const std::string& name,
                                             const std::map<std::string, std::string>& options);

/// `problem` with the modulation filter of its scene (obstacles and arm geometry from its
/// SceneContactModel) for its goal. Throws InputError when the problem has no arm or no scene
/// contact model.
std::shared_ptr<const Problem> modulatedProblem(const Problem& problem,
                                                const ModulationOptions& options);

}  // namespace imitate
