// libFuzzer harness: imitate::fuzz::modelJson (see entry_points.hpp). Seeds:
// fuzz/corpus/model_json/.
#include "fuzz_main.hpp"

IMITATE_FUZZ_TARGET(imitate::fuzz::modelJson)
