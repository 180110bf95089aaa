// libFuzzer harness: imitate::fuzz::demonstrationsCsv (see entry_points.hpp). Seeds:
// fuzz/corpus/demonstrations_csv/.
#include "fuzz_main.hpp"

IMITATE_FUZZ_TARGET(imitate::fuzz::demonstrationsCsv)
