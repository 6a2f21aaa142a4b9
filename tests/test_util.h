// Helpers shared by the tests: temporary folders, small scenes, and running
// the reference on them.
#pragma once

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "reference/ao_reference.h"
#include "scenes/builtin/mesh_builder.h"
#include "tests/temp_dir.h"

namespace ssao::test {

inline ImageChannels render(const Scene& scene, const View& view, ReferenceSettings s,
                            int threads = 0) {
    const EmbreeScene embree(scene, threads);
    ReferenceStats stats;
    return render_reference(embree, view, s, stats);
}

inline View look_down(double height, double fov_deg = 60) {
    View v;
    v.name = "down";
    v.eye = {0, height, 0};
    v.target = {0, 0, 0};
    v.up = {0, 0, -1};
    v.fov_y_deg = fov_deg;
    v.near = 0.01;
    v.far = 100;
    return v;
}

} // namespace ssao::test
