// The reference cache: a rendered reference is stored under a key that hashes
// everything that changes it (geometry, camera, resolution, radius, ray and
// batch counts, seed, definitions and the algorithm's version) and reused.
//
// Location: --cache DIR, else $SSAOBENCH_CACHE, else
// $XDG_CACHE_HOME/ssaobench, else ~/.cache/ssaobench; files live in its
// references/ folder as <scene>-<view>-<key>.exr.
#pragma once

#include <filesystem>
#include <string>

#include "reference_settings.h"
#include "scene.h"

namespace ssao {

// Bumped whenever a change to the reference would change its pixels.
inline constexpr int kReferenceAlgorithmVersion = 2; // 2: uniform sin(theta) without cancellation

std::filesystem::path default_cache_dir();

std::string reference_cache_key(const Scene& scene, const View& view,
                                const ReferenceSettings& settings);

std::filesystem::path reference_cache_path(const std::filesystem::path& cache_dir,
                                           const Scene& scene, const View& view,
                                           const std::string& key);

} // namespace ssao
