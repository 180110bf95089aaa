// imitate: the command-line tool. `imitate --help` lists the subcommands; each has --help.
#include <iostream>

#include "cli_common.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "imitate: obstacle-aware imitation learning. GMM/GMR over time and joint velocities "
      "modulates a spring-damper dynamical system; when an obstacle blocks the movement, "
      "reinforcement learning adapts the GMM's velocity means."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "imitate 0.1.0");
  imitate::cli::registerPipelineCommands(app);
  imitate::cli::registerRolloutCommands(app);
  imitate::cli::registerAdaptCommand(app);
  imitate::cli::registerProblemCommands(app);
  imitate::cli::registerExperimentCommands(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
