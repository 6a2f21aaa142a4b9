#include "reference/ao_reference.h"

#include "reference/ao_render.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <xxhash.h>

#include "common/error.h"
#include "reference/sampler.h"
#include "common/vector_clones.h"
#include "scenes/camera.h"

namespace ssao {

namespace {

struct PixelAO {
    double estimate[4] = {1, 1, 1, 1}; // AO, AO_uniform, obscurance, obscurance_uniform
    double std_error[4] = {0, 0, 0, 0};
};

constexpr int kDefinitions = 4;
constexpr const char* kChannel[kDefinitions] = {"AO", "AO_uniform", "obscurance",
                                                "obscurance_uniform"};

bool primary_hit(const EmbreeScene& es, const Camera& cam, int x, int y, SurfacePoint& out) {
    const glm::dvec3 dir = cam.pixel_center_direction(x, y); // forward component 1: t = depth
    const glm::vec3 origin = es.to_local(cam.eye());
    RTCRayHit rh{};
    rh.ray.org_x = origin.x;
    rh.ray.org_y = origin.y;
    rh.ray.org_z = origin.z;
    rh.ray.dir_x = static_cast<float>(dir.x);
    rh.ray.dir_y = static_cast<float>(dir.y);
    rh.ray.dir_z = static_cast<float>(dir.z);
    rh.ray.tnear = static_cast<float>(cam.near());
    rh.ray.tfar = static_cast<float>(cam.far());
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rtcIntersect1(es.handle(), &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        return false;
    }
    // Recompute the hit from the double-precision vertices.
    const Scene& s = es.scene();
    out.triangle = es.source_triangle(rh.hit.primID);
    const glm::uvec3& tri = s.triangles[out.triangle];
    const double u = rh.hit.u;
    const double v = rh.hit.v;
    out.position =
        (1 - u - v) * s.positions[tri.x] + u * s.positions[tri.y] + v * s.positions[tri.z];
    out.depth = cam.view_depth(out.position);
    glm::dvec3 ng = glm::normalize(glm::cross(s.positions[tri.y] - s.positions[tri.x],
                                              s.positions[tri.z] - s.positions[tri.x]));
    const glm::vec3 ns_sum = static_cast<float>(1 - u - v) * s.normals[tri.x] +
                             static_cast<float>(u) * s.normals[tri.y] +
                             static_cast<float>(v) * s.normals[tri.z];
    // Vertex normals can cancel inside a triangle: fall back to the face's.
    glm::vec3 ns = glm::dot(ns_sum, ns_sum) > 1e-12f ? glm::normalize(ns_sum) : glm::vec3(ng);
    if (glm::dot(ng, dir) > 0) { // seen from behind: face both toward the viewer
        ng = -ng;
        ns = -ns;
    }
    out.geometric_normal = glm::vec3(ng);
    out.to_eye = glm::vec3(-glm::normalize(dir));
    out.shading_normal = ns;
    return true;
}

// Seeds of the nested scramble for one (pixel, batch, definition set).
void scramble_seeds(std::uint64_t seed, std::uint64_t pixel, int batch, int set,
                    std::uint32_t out[2]) {
    const std::uint64_t key[3] = {pixel, static_cast<std::uint64_t>(batch),
                                  static_cast<std::uint64_t>(set)};
    const std::uint64_t h = XXH3_64bits_withSeed(key, sizeof key, seed);
    out[0] = static_cast<std::uint32_t>(h);
    out[1] = static_cast<std::uint32_t>(h >> 32);
}

// The tangent frame of a hemisphere: +z along n.
struct Frame {
    glm::vec3 t, b, n;
};

// One batch's scrambled Sobol points as directions in the scene's frame, in
// loops of their own over separate arrays, so that they vectorize; cloned
// for AVX-512 and AVX2, picked at load time. Every clone makes the same bits
// (the build turns off contraction into FMA): w = (x t + y b) + z n, as glm.
SSAO_VECTOR_CLONES
void batch_directions(bool cosine, int count, const std::uint32_t* __restrict sobol1,
                      const std::uint32_t seed[2], const Frame& f, float* __restrict wx,
                      float* __restrict wy, float* __restrict wz) {
    const std::uint32_t seed0 = seed[0];
    const std::uint32_t seed1 = seed[1];
    const auto directions = [&](auto cosine_tag) {
        for (int k = 0; k < count; ++k) {
            const std::uint32_t a =
                sampling::nested_scramble_reversed(static_cast<std::uint32_t>(k), seed0);
            const std::uint32_t turn = sampling::nested_scramble_reversed(sobol1[k], seed1);
            float x;
            float y;
            float z;
            sampling::hemisphere_direction<decltype(cosine_tag)::value>(a, turn, x, y, z);
            wx[k] = x * f.t.x + y * f.b.x + z * f.n.x;
            wy[k] = x * f.t.y + y * f.b.y + z * f.n.y;
            wz[k] = x * f.t.z + y * f.b.z + z * f.n.z;
        }
    };
    if (cosine) {
        directions(std::true_type{});
    } else {
        directions(std::false_type{});
    }
}

class HemisphereTracer {
  public:
    HemisphereTracer(const EmbreeScene& es, const ReferenceSettings& s, RayBlocker& blocker)
        : es_(es), settings_(s), blocker_(blocker), variants_(blocker.variants()),
          ao_radius_(static_cast<float>(s.ao_radius_world)),
          offset_floor_(static_cast<float>(1e-3 * es.max_extent())), sets_(s.cosine_only ? 1 : 2),
          rays_(s.obscurance ? 0 : sets_ * s.rays), hits_(s.obscurance ? sets_ * s.rays : 0),
          sobol1_reversed_(s.rays), dir_x_(s.rays), dir_y_(s.rays), dir_z_(s.rays),
          first_hit_(static_cast<std::size_t>(sets_) * static_cast<std::size_t>(s.rays) *
                     static_cast<std::size_t>(variants_)),
          below_(static_cast<std::size_t>(sets_) * static_cast<std::size_t>(s.rays), 0),
          batch_means_(static_cast<std::size_t>(s.batches) * kDefinitions) {
        // Dimension 0 reversed is the index itself.
        for (int i = 0; i < s.rays; ++i) {
            sobol1_reversed_[i] =
                sampling::reverse_bits(sampling::sobol_dim1(static_cast<std::uint32_t>(i)));
        }
        init_fixed_fields(rays_);
        init_fixed_fields(hits_);
    }

