#include "imitate/core/default_model.hpp"

namespace imitate {

VelocityModel learnDefaultModel(const ArmModel& arm, const ReachingTask& task,
                                const DefaultModelOptions& options) {
  const DemoSet demos = synthesizeDemonstrations(arm, task, options.demos, options.demo_seed);
  return learnVelocityModel(demos, options.fit, options.align);
}

}  // namespace imitate
