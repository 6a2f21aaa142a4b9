// The error budget of a sweep (analysis/error_budget.csv): for every method
// row, the RMSE of the raw AO against the reference at each stage of the
// chain reference -> onscreen -> heightfield and thick (best T) -> the
// method's limit -> the method at N, raw -> blurred, and each stage against
// the stage before it, each with its 95% block-bootstrap interval. The
// stages are reference points, not parts that add up: a biased method can
// land below an oracle, and a step can be larger than the RMSE it leads to.
#pragma once

#include <filesystem>

#include "bench/sweep_csv.h"

namespace ssao {

// `sweep` is DIR/sweep.csv; writes out/error_budget.csv (nothing, with a
// note, when the sweep has no oracle rows). Returns the rows written.
std::size_t write_error_budget(const CsvTable& sweep, const std::filesystem::path& dir,
                               const std::filesystem::path& out);

} // namespace ssao