    // Traces one pixel's rays; accumulate(v) then gives variant v's AO.
    void trace(const SurfacePoint& sp, std::uint64_t pixel) {
        generate(sp, pixel);
        if (settings_.obscurance) {
            blocker_.closest(hits_.data(), hits_.size(), first_hit_.data());
        } else {
            blocker_.occluded(rays_.data(), rays_.size(), first_hit_.data());
        }
        if (settings_.shading_normal) {
            for (std::size_t r = 0; r < below_.size(); ++r) {
                for (int v = 0; below_[r] && v < variants_; ++v) {
                    first_hit_[r * static_cast<std::size_t>(variants_) +
                               static_cast<std::size_t>(v)] = 0.0f;
                }
            }
        }
    }

  private:
    // The offset covers the float rounding of the local coordinates (the
    // geometry is centred on the scene, so this holds far from the origin),
    // with a floor at a small fraction of the scene's size.
    float ray_offset(const glm::vec3& local) const {
        const float extent =
            std::max({std::abs(local.x), std::abs(local.y), std::abs(local.z), offset_floor_});
        return 32.0f * std::numeric_limits<float>::epsilon() * extent;
    }

    void generate(const SurfacePoint& sp, std::uint64_t pixel) {
        const glm::vec3 ng = sp.geometric_normal;
        // The hemisphere: the geometric normal's (default) or the shading
        // normal's (--normal shading, as Cycles' AO pass).
        const glm::vec3 n = settings_.shading_normal ? sp.shading_normal : ng;
        glm::vec3 t;
        glm::vec3 b;
        sampling::orthonormal_basis(n, t, b);
        const glm::vec3 local = es_.to_local(sp.position);
        // Offset along the geometric normal against self-intersection, and
        // toward the eye, which moves a point on a crease off the other
        // surface through it (that surface would otherwise block every ray
        // at t = 0); the segment toward the eye is free, since the eye sees
        // the point.
        const float offset = ray_offset(local);
        const glm::vec3 origin = local + offset * (ng + sp.to_eye);
        const Frame frame{t, b, n};
        std::size_t i = 0;
        for (int set = 0; set < sets_; ++set) { // 0: cosine-distributed, 1: uniform
            for (int batch = 0; batch < settings_.batches; ++batch) {
                std::uint32_t seed[2];
                scramble_seeds(settings_.seed, pixel, batch, set, seed);
                const int count = batch_size(batch);
                batch_directions(set == 0, count, sobol1_reversed_.data(), seed, frame,
                                 dir_x_.data(), dir_y_.data(), dir_z_.data());
                if (settings_.obscurance) {
                    place_rays(hits_.data() + i, count, origin);
                } else {
                    place_rays(rays_.data() + i, count, origin);
                }
                if (settings_.shading_normal) {
                    mark_below(i, count, ng);
                }
                i += static_cast<std::size_t>(count);
            }
        }
        if (settings_.obscurance) {
            for (RTCRayHit& h : hits_) {
                h.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            }
        }
    }

