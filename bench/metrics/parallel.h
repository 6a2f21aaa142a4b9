// Row-parallel loops for the metrics (TBB). Each row's result depends only on
// its inputs, so results are the same at any thread count; reductions are
// done afterwards, serially, in a fixed order.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace ssao::metrics {

template <class F> void parallel_rows(int rows, F&& row) {
    tbb::parallel_for(tbb::blocked_range<int>(0, rows, 8), [&](const tbb::blocked_range<int>& r) {
        for (int y = r.begin(); y != r.end(); ++y) {
            row(y);
        }
    });
}

} // namespace ssao::metrics
