// libFuzzer harness: imitate::fuzz::solutionLibrary (see entry_points.hpp). Seeds:
// fuzz/corpus/solution_library/.
#include "fuzz_main.hpp"

IMITATE_FUZZ_TARGET(imitate::fuzz::solutionLibrary)