    static RTCRay& ray_of(RTCRay& r) { return r; }
    static RTCRay& ray_of(RTCRayHit& h) { return h.ray; }

    // The fields of a ray that Embree and the blockers leave as they are,
    // set once: each pixel then writes only the origin, direction and bound.
    template <typename Stream> static void init_fixed_fields(std::vector<Stream>& stream) {
        for (Stream& element : stream) {
            RTCRay& r = ray_of(element);
            r.tnear = 0.0f;
            r.time = 0.0f;
            r.mask = ~0u;
            r.id = 0;
            r.flags = 0;
        }
    }

    // One batch's directions (dir_x_, ...) into rays [0, count) of `stream`.
    template <typename Stream>
    void place_rays(Stream* __restrict stream, int count, const glm::vec3& origin) const {
        const float* __restrict dx = dir_x_.data();
        const float* __restrict dy = dir_y_.data();
        const float* __restrict dz = dir_z_.data();
        for (int k = 0; k < count; ++k) {
            RTCRay& r = ray_of(stream[k]);
            r.org_x = origin.x;
            r.org_y = origin.y;
            r.org_z = origin.z;
            r.dir_x = dx[k];
            r.dir_y = dy[k];
            r.dir_z = dz[k];
            r.tfar = ao_radius_;
        }
    }

    // A ray of the shading normal's hemisphere that goes below the geometric
    // surface enters the surface it leaves: it counts as blocked at t = 0
    // (after the blocker, in trace()).
    void mark_below(std::size_t first, int count, const glm::vec3& ng) {
        for (int k = 0; k < count; ++k) {
            const glm::vec3 w(dir_x_[k], dir_y_[k], dir_z_[k]);
            below_[first + static_cast<std::size_t>(k)] = glm::dot(w, ng) < 0.0f;
        }
    }

    int batch_size(int batch) const {
        const int base = settings_.rays / settings_.batches;
        return base + (batch < settings_.rays % settings_.batches ? 1 : 0);
    }

    float first_hit(std::size_t ray, int variant) const {
        return first_hit_[ray * static_cast<std::size_t>(variants_) +
                          static_cast<std::size_t>(variant)];
    }

    // Mean visibility and mean 1 - W(t), W = 1 - t^2/R^2, over rays
    // [first, first + count) of a closest-hit stream.
    void obscurance_means(std::size_t first, int count, int variant, double& visible,
                          double& unobscured) const {
        double visible_sum = 0;
        double unobscured_sum = 0;
        for (std::size_t i = first; i < first + static_cast<std::size_t>(count); ++i) {
            const float t = first_hit(i, variant);
            if (std::isinf(t)) {
                visible_sum += 1.0;
                unobscured_sum += 1.0;
            } else {
                const double tr = t / settings_.ao_radius_world;
                unobscured_sum += tr * tr;
            }
        }
        visible = visible_sum / count;
        unobscured = unobscured_sum / count;
    }

