#include "scenes/builtin/orientation_cases.h"

#include <cstdio>

#include "scenes/builtin/mesh_builder.h"

namespace ssao {

namespace {

// The plane y = 0, far larger than any view sees (a horizon, no edge).
void orientation_plane(Scene& s) {
    MeshBuilder b(s);
    b.quad({-200, 0, 200}, {200, 0, 200}, {200, 0, -200}, {-200, 0, -200},
           b.material("grey", glm::vec3(0.8f)));
}

// Floor y = 0 (x >= 0) and wall x = 0 (y >= 0), 20 units on a side.
void orientation_corner(Scene& s) {
    MeshBuilder b(s);
    const double L = 20;
    b.quad({0, 0, L}, {L, 0, L}, {L, 0, -L}, {0, 0, -L}, b.material("floor", glm::vec3(0.8f)));
    b.quad({0, 0, -L}, {0, L, -L}, {0, L, L}, {0, 0, L}, b.material("wall", glm::vec3(0.7f)));
}

struct OrientedView {
    const char* name;
    glm::dvec3 eye;
    glm::dvec3 target;
    glm::dvec3 up;
};

std::string vec(glm::dvec3 v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%.9g, %.9g, %.9g]", v.x, v.y, v.z);
    return buf;
}

std::string card(const std::string& name, const std::string& what,
                 const std::vector<OrientedView>& views) {
    std::string list;
    for (const OrientedView& v : views) {
        list += (list.empty() ? "" : ", ") + std::string(R"({"name": ")") + v.name +
                R"(", "eye": )" + vec(v.eye) + R"(, "target": )" + vec(v.target) + R"(, "up": )" +
                vec(v.up) + R"(, "fov_y_deg": 60, "near": 0.05, "far": 1000})";
    }
    return R"({"name": ")" + name + R"(", "builtin": ")" + name +
           R"(", "description": "orientation suite: )" + what +
           R"(", "ao_radius": 1, "resolution": [512, 512], "views": [)" + list +
           R"(], "light": {"direction": [-0.3, -1, -0.2], "color": [3, 3, 3]}})";
}

const glm::dvec3 kUp{0, 1, 0};
const glm::dvec3 kNorth{0, 0, -1};
const double kHalf = 0.70710678118654752;

// Right = forward x up (camera.h): up (1, 0, 0) with a -z forward puts the
// floor at the image's right, up (-1, 0, 0) at its left.
std::vector<OrientedView> plane_views() {
    return {
        {"down", {0, 3, 0}, {0, 0, 0}, kNorth},
        {"down-45", {0, 3, 3}, {0, 0, 0}, kUp},
        {"level-floor", {0, 1, 0}, {0, 1, -10}, kUp},
        {"grazing-floor", {0, 0.25, 0}, {0, 0.1, -10}, kUp},
        {"ceiling-top-edge", {0, -1.35, 15}, {0, -3, 0}, kUp},
        {"level-ceiling", {0, -1, 0}, {0, -1, -10}, kUp},
        {"up-45", {0, -3, 3}, {0, 0, 0}, kUp},
        {"up", {0, -3, 0}, {0, 0, 0}, kNorth},
        {"wall-right", {0, 1, 0}, {0, 1, -10}, {1, 0, 0}},
        {"wall-left", {0, 1, 0}, {0, 1, -10}, {-1, 0, 0}},
        {"rolled-30", {0, 1.5, 4}, {0, 0, -2}, {0.5, 0.8660254037844386, 0}},
        {"floor-in-corner", {0, 1, 0}, {0, 6, -10}, {kHalf, kHalf, 0}},
        {"ceiling-in-corner", {0, -1, 0}, {0, -6, -10}, {kHalf, kHalf, 0}},
    };
}

std::vector<OrientedView> corner_views() {
    return {
        {"front", {4, 2.5, 4}, {0.5, 0.3, 0}, kUp},
        {"crease-centre", {3, 3, 0}, {0, 0, 0}, kUp},
        {"down-floor", {2.5, 4, 0}, {1.5, 0, 0}, kNorth},
        {"level-wall", {5, 1, 0}, {0, 1, 0}, kUp},
        {"up-wall", {3, 0.3, 0}, {0, 1.5, 0}, kUp},
        {"grazing-floor", {6, 0.3, 1}, {0, 0.3, 0}, kUp},
        {"floor-as-ceiling", {4, 2.5, 4}, {0.5, 0.3, 0}, {0, -1, 0}},
        {"rolled-90", {4, 2.5, 4}, {0.5, 0.3, 0}, {1, 0, 0}},
        {"rolled-30", {4, 2.5, 4}, {0.5, 0.3, 0}, {0.5, 0.8660254037844386, 0}},
        {"crease-top-edge", {3.5, 2, 0}, {2, 0, 0}, {-1, 0, 0}},
        {"crease-left-edge", {2.2, 2.5, 0}, {1.6, 0, 0}, {0, 0, -1}},
        {"crease-in-corner", {3, 3, 3}, {1.5, 1.2, -1}, {kHalf, kHalf, 0}},
        {"far", {12, 6, 10}, {0, 0, 0}, kUp},
    };
}

} // namespace

std::vector<BuiltinScene> orientation_scenes() {
    return {
        {"orientation-plane",
         card("orientation-plane", "an unoccluded plane (AO 1) under 13 cameras", plane_views()),
         orientation_plane, "orientation"},
        {"orientation-corner",
         card("orientation-corner",
              "a 90-degree corner (closed form in the distance to the crease) under 13 cameras",
              corner_views()),
         orientation_corner, "orientation"},
    };
}

} // namespace ssao
