// libFuzzer harness: imitate::fuzz::suiteFamily (see entry_points.hpp). Seeds:
// fuzz/corpus/suite_family/.
#include "fuzz_main.hpp"

IMITATE_FUZZ_TARGET(imitate::fuzz::suiteFamily)
