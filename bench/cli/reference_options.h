// The options `reference` and `oracle` share: scene, view, rays, batches,
// radius, size, threads, seed, obscurance, cache, cards and output, and the
// settings and scene they give.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include "reference/reference_cache.h"
#include "reference/reference_settings.h"
#include "scenes/scene.h"
#include "scenes/scene_card.h"
#include "scenes/scene_library.h"

namespace ssao {

struct ReferenceOptions {
    std::string scene;
    std::string view = "0";
    int rays = 256;
    int batches = 16;
    std::optional<double> radius; // default: the card's
    std::optional<int> width;
    std::optional<int> height;
    int threads = 0;
    std::uint64_t seed = 0;
    bool obscurance = false;
    std::string normal = "geometric";
    std::string cache_dir = default_cache_dir().string();
    bool no_cache = false;
    std::string out;
    std::string cards_dir = default_cards_dir().string();
    std::string scene_root = default_scene_root().string();

    std::filesystem::path cache() const {
        return no_cache ? std::filesystem::path() : std::filesystem::path(cache_dir);
    }
};

void add_reference_options(CLI::App* sub, ReferenceOptions& o);

// The settings from the options and the card; InputError on bad values
// (before any slow load) or an --out that is not an .exr.
ReferenceSettings reference_settings(const ReferenceOptions& o, const SceneCard& card);

// What a reference or oracle run needs, from its options: the card, the
// settings (checked before the possibly slow load) and the scene (its
// dropped triangles reported); the output's folder is made.
struct ReferenceRun {
    SceneCard card;
    ReferenceSettings settings;
    Scene scene;
    double load_seconds = 0; // reading and finalising the scene
};
ReferenceRun prepare_reference_run(const ReferenceOptions& o);

// --normal: true for "shading", false for "geometric"; InputError otherwise.
bool parse_normal(const std::string& normal);

// Limits the worker threads while it lives (threads = 0: every core).
std::unique_ptr<tbb::global_control> limit_threads(int threads);

// OUT, or OUT-<suffix>.exr beside it.
std::filesystem::path output_path(const std::filesystem::path& out, const std::string& suffix);

} // namespace ssao