  public:
    // Per batch and definition, the batch means of variant v; then their
    // combination.
    PixelAO accumulate(int variant) {
        std::size_t i = 0;
        for (int set = 0; set < sets_; ++set) {
            for (int batch = 0; batch < settings_.batches; ++batch) {
                const int count = batch_size(batch);
                double* mean = &batch_means_[static_cast<std::size_t>(batch) * kDefinitions];
                if (settings_.obscurance) {
                    obscurance_means(i, count, variant, mean[set], mean[2 + set]);
                } else {
                    int visible = 0;
                    for (int k = 0; k < count; ++k) {
                        visible += std::isinf(first_hit(i + static_cast<std::size_t>(k), variant));
                    }
                    mean[set] = mean[2 + set] = static_cast<double>(visible) / count;
                }
                i += static_cast<std::size_t>(count);
            }
        }
        PixelAO out;
        for (int def = 0; def < kDefinitions; ++def) {
            if (def % 2 < sets_) { // the uniform definitions (1, 3) need set 1
                combine_batches(def, out.estimate[def], out.std_error[def]);
            }
        }
        return out;
    }

  private:
    // Estimate = ray-weighted mean of the batch means; standard error from
    // their spread (random-group method: B / (B - 1) sum w_b^2 (m_b - m)^2).
    void combine_batches(int def, double& estimate, double& std_error) const {
        const std::vector<double>& mean = batch_means_;
        const int batches = settings_.batches;
        const double total = settings_.rays;
        estimate = 0;
        for (int b = 0; b < batches; ++b) {
            estimate +=
                batch_size(b) / total * mean[static_cast<std::size_t>(b) * kDefinitions + def];
        }
        double var = 0;
        for (int b = 0; b < batches; ++b) {
            const double w = batch_size(b) / total;
            const double d = mean[static_cast<std::size_t>(b) * kDefinitions + def] - estimate;
            var += w * w * d * d;
        }
        std_error = std::sqrt(var * batches / (batches - 1));
    }

