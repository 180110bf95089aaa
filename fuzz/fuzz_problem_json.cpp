// libFuzzer harness: imitate::fuzz::problemJson (see entry_points.hpp). Seeds:
// fuzz/corpus/problem_json/.
#include "fuzz_main.hpp"

IMITATE_FUZZ_TARGET(imitate::fuzz::problemJson)
