// libFuzzer harness: imitate::fuzz::sceneYaml (see entry_points.hpp). Seeds:
// fuzz/corpus/scene_yaml/.
#include "fuzz_main.hpp"

IMITATE_FUZZ_TARGET(imitate::fuzz::sceneYaml)