    const EmbreeScene& es_;
    const ReferenceSettings& settings_;
    RayBlocker& blocker_;
    int variants_;
    float ao_radius_;
    float offset_floor_;
    int sets_; // ray sets: the cosine-distributed one, and the uniform one unless cosine_only
    std::vector<RTCRay> rays_;
    std::vector<RTCRayHit> hits_;
    std::vector<std::uint32_t> sobol1_reversed_; // Sobol dimension 1, bit-reversed
    std::vector<float> dir_x_, dir_y_, dir_z_;   // one batch, the scene's frame
    std::vector<float> first_hit_;               // ray * variants + variant
    std::vector<std::uint8_t> below_;            // per ray: below the geometric surface
    std::vector<double> batch_means_;            // batch * kDefinitions + definition
};

struct OutputChannels {
    OutputChannels(ImageChannels& img, const ReferenceSettings& s) {
        for (int d = 0; d < (s.obscurance ? 4 : 2); d += s.cosine_only ? 2 : 1) {
            defs.push_back(d);
            estimate[d] = img.add_channel(kChannel[d], 1.0f).data();
            std_error[d] = img.add_channel(std::string(kChannel[d]) + "_se", 0.0f).data();
        }
        depth = img.add_channel("depth").data();
        mask = img.add_channel("mask").data();
        const char* axes[3] = {"X", "Y", "Z"};
        for (int a = 0; a < 3; ++a) {
            ng[a] = img.add_channel(std::string("Ng.") + axes[a]).data();
            ns[a] = img.add_channel(std::string("Ns.") + axes[a]).data();
            p[a] = img.add_channel(std::string("P.") + axes[a]).data();
        }
    }
    void store(std::size_t i, const SurfacePoint& sp, const PixelAO& ao) {
        for (int d : defs) {
            estimate[d][i] = static_cast<float>(ao.estimate[d]);
            std_error[d][i] = static_cast<float>(ao.std_error[d]);
        }
        depth[i] = static_cast<float>(sp.depth);
        mask[i] = 1.0f;
        for (int a = 0; a < 3; ++a) {
            ng[a][i] = sp.geometric_normal[a];
            ns[a][i] = sp.shading_normal[a];
            p[a][i] = static_cast<float>(sp.position[a]);
        }
    }
    std::vector<int> defs; // the definitions traced (kChannel's indices)
    float* estimate[4] = {};
    float* std_error[4] = {};
    float* depth;
    float* mask;
    float* ng[3];
    float* ns[3];
    float* p[3];
};

} // namespace

EmbreeBlocker::EmbreeBlocker(const EmbreeScene& es) : es_(es) {
    rtcInitIntersectContext(&ctx_);
    ctx_.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
}

void EmbreeBlocker::occluded(RTCRay* rays, std::size_t count, float* first_hit) {
    rtcOccluded1M(es_.handle(), &ctx_, rays, static_cast<unsigned>(count), sizeof(RTCRay));
    for (std::size_t i = 0; i < count; ++i) { // occluded rays come back with tfar = -inf
        first_hit[i] = rays[i].tfar >= 0.0f ? std::numeric_limits<float>::infinity() : 0.0f;
    }
}

void EmbreeBlocker::closest(RTCRayHit* hits, std::size_t count, float* first_hit) {
    rtcIntersect1M(es_.handle(), &ctx_, hits, static_cast<unsigned>(count), sizeof(RTCRayHit));
    for (std::size_t i = 0; i < count; ++i) {
        first_hit[i] = hits[i].hit.geomID == RTC_INVALID_GEOMETRY_ID
                           ? std::numeric_limits<float>::infinity()
                           : hits[i].ray.tfar;
    }
}

PrimaryHits trace_primary_hits(const EmbreeScene& es, const Camera& cam) {
    PrimaryHits hits;
    hits.width = cam.width();
    hits.height = cam.height();
    hits.points.resize(static_cast<std::size_t>(hits.width) * hits.height);
    hits.covered.resize(hits.points.size(), 0);
    tbb::parallel_for(
        tbb::blocked_range<int>(0, hits.height), [&](const tbb::blocked_range<int>& rows) {
            for (int y = rows.begin(); y != rows.end(); ++y) {
                for (int x = 0; x < hits.width; ++x) {
                    const std::size_t i = static_cast<std::size_t>(y) * hits.width + x;
                    hits.covered[i] = primary_hit(es, cam, x, y, hits.points[i]);
                }
            }
        });
    return hits;
}

std::vector<ImageChannels> render_ao(const EmbreeScene& es, const Camera& cam,
                                     const PrimaryHits& hits, const ReferenceSettings& settings,
                                     int variants, const BlockerFactory& make_blocker,
                                     ReferenceStats& stats,
                                     const std::function<void(double)>& progress) {
    validate(settings);
    std::vector<ImageChannels> images(static_cast<std::size_t>(variants),
                                      ImageChannels(cam.width(), cam.height()));
    std::vector<OutputChannels> out;
    for (ImageChannels& image : images) {
        out.emplace_back(image, settings);
    }
    std::atomic<int> rows_done{0};
    std::atomic<std::uint64_t> ao_rays{0};
    const auto start = std::chrono::steady_clock::now();
    tbb::parallel_for(
        tbb::blocked_range<int>(0, cam.height()), [&](const tbb::blocked_range<int>& rows) {
            const std::unique_ptr<RayBlocker> blocker = make_blocker();
            HemisphereTracer tracer(es, settings, *blocker);
            std::uint64_t traced = 0;
            for (int y = rows.begin(); y != rows.end(); ++y) {
                for (int x = 0; x < cam.width(); ++x) {
                    const std::size_t i = static_cast<std::size_t>(y) * cam.width() + x;
                    if (!hits.covered[i]) {
                        continue;
                    }
                    tracer.trace(hits.points[i], i);
                    for (int v = 0; v < variants; ++v) {
                        out[static_cast<std::size_t>(v)].store(i, hits.points[i],
                                                               tracer.accumulate(v));
                    }
                    traced += (settings.cosine_only ? 1u : 2u) *
                              static_cast<std::uint64_t>(settings.rays);
                }
                const int done = ++rows_done;
                if (progress) {
                    progress(static_cast<double>(done) / cam.height());
                }
            }
            ao_rays += traced;
        });
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats.ao_rays = ao_rays;
    return images;
}

ImageChannels render_reference(const EmbreeScene& es, const View& view,
                               const ReferenceSettings& settings, ReferenceStats& stats,
                               const std::function<void(double)>& progress) {
    validate(settings);
    const Camera cam(view, settings.width, settings.height);
    const auto start = std::chrono::steady_clock::now();
    const PrimaryHits hits = trace_primary_hits(es, cam);
    const double primary_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::vector<ImageChannels> images = render_ao(
        es, cam, hits, settings, 1, [&] { return std::make_unique<EmbreeBlocker>(es); }, stats,
        progress);
    stats.primary_seconds = primary_seconds;
    stats.seconds += primary_seconds;
    return std::move(images.front());
}

} // namespace ssao
