// The one camera convention of ssaobench, used by the reference and by the
// rasterizer alike, so that their pixels line up.
//
// - Right-handed look-at (as glm::lookAt): forward = normalize(target - eye),
//   right = normalize(cross(forward, up)), camera up = cross(right, forward).
// - fov_y_deg is the full vertical field of view; aspect = width / height.
// - Pixel (x, y) covers [x, x+1) x [y, y+1); its sample is the centre
//   (x + 0.5, y + 0.5). Row y = 0 is the top row of the image, as stored in
//   EXR and PNG (a GL read-back, whose row 0 is the bottom, is flipped).
// - NDC: x_ndc = 2 (x + 0.5) / W - 1, y_ndc = 1 - 2 (y + 0.5) / H.
// - View depth is the distance along forward; the visible volume is
//   near <= depth <= far (the rasterizer's clip planes).
#pragma once

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace ssao {

class Camera {
  public:
    // Throws InputError naming the view when it cannot define a camera.
    Camera(const View& view, int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }
    const glm::dvec3& eye() const { return eye_; }
    const glm::dvec3& forward() const { return forward_; }
    double near() const { return near_; }
    double far() const { return far_; }

    // Direction through the image point (px, py) in pixel units, scaled so
    // that its forward component is 1 (depth d lies at eye + d * direction).
    glm::dvec3 pixel_direction(double px, double py) const;
    glm::dvec3 pixel_center_direction(int x, int y) const {
        return pixel_direction(x + 0.5, y + 0.5);
    }
    double view_depth(const glm::dvec3& world) const;
    // Camera coordinates (right, up, forward components; forward = view
    // depth) of a world point relative to the eye, and of a direction.
    glm::dvec3 to_camera(const glm::dvec3& world) const { return rotate_to_camera(world - eye_); }
    glm::dvec3 rotate_to_camera(const glm::dvec3& v) const {
        return {glm::dot(v, right_), glm::dot(v, up_), glm::dot(v, forward_)};
    }
    // Continuous image coordinates (pixels, row 0 at the top; pixel (x, y)
    // covers [x, x+1) x [y, y+1)) of a point in camera coordinates with
    // depth > 0: the inverse of pixel_direction.
    glm::dvec2 image_point(const glm::dvec3& c) const {
        return {(c.x / (c.z * tan_half_fov_y_ * aspect_) + 1.0) * 0.5 * width_,
                (1.0 - c.y / (c.z * tan_half_fov_y_)) * 0.5 * height_};
    }

    // World-to-view matrix with the eye at the origin: positions must be
    // given relative to the eye (subtracted in double).
    glm::dmat4 view_rotation() const;
    // OpenGL projection for reversed Z with glClipControl(GL_LOWER_LEFT,
    // GL_ZERO_TO_ONE): depth `near` maps to 1 and `far` to 0.
    glm::dmat4 projection_reversed_z() const;

  private:
    int width_;
    int height_;
    glm::dvec3 eye_;
    glm::dvec3 forward_;
    glm::dvec3 right_;
    glm::dvec3 up_;
    double tan_half_fov_y_;
    double aspect_;
    double near_;
    double far_;
};

} // namespace ssao
