// heightfield and thick: the view's own depth buffer (the reference's primary
// hits, which are the renderer's G-buffer) as the only geometry. Each texel
// is a piece of its primary hit's tangent plane (geometric normal), so that
// a plane is exact and a curved surface first-order; a point is behind a
// texel when it projects into it and lies beyond that plane along its view
// ray.
//  - heightfield: everything behind the first surface is solid, the model of
//    the horizon-based methods: a ray is blocked where it first passes
//    behind a texel.
//  - thick: each texel is a slab of thickness T R along the view ray's depth,
//    the model of the thickness-aware methods: a ray is blocked where it
//    first lies behind a texel by less than T R. One march serves every T.
//  - backface and two-layer (backface.cpp, two_layer.cpp) add what a
//    rasterizer's extra depth layers hold (DepthLayers): a texel's own
//    thickness, down to the nearest back face behind it, where it has one;
//    and a second layer behind the first, another plane with its own slab,
//    tested where a ray lies behind the first plane.
// Each ray is marched exactly through every texel its projection crosses (a
// 2-D DDA whose crossings are mapped back to the ray's parameter); within a
// texel, "behind" is a linear condition in the ray's parameter and "within
// the slab" a quadratic one, both solved in closed form. Nothing blocks
// outside the image, nearer than the near plane, or over the background:
// these are among what the depth buffer loses.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "reference/oracles/oracle.h"

namespace ssao {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A texel's plane n . x = c in camera coordinates, n toward the eye (so
// c < 0 for a texel the eye sees from the front).
struct TexelPlane {
    glm::dvec3 n{0.0};
    double c = 0;
    bool covered = false;
};

// The smallest root of a t^2 + b t + c0 in (lo, hi], or +inf.
double first_root_in(double a, double b, double c0, double lo, double hi) {
    double roots[2] = {kInf, kInf};
    if (std::abs(a) < 1e-300) {
        if (b != 0) {
            roots[0] = -c0 / b;
        }
    } else {
        const double disc = b * b - 4 * a * c0;
        if (disc < 0) {
            return kInf;
        }
        const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
        roots[0] = q / a;
        roots[1] = q != 0 ? c0 / q : kInf;
    }
    double best = kInf;
    for (double r : roots) {
        if (r > lo && r <= hi) {
            best = std::min(best, r);
        }
    }
    return best;
}

class DepthMarchView;

class DepthMarchBlocker : public RayBlocker {
  public:
    explicit DepthMarchBlocker(const DepthMarchView& view) : view_(view) {}
    int variants() const override;
    void occluded(RTCRay* rays, std::size_t count, float* first_hit) override;
    void closest(RTCRayHit* hits, std::size_t count, float* first_hit) override;

