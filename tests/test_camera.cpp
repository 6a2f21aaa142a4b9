#include <gtest/gtest.h>

#include "common/error.h"
#include "scenes/camera.h"

namespace ssao {
namespace {

View test_view() {
    View v;
    v.name = "test";
    v.eye = {1, 2, 3};
    v.target = {1, 2, -7};
    v.fov_y_deg = 90;
    v.near = 0.1;
    v.far = 1000;
    return v;
}

TEST(Camera, CentrePixelLooksForwardAndRowZeroIsTop) {
    const Camera cam(test_view(), 4, 2);
    const glm::dvec3 centre = cam.pixel_direction(2.0, 1.0);
    EXPECT_NEAR(centre.x, 0, 1e-12);
    EXPECT_NEAR(centre.y, 0, 1e-12);
    EXPECT_NEAR(centre.z, -1, 1e-12);
    // Row 0 is the top row: its directions point up (+y); column 0 points left (-x).
    EXPECT_GT(cam.pixel_center_direction(0, 0).y, 0);
    EXPECT_LT(cam.pixel_center_direction(0, 0).x, 0);
    // With fov 90 the top edge (py = 0) is at 45 degrees; aspect 2 doubles x.
    EXPECT_NEAR(cam.pixel_direction(2.0, 0.0).y, 1.0, 1e-12);
    EXPECT_NEAR(cam.pixel_direction(0.0, 1.0).x, -2.0, 1e-12);
}

TEST(Camera, ViewDepthIsDistanceAlongForward) {
    const Camera cam(test_view(), 8, 8);
    const glm::dvec3 p = cam.eye() + 5.0 * cam.pixel_center_direction(1, 6);
    EXPECT_NEAR(cam.view_depth(p), 5.0, 1e-12);
}

TEST(Camera, ReversedZProjectionMapsPixelCentresAndDepthRange) {
    const View view = test_view();
    const Camera cam(view, 64, 32);
    const glm::dmat4 clip_from_world = cam.projection_reversed_z() * cam.view_rotation();
    for (double depth : {view.near, 1.0, 37.0, view.far}) {
        const glm::dvec3 rel = depth * cam.pixel_center_direction(5, 27); // relative to the eye
        const glm::dvec4 clip = clip_from_world * glm::dvec4(rel, 1.0);
        const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
        // GL window coordinates have y up; our row 0 is the top.
        EXPECT_NEAR((ndc.x + 1) / 2 * 64, 5.5, 1e-9);
        EXPECT_NEAR((1 - ndc.y) / 2 * 32, 27.5, 1e-9);
        const double expected = view.near / (view.far - view.near) * (view.far / depth - 1);
        EXPECT_NEAR(ndc.z, expected, 1e-12);
    }
}

TEST(Camera, RejectsDegenerateViews) {
    View v = test_view();
    v.up = {0, 0, 1}; // parallel to the view direction
    EXPECT_THROW(Camera(v, 8, 8), InputError);
    v = test_view();
    v.near = 0;
    EXPECT_THROW(Camera(v, 8, 8), InputError);
    v = test_view();
    v.target = v.eye;
    EXPECT_THROW(Camera(v, 8, 8), InputError);
}

} // namespace
} // namespace ssao
