// Bulk draws from an Rng that leave its stream exactly where the one-at-a-time calls would:
// the same values, in the same order, from the same number of engine outputs. The rollout loop
// of the step-wise exploration draws hundreds of normals per trial; these are the fast path.
#pragma once

#include <cstddef>

#include "imitate/core/random.hpp"

namespace imitate {

/// out[0..count) = count calls of rng.normal(), bit for bit, in order. The engine outputs are
/// drawn in short blocks first and transformed afterwards, so the transforms (log, cos, sqrt)
/// of a block overlap in the pipeline. Allocation-free.
void fillNormals(Rng& rng, double* out, std::size_t count);

/// Advances rng exactly as `count` calls of rng.normal() would (the same engine outputs,
/// including Box-Muller's redraw of a zero first uniform), without computing the values.
void skipNormals(Rng& rng, std::size_t count);

}  // namespace imitate