  private:
    void march(const RTCRay& ray, float* first_hit) const;
    const DepthMarchView& view_;
};

// Where a ray lies behind one texel's plane within [lo, hi]: [a, b], and
// whether it enters behind the plane inside (depth 0 behind it at a).
struct BehindPlane {
    bool empty = true;
    double a = 0, b = 0;
    double h0 = 0, h1 = 0; // h(t) = h0 + h1 t = n.q(t) - c
    bool crosses = false;
    bool edge_on = false;
};

BehindPlane behind_plane(const TexelPlane& p, const glm::dvec3& q0, const glm::dvec3& w, double lo,
                         double hi) {
    BehindPlane out;
    out.h0 = glm::dot(p.n, q0) - p.c;
    out.h1 = glm::dot(p.n, w);
    if (out.h0 + out.h1 * lo >= 0 && out.h0 + out.h1 * hi >= 0) {
        return out; // in front of this texel throughout
    }
    out.a = lo;
    out.b = hi;
    if (out.h1 < 0) {
        out.a = std::max(out.a, -out.h0 / out.h1);
    } else if (out.h1 > 0) {
        out.b = std::min(out.b, -out.h0 / out.h1);
    }
    out.empty = out.a > out.b;
    out.crosses = out.a > lo;
    out.edge_on = p.c > -1e-12 * (1.0 + std::abs(q0.z));
    return out;
}

// The first t of [a, b] behind the plane by less than tr in depth (+inf:
// none; tr = +inf: anywhere behind). With m(t) = n.q(t) < 0 there, the depth
// behind the plane along the view ray is d(t) h(t) / m(t), below tr where
// g(t) = d(t) h(t) - tr m(t) > 0.
double slab_entry(const BehindPlane& s, const TexelPlane& p, double tr, const glm::dvec3& q0,
                  const glm::dvec3& w) {
    if (std::isinf(tr) || s.crosses) {
        return s.a;
    }
    if (s.edge_on) { // a texel seen edge-on has no slab to speak of
        return kInf;
    }
    const double d0 = q0.z;
    const double d1 = w.z;
    const double m0 = s.h0 + p.c;
    const double ga = (d0 + d1 * s.a) * (s.h0 + s.h1 * s.a) - tr * (m0 + s.h1 * s.a);
    return ga > 0 ? s.a
                  : first_root_in(d1 * s.h1, d0 * s.h1 + d1 * s.h0 - tr * s.h1, d0 * s.h0 - tr * m0,
                                  s.a, s.b);
}

class DepthMarchView : public OracleView {
  public:
    DepthMarchView(const OracleInput& in, DepthLayers layers)
        : cam_(in.camera), width_(in.hits.width), height_(in.hits.height),
          blocks_x_((width_ + kBlock - 1) / kBlock), blocks_y_((height_ + kBlock - 1) / kBlock),
          frame_(in.camera.to_camera(in.scene.frame_origin())),
          radius_(in.settings.ao_radius_world),
          front_thickness_(std::move(layers.front_thickness)) {
        for (double t : in.thickness) {
            slab_.push_back(t * radius_);
        }
        if (slab_.empty()) {
            slab_.push_back(kInf); // heightfield: every depth behind a texel is solid
        }
        planes_.resize(in.hits.points.size());
        for (std::size_t i = 0; i < planes_.size(); ++i) {
            if (in.hits.covered[i]) {
                const SurfacePoint& sp = in.hits.points[i];
                planes_[i] = plane_of(sp.position, sp.geometric_normal);
            }
        }
        if (!layers.second.empty()) {
            second_.resize(planes_.size());
            for (std::size_t i = 0; i < second_.size(); ++i) {
                if (layers.second[i]) {
                    second_[i] =
                        plane_of(layers.second[i]->position, layers.second[i]->geometric_normal);
                }
            }
        }
        find_block_nearest(in.hits);
    }
    int variants() const override { return static_cast<int>(slab_.size()); }
    std::unique_ptr<RayBlocker> blocker() const override {
        return std::make_unique<DepthMarchBlocker>(*this);
    }

    // The first blocking distance of one ray for every variant (+inf: none).
    void march(const glm::dvec3& origin_local, const glm::dvec3& dir_local, double t_far,
               double* first) const;

  private:
    TexelPlane plane_of(const glm::dvec3& position, const glm::vec3& normal) const {
        TexelPlane p;
        p.n = cam_.rotate_to_camera(glm::dvec3(normal));
        p.c = glm::dot(p.n, cam_.to_camera(position));
        p.covered = true;
        return p;
    }
    bool texel(double t0, double t1, std::size_t i, const glm::dvec3& q0, const glm::dvec3& w,
               double* first) const;

    void find_block_nearest(const PrimaryHits& hits);

    static constexpr int kBlock = 8; // pixels a side of the blocks the march may skip
    const Camera& cam_;
    int width_;
    int height_;
    int blocks_x_;
    int blocks_y_;
    std::vector<double> block_nearest_; // per block, the nearest depth of its texels' planes
    glm::dvec3 frame_;                  // the rays' frame origin in camera coordinates
    double radius_;
    std::vector<double> slab_; // per variant, T R (+inf for the heightfield)
    std::vector<TexelPlane> planes_;
    std::vector<double> front_thickness_; // per texel, or empty (DepthLayers)
    std::vector<TexelPlane> second_;      // per texel, or empty
};

// The nearest depth of each texel's plane over its footprint: at a corner
// (depth along a line across a plane is monotonic), or the hit itself where
// a corner's ray misses the plane; a small margin covers rounding.
void DepthMarchView::find_block_nearest(const PrimaryHits& hits) {
    block_nearest_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y_, kInf);
    for (int y = 0; y < height_; ++y) {
        for (int x = 0; x < width_; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
            const TexelPlane& p = planes_[i];
            if (!p.covered) {
                continue;
            }
            double nearest = hits.points[i].depth;
            for (int corner = 0; corner < 4; ++corner) {
                const glm::dvec3 u = cam_.rotate_to_camera(
                    cam_.pixel_direction(x + (corner & 1), y + (corner >> 1)));
                const double nu = glm::dot(p.n, u);
                if (nu < 0) {
                    nearest = std::min(nearest, p.c / nu * u.z);
                }
            }
            double& b =
                block_nearest_[static_cast<std::size_t>(y / kBlock) * blocks_x_ + x / kBlock];
            b = std::min(b, nearest * (1 - 1e-9));
        }
    }
}

