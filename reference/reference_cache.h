// The reference cache: a rendered reference is stored under a key that hashes
// everything that changes it (geometry, camera, resolution, radius, ray and
// batch counts, seed, definitions and the algorithm's version) and reused.
//
// Location: --cache DIR, else $SSAOBENCH_CACHE, else
// $XDG_CACHE_HOME/ssaobench, else ~/.cache/ssaobench; files live in its
// references/ folder as <scene>-<view>-<key>.exr.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "common/image.h"
#include "reference/reference_settings.h"
#include "scenes/scene.h"

namespace ssao {

// Bumped whenever a change to the reference would change its pixels.
inline constexpr int kReferenceAlgorithmVersion = 2; // 2: uniform sin(theta) without cancellation

std::filesystem::path default_cache_dir();

std::string reference_cache_key(const Scene& scene, const View& view,
                                const ReferenceSettings& settings);

std::filesystem::path reference_cache_path(const std::filesystem::path& cache_dir,
                                           const Scene& scene, const View& view,
                                           const std::string& key);

// Bumped whenever a change to an oracle would change its pixels.
inline constexpr int kOracleAlgorithmVersion = 1;

// An oracle's image: the reference's key, the oracle and its thickness (0
// for oracles that take none). Stored beside the references as
// <scene>-<view>-oracle-<label>-<key>.exr.
std::string oracle_cache_key(const std::string& reference_key, const std::string& oracle,
                             double thickness);
std::filesystem::path oracle_cache_path(const std::filesystem::path& cache_dir, const Scene& scene,
                                        const View& view, const std::string& label,
                                        const std::string& key);

// The cache entry at `path` when it exists and holds `key` (its
// ssaobench.cache_key attribute): a file put there by hand, or another
// scene's, is never used. Absent: nullopt, `mismatch` empty; present with
// another key: nullopt, `mismatch` says which. A damaged file is an error.
std::optional<ImageChannels> read_cache_entry(const std::filesystem::path& path,
                                              const std::string& key, std::string& mismatch);

} // namespace ssao
