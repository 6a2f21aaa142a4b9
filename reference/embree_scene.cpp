#include "reference/embree_scene.h"

#include <stdexcept>
#include <string>

namespace ssao {

namespace {

// Embree calls this from C code, where no exception may pass: keep the
// message and let the constructor throw once the call has returned.
void remember_error(void* user, RTCError, const char* message) {
    auto* last = static_cast<std::string*>(user);
    if (last->empty()) {
        *last = message ? message : "unknown error";
    }
}

// Rejects hits where the material's alpha mask is transparent, for closest
// hits and occlusion alike, so masked geometry cuts the same holes as in the
// rasterizer.
void alpha_mask_filter(const RTCFilterFunctionNArguments* args) {
    const auto* es = static_cast<const EmbreeScene*>(args->geometryUserPtr);
    const Scene* scene = &es->scene();
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) {
            continue;
        }
        const std::uint32_t prim = es->source_triangle(RTCHitN_primID(args->hit, args->N, i));
        const Material& mat = scene->materials[scene->triangle_materials[prim]];
        if (!mat.alpha_mask) {
            continue;
        }
        const float u = RTCHitN_u(args->hit, args->N, i);
        const float v = RTCHitN_v(args->hit, args->N, i);
        const glm::uvec3& tri = scene->triangles[prim];
        const glm::vec2 uv =
            (1.0f - u - v) * scene->uvs[tri.x] + u * scene->uvs[tri.y] + v * scene->uvs[tri.z];
        if (!mat.alpha_mask->opaque_at(uv)) {
            args->valid[i] = 0;
        }
    }
}

} // namespace

EmbreeScene::EmbreeScene(const Scene& scene, int threads)
    : source_(scene), frame_origin_(scene.bounds().center()),
      max_extent_(scene.bounds().max_extent()) {
    build(threads, nullptr);
}

EmbreeScene::EmbreeScene(const Scene& scene, int threads, const std::vector<bool>& keep,
                         const EmbreeScene& frame)
    : source_(scene), frame_origin_(frame.frame_origin()), max_extent_(frame.max_extent()) {
    build(threads, &keep);
}

void EmbreeScene::build(int threads, const std::vector<bool>* keep) {
    const Scene& scene = source_;
    for (std::uint32_t t = 0; t < scene.triangles.size(); ++t) {
        if (!keep || (*keep)[t]) {
            source_triangle_.push_back(t);
        }
    }
    const std::string config = threads > 0 ? "threads=" + std::to_string(threads) : "";
    device_ = rtcNewDevice(config.c_str());
    if (!device_) {
        throw std::runtime_error("cannot create an Embree device (error " +
                                 std::to_string(rtcGetDeviceError(nullptr)) + ")");
    }
    rtcSetDeviceErrorFunction(device_, remember_error, &last_error_);
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);

    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), scene.positions.size()));
    for (std::size_t i = 0; i < scene.positions.size(); ++i) {
        const glm::vec3 p = to_local(scene.positions[i]);
        vertices[3 * i] = p.x;
        vertices[3 * i + 1] = p.y;
        vertices[3 * i + 2] = p.z;
    }
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), source_triangle_.size()));
    for (std::size_t t = 0; t < source_triangle_.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            indices[3 * t + k] = scene.triangles[source_triangle_[t]][k];
        }
    }
    if (scene.has_alpha_masks()) {
        rtcSetGeometryUserData(geom, this);
        rtcSetGeometryIntersectFilterFunction(geom, alpha_mask_filter);
        rtcSetGeometryOccludedFilterFunction(geom, alpha_mask_filter);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene_);
    if (!last_error_.empty()) {
        const std::string message = "Embree: " + last_error_;
        release();
        throw std::runtime_error(message);
    }
}

void EmbreeScene::release() {
    if (scene_) {
        rtcReleaseScene(scene_);
        scene_ = nullptr;
    }
    if (device_) {
        rtcReleaseDevice(device_);
        device_ = nullptr;
    }
}

EmbreeScene::~EmbreeScene() {
    release();
}

} // namespace ssao