// Within texel i over the ray's [t0, t1]: each variant not yet blocked gets
// its first blocking t there, behind the texel's plane within its slab (its
// own thickness where DepthLayers gives one, else the variant's T R), or
// behind its second layer's plane within T R. Returns whether every variant
// is blocked.
bool DepthMarchView::texel(double t0, double t1, std::size_t i, const glm::dvec3& q0,
                           const glm::dvec3& w, double* first) const {
    const TexelPlane& p = planes_[i];
    const BehindPlane front = behind_plane(p, q0, w, t0, t1);
    if (front.empty) {
        return false;
    }
    const double own = front_thickness_.empty() ? std::nan("") : front_thickness_[i];
    const TexelPlane* second = second_.empty() || !second_[i].covered ? nullptr : &second_[i];
    const BehindPlane deeper =
        second ? behind_plane(*second, q0, w, front.a, front.b) : BehindPlane{};
    bool all = true;
    for (std::size_t v = 0; v < slab_.size(); ++v) {
        if (first[v] < kInf) {
            continue; // blocked in an earlier texel: the march goes in increasing t
        }
        double hit = slab_entry(front, p, std::isnan(own) ? slab_[v] : own, q0, w);
        if (!deeper.empty && hit > deeper.a) {
            hit = std::min(hit, slab_entry(deeper, *second, slab_[v], q0, w));
        }
        first[v] = std::min(first[v], hit);
        all = all && first[v] < kInf;
    }
    return all;
}

// The cells of a grid (cell size `cell` pixels) that the screen segment
// a0 + s delta, s in [s_begin, s_end], crosses, in order (Amanatides and
// Woo), each with its [s_enter, s_exit]; `visit` returns true to stop.
template <class Visit>
bool walk_cells(glm::dvec2 a0, glm::dvec2 delta, double cell, double s_begin, double s_end,
                Visit&& visit) {
    const glm::dvec2 g0 = a0 / cell;
    const glm::dvec2 gd = delta / cell;
    // The cell just after s_begin (s_begin may lie on a boundary).
    const double s_in = s_begin + 1e-9 * (s_end - s_begin);
    int ix = static_cast<int>(std::floor(g0.x + s_in * gd.x));
    int iy = static_cast<int>(std::floor(g0.y + s_in * gd.y));
    const int step_x = gd.x > 0 ? 1 : -1;
    const int step_y = gd.y > 0 ? 1 : -1;
    const double inv_x = gd.x != 0 ? 1.0 / std::abs(gd.x) : kInf;
    const double inv_y = gd.y != 0 ? 1.0 / std::abs(gd.y) : kInf;
    double next_x = gd.x != 0 ? std::abs(ix + (gd.x > 0) - g0.x) * inv_x : kInf;
    double next_y = gd.y != 0 ? std::abs(iy + (gd.y > 0) - g0.y) * inv_y : kInf;
    double s_enter = s_begin;
    while (true) {
        const double s_exit = std::min({next_x, next_y, s_end});
        if (visit(ix, iy, s_enter, s_exit)) {
            return true;
        }
        if (s_exit >= s_end) {
            return false;
        }
        if (next_x < next_y) {
            ix += step_x;
            next_x += inv_x;
        } else {
            iy += step_y;
            next_y += inv_y;
        }
        s_enter = s_exit;
    }
}

