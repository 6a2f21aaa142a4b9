#include "scenes/camera.h"

#include <cmath>

#include "common/error.h"

namespace ssao {

namespace {

void require(bool ok, const View& view, const char* what) {
    if (!ok) {
        throw InputError("view '" + view.name + "': " + what);
    }
}

} // namespace

Camera::Camera(const View& view, int width, int height)
    : width_(width), height_(height), eye_(view.eye), near_(view.near), far_(view.far) {
    require(width > 0 && height > 0, view, "resolution must be positive");
    require(std::isfinite(view.fov_y_deg) && view.fov_y_deg > 0 && view.fov_y_deg < 180, view,
            "fov_y_deg must lie in (0, 180)");
    require(std::isfinite(near_) && std::isfinite(far_) && near_ > 0 && far_ > near_, view,
            "near and far must satisfy 0 < near < far");
    const glm::dvec3 to_target = view.target - view.eye;
    require(glm::length(to_target) > 0, view, "eye and target coincide");
    forward_ = glm::normalize(to_target);
    const glm::dvec3 side = glm::cross(forward_, view.up);
    require(glm::length(side) > 1e-9 * glm::length(view.up), view,
            "up is zero or parallel to the viewing direction");
    right_ = glm::normalize(side);
    up_ = glm::cross(right_, forward_);
    tan_half_fov_y_ = std::tan(0.5 * view.fov_y_deg * M_PI / 180.0);
    aspect_ = static_cast<double>(width) / static_cast<double>(height);
}

glm::dvec3 Camera::pixel_direction(double px, double py) const {
    const double x_ndc = 2.0 * px / width_ - 1.0;
    const double y_ndc = 1.0 - 2.0 * py / height_;
    return forward_ + (x_ndc * tan_half_fov_y_ * aspect_) * right_ +
           (y_ndc * tan_half_fov_y_) * up_;
}

double Camera::view_depth(const glm::dvec3& world) const {
    return glm::dot(world - eye_, forward_);
}

glm::dmat4 Camera::view_rotation() const {
    // Rows are the camera axes; view space looks down -z, as in OpenGL.
    glm::dmat4 m(1.0);
    for (int i = 0; i < 3; ++i) {
        m[i][0] = right_[i];
        m[i][1] = up_[i];
        m[i][2] = -forward_[i];
    }
    return m;
}

glm::dmat4 Camera::projection_reversed_z() const {
    const double f = 1.0 / tan_half_fov_y_;
    glm::dmat4 p(0.0);
    p[0][0] = f / aspect_;
    p[1][1] = f;
    // z_clip = (near * far / (far - near)) + z_view * near / (far - near),
    // w_clip = -z_view, so depth = near/(far-near) * (far/d - 1): 1 at near.
    p[2][2] = near_ / (far_ - near_);
    p[2][3] = -1.0;
    p[3][2] = near_ * far_ / (far_ - near_);
    return p;
}

} // namespace ssao
