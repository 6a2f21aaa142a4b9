#include "reference/oracles/layer_trace.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssao {

std::optional<LayerHit> nearest_hit_behind(const EmbreeScene& es, const Camera& cam, int x, int y,
                                           double min_depth, Facing facing) {
    const glm::dvec3 dir = cam.pixel_center_direction(x, y); // forward component 1: t = depth
    const glm::vec3 origin = es.to_local(cam.eye());
    const Scene& s = es.scene();
    float t_near = static_cast<float>(std::max(min_depth, cam.near()));
    for (int surfaces = 0; surfaces < 256 && t_near < cam.far(); ++surfaces) {
        RTCRayHit rh{};
        rh.ray.org_x = origin.x;
        rh.ray.org_y = origin.y;
        rh.ray.org_z = origin.z;
        rh.ray.dir_x = static_cast<float>(dir.x);
        rh.ray.dir_y = static_cast<float>(dir.y);
        rh.ray.dir_z = static_cast<float>(dir.z);
        rh.ray.tnear = t_near;
        rh.ray.tfar = static_cast<float>(cam.far());
        rh.ray.mask = ~0u;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        rtcIntersect1(es.handle(), &ctx, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
            return std::nullopt;
        }
        const glm::uvec3& tri = s.triangles[es.source_triangle(rh.hit.primID)];
        const glm::dvec3 ng = glm::normalize(glm::cross(s.positions[tri.y] - s.positions[tri.x],
                                                        s.positions[tri.z] - s.positions[tri.x]));
        const bool back = glm::dot(ng, dir) > 0;
        if (back == (facing == Facing::back)) {
            const double u = rh.hit.u;
            const double v = rh.hit.v;
            LayerHit hit;
            hit.position =
                (1 - u - v) * s.positions[tri.x] + u * s.positions[tri.y] + v * s.positions[tri.z];
            hit.depth = cam.view_depth(hit.position);
            hit.geometric_normal = glm::vec3(back ? -ng : ng);
            return hit;
        }
        // Past this surface: the next float, so that a surface is never met twice.
        t_near = std::nextafter(rh.ray.tfar, std::numeric_limits<float>::max());
    }
    return std::nullopt;
}

} // namespace ssao