void DepthMarchView::march(const glm::dvec3& origin_local, const glm::dvec3& dir_local,
                           double t_far, double* first) const {
    std::fill(first, first + slab_.size(), kInf);
    const glm::dvec3 q0 = frame_ + cam_.rotate_to_camera(origin_local);
    const glm::dvec3 w = cam_.rotate_to_camera(dir_local);
    double t_max = t_far;
    if (w.z < 0) { // nothing is known nearer than the near plane
        t_max = std::min(t_max, (cam_.near() - q0.z) / w.z);
    }
    if (!(t_max > 0) || q0.z <= 0) {
        return;
    }
    const double z1 = q0.z + t_max * w.z;
    const glm::dvec2 a0 = cam_.image_point(q0);
    const glm::dvec2 delta = cam_.image_point(q0 + t_max * w) - a0;
    // Image parameter s (linear on the screen) to ray parameter t (projective).
    const auto ray_t = [&](double s) {
        return s >= 1.0 ? t_max : t_max * s * q0.z / ((1 - s) * z1 + s * q0.z);
    };
    const auto fine = [&](int ix, int iy, double s0, double s1) {
        if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) {
            return true; // left the image: nothing occludes beyond
        }
        const TexelPlane& p = planes_[static_cast<std::size_t>(iy) * width_ + ix];
        if (!p.covered) {
            return false;
        }
        // h(t(s)) times the positive denominator of t(s) is linear in s: the
        // common case, in front of the texel at both ends, needs no division.
        const double h0 = glm::dot(p.n, q0) - p.c;
        const double slope = h0 * (q0.z - z1) + glm::dot(p.n, w) * t_max * q0.z;
        if (h0 * z1 + s0 * slope >= 0 && h0 * z1 + s1 * slope >= 0) {
            return false;
        }
        return texel(ray_t(s0), ray_t(s1), static_cast<std::size_t>(iy) * width_ + ix, q0, w,
                     first);
    };
    // Blocks the segment passes wholly in front of (nearer than any of
    // their texels' planes over their footprints) are skipped: nothing
    // blocks there under any model.
    walk_cells(a0, delta, kBlock, 0.0, 1.0, [&](int bx, int by, double s0, double s1) {
        if (bx < 0 || by < 0 || bx >= blocks_x_ || by >= blocks_y_) {
            return true;
        }
        const double deepest = std::max(q0.z + ray_t(s0) * w.z, q0.z + ray_t(s1) * w.z);
        if (deepest < block_nearest_[static_cast<std::size_t>(by) * blocks_x_ + bx]) {
            return false;
        }
        return walk_cells(a0, delta, 1.0, s0, s1, fine);
    });
}

int DepthMarchBlocker::variants() const {
    return view_.variants();
}

void DepthMarchBlocker::march(const RTCRay& ray, float* first_hit) const {
    double first[kMaxOracleVariants + 1]; // + 1: the heightfield beside them (render_depth_marches)
    const int n = view_.variants();
    view_.march(glm::dvec3(ray.org_x, ray.org_y, ray.org_z),
                glm::dvec3(ray.dir_x, ray.dir_y, ray.dir_z), ray.tfar, first);
    for (int v = 0; v < n; ++v) {
        first_hit[v] = static_cast<float>(first[v]);
    }
}

void DepthMarchBlocker::occluded(RTCRay* rays, std::size_t count, float* first_hit) {
    const auto n = static_cast<std::size_t>(view_.variants());
    for (std::size_t i = 0; i < count; ++i) {
        march(rays[i], first_hit + i * n);
    }
}

void DepthMarchBlocker::closest(RTCRayHit* hits, std::size_t count, float* first_hit) {
    const auto n = static_cast<std::size_t>(view_.variants());
    for (std::size_t i = 0; i < count; ++i) {
        march(hits[i].ray, first_hit + i * n);
    }
}

} // namespace

std::unique_ptr<OracleView> prepare_depth_march(const OracleInput& in) {
    return std::make_unique<DepthMarchView>(in, DepthLayers{});
}

std::unique_ptr<OracleView> prepare_layered_depth_march(const OracleInput& in, DepthLayers layers) {
    return std::make_unique<DepthMarchView>(in, std::move(layers));
}

} // namespace ssao
