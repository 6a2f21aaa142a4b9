// The oracles: AO images computed on the CPU like the reference (its camera,
// radius, rays, batches, seeds, standard errors, EXR layout, metadata and
// cache), each the exact AO under one model of what a screen-space method
// knows. An oracle is a reference point, not a bound: a biased method can
// land below it. One oracle is one file plus one entry in
// oracle_registry.cpp and its description in oracle_catalogue.cpp (what its
// model knows and loses, its place in the error budget); or, from outside
// the build, a register_oracle_info and a register_oracle call (as the
// tests' dummy oracle does). The sweep, its cache, the error budget and the
// plots then take it up by name.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "reference/ao_render.h"
#include "reference/oracle_catalogue.h"
#include "reference/oracles/layer_trace.h"

namespace ssao {

// What an oracle prepares once per view; then one blocker per worker.
class OracleView {
  public:
    virtual ~OracleView() = default;
    virtual int variants() const = 0;
    virtual std::unique_ptr<RayBlocker> blocker() const = 0;
};

struct OracleInput {
    const EmbreeScene& scene; // the whole scene, in whose frame the rays are made
    const Camera& camera;
    const PrimaryHits& hits;
    const ReferenceSettings& settings;
    const std::vector<double>& thickness; // in units of R, one variant each
    int threads;
};

struct Oracle {
    const OracleInfo& info; // its name and model (oracle_catalogue.h)
    std::unique_ptr<OracleView> (*prepare)(const OracleInput&) = nullptr;
};

const std::deque<Oracle>& oracles();
// Adds an oracle whose description is in the catalogue (register_oracle_info);
// std::logic_error when it has an implementation already.
void register_oracle(const Oracle& oracle);
// InputError naming the value and the valid names.
const Oracle& find_oracle(const std::string& name);

// The oracle's images of one view, in the reference's layout: one per
// thickness for an oracle that takes one, else one. Stats cover the whole
// oracle (primary hits, preparation and AO rays).
std::vector<ImageChannels> render_oracle(const Oracle& oracle, const EmbreeScene& scene,
                                         const View& view, const ReferenceSettings& settings,
                                         const std::vector<double>& thickness, int threads,
                                         ReferenceStats& stats,
                                         const std::function<void(double)>& progress = {});

// The heightfield and the thick oracle at `thickness` in one march: images
// [heightfield, thick at thickness[0], ...]. The heightfield is the slab of
// infinite thickness, and a march stops only when every variant is blocked,
// so each image holds the same bits as its oracle rendered alone, for about
// the time of the thick oracle alone. Stats cover the whole pass.
std::vector<ImageChannels> render_depth_marches(const EmbreeScene& scene, const View& view,
                                                const ReferenceSettings& settings,
                                                const std::vector<double>& thickness, int threads,
                                                ReferenceStats& stats,
                                                const std::function<void(double)>& progress = {});

// What the layered oracles know beyond the depth buffer, per texel (row-major;
// a vector left empty is not used).
struct DepthLayers {
    // The front layer's own thickness in depth units; NaN where it has none
    // (each variant's slab of T R there).
    std::vector<double> front_thickness;
    // A second layer behind the first, with a slab of each variant's T R.
    std::vector<std::optional<LayerHit>> second;
};

// The oracles' own preparations (one file each).
std::unique_ptr<OracleView> prepare_onscreen(const OracleInput& in);
std::unique_ptr<OracleView> prepare_depth_march(const OracleInput& in);
std::unique_ptr<OracleView> prepare_layered_depth_march(const OracleInput& in, DepthLayers layers);
std::unique_ptr<OracleView> prepare_backface(const OracleInput& in);
std::unique_ptr<OracleView> prepare_two_layer(const OracleInput& in);

} // namespace ssao
