// add_scaled of line_ops.h.
#include "bench/metrics/line_ops.h"

#include "common/vector_clones.h"

namespace ssao::metrics {

SSAO_VECTOR_CLONES void add_scaled(float* __restrict out, const float* __restrict in, float weight,
                                   int n) {
    for (int x = 0; x < n; ++x) {
        out[x] += weight * in[x];
    }
}

} // namespace ssao::metrics
