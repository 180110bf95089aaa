// libFuzzer harness: imitate::fuzz::evaluateLine (see entry_points.hpp). Seeds:
// fuzz/corpus/evaluate_line/.
#include "fuzz_main.hpp"

IMITATE_FUZZ_TARGET(imitate::fuzz::evaluateLine)
