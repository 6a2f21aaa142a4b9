// The whole sweep of `ssaobench sweep`, defined in cmd_sweep.cpp beside the
// command: render (sweep_render.h), or with --render-only /
// --references-only only that part, and score (sweep_score.h).
#pragma once

#include "bench/sweep_render.h"

namespace ssao {

void run_sweep(SweepOptions options);

} // namespace ssao
