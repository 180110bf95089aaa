// libFuzzer harness: imitate::fuzz::experimentSpec (see entry_points.hpp). Seeds:
// fuzz/corpus/experiment_spec/.
#include "fuzz_main.hpp"

IMITATE_FUZZ_TARGET(imitate::fuzz::experimentSpec)
