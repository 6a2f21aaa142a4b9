#include "scenes/builtin/builtin_scenes.h"

#include "scenes/builtin/hard_cases.h"
#include "scenes/builtin/mesh_builder.h"
#include "scenes/builtin/orientation_cases.h"

namespace ssao {

namespace {

// An unoccluded ground plane: AO is exactly 1 everywhere.
void plane(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t grey = b.material("grey", glm::vec3(0.8f));
    b.quad({-20, 0, 20}, {20, 0, 20}, {20, 0, -20}, {-20, 0, -20}, grey);
}

// A unit-radius sphere (20480 triangles) resting on a plane at y = 0.
void sphere_on_plane(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t grey = b.material("grey", glm::vec3(0.8f));
    b.quad({-8, 0, 8}, {8, 0, 8}, {8, 0, -8}, {-8, 0, -8}, grey);
    b.icosphere({0, 1, 0}, 1.0, 5, b.material("sphere", glm::vec3(0.7f, 0.7f, 0.9f)));
}

// A 90-degree corner: floor y = 0 for x >= 0 and wall x = 0 for y >= 0.
void corner(Scene& s) {
    MeshBuilder b(s);
    const double L = 10;
    b.quad({0, 0, L}, {L, 0, L}, {L, 0, -L}, {0, 0, -L}, b.material("floor", glm::vec3(0.8f)));
    b.quad({0, 0, -L}, {0, L, -L}, {0, L, L}, {0, 0, L}, b.material("wall", glm::vec3(0.7f)));
}

// A room open at the front (z = +1) with a red and a green wall and two blocks.
void cornell_like(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t white = b.material("white", glm::vec3(0.73f));
    const std::uint32_t red = b.material("red", glm::vec3(0.63f, 0.065f, 0.05f));
    const std::uint32_t green = b.material("green", glm::vec3(0.14f, 0.45f, 0.09f));
    b.quad({-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, white);   // floor
    b.quad({-1, 2, -1}, {1, 2, -1}, {1, 2, 1}, {-1, 2, 1}, white);   // ceiling
    b.quad({-1, 0, -1}, {1, 0, -1}, {1, 2, -1}, {-1, 2, -1}, white); // back
    b.quad({-1, 0, 1}, {-1, 0, -1}, {-1, 2, -1}, {-1, 2, 1}, red);   // left
    b.quad({1, 0, -1}, {1, 0, 1}, {1, 2, 1}, {1, 2, -1}, green);     // right
    b.box({-0.35, 0.6, -0.35}, {0.3, 0.6, 0.3}, 17, white);
    b.box({0.35, 0.3, 0.35}, {0.3, 0.3, 0.3}, -17, white);
}

// Eight steps of 0.2 rise and 0.3 run between two side walls.
void stairs(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t stone = b.material("stone", glm::vec3(0.75f, 0.72f, 0.65f));
    b.quad({-4, 0, 4}, {4, 0, 4}, {4, 0, -4}, {-4, 0, -4}, stone);
    for (int i = 0; i < 8; ++i) {
        const double h = 0.2 * (i + 1);
        b.box({0, h / 2, -0.3 * i}, {1.0, h / 2, 0.15}, 0, stone);
    }
    b.box({-1.1, 1.2, -1.05}, {0.1, 1.2, 1.35}, 0, stone);
    b.box({1.1, 1.2, -1.05}, {0.1, 1.2, 1.35}, 0, stone);
}

// Two rows of five pillars under a roof slab, on a floor.
void colonnade(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t stone = b.material("stone", glm::vec3(0.8f, 0.78f, 0.72f));
    b.quad({-10, 0, 10}, {10, 0, 10}, {10, 0, -10}, {-10, 0, -10}, stone);
    for (int row = 0; row < 2; ++row) {
        for (int i = 0; i < 5; ++i) {
            b.cylinder({-4.0 + 2.0 * i, 0, row == 0 ? -1.5 : 1.5}, 0.3, 3.0, 32, stone);
        }
    }
    b.box({0, 3.15, 0}, {5.0, 0.15, 2.2}, 0, stone);
}

// A closed box seen from inside: every AO ray is blocked.
void closed_box(Scene& s) {
    MeshBuilder b(s);
    b.box({0, 0, 0}, {1, 1, 1}, 0, b.material("white", glm::vec3(0.8f)), true);
}

const char* kLight = R"("light": {"direction": [-0.3, -1, -0.2], "color": [3, 3, 3]})";

std::string card(const std::string& name, const std::string& description, double radius,
                 const std::string& views) {
    return R"({"name": ")" + name + R"(", "builtin": ")" + name + R"(", "description": ")" +
           description + R"(", "ao_radius": )" + std::to_string(radius) +
           R"(, "resolution": [512, 512], "views": [)" + views + "], " + kLight + "}";
}

std::vector<BuiltinScene> make_catalogue() {
    return {
        {"plane",
         card(
             "plane", "unoccluded plane: AO is exactly 1", 1.0,
             R"({"eye": [0, 3, 6], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.05, "far": 100})"),
         plane, "analytic"},
        {"sphere-on-plane",
         card("sphere-on-plane", "unit sphere resting on a plane: AO = 1 - cos(beta) sin^2(alpha)",
              1.0,
              R"({"eye": [0, 2, 5], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.05, "far": 100},
                 {"name": "top", "eye": [0, 6, 0.001], "target": [0, 0, 0], "up": [0, 0, -1], "fov_y_deg": 60, "near": 0.05, "far": 100})"),
         sphere_on_plane, "analytic"},
        {"corner",
         card(
             "corner", "90-degree corner of a floor and a wall", 1.0,
             R"({"eye": [4, 2.5, 4], "target": [0.5, 0.3, 0], "fov_y_deg": 60, "near": 0.05, "far": 100})"),
         corner, "analytic"},
        {"cornell-like",
         card(
             "cornell-like", "Cornell-like room open at the front with two blocks", 0.5,
             R"({"eye": [0, 1, 3.4], "target": [0, 1, 0], "fov_y_deg": 40, "near": 0.05, "far": 100})"),
         cornell_like, "analytic"},
        {"stairs",
         card(
             "stairs", "eight steps between two side walls", 0.5,
             R"({"eye": [2.5, 2.8, 3.0], "target": [0, 0.7, -1.0], "fov_y_deg": 55, "near": 0.05, "far": 100})"),
         stairs, "analytic"},
        {"colonnade",
         card(
             "colonnade", "two rows of pillars under a roof", 1.0,
             R"({"eye": [7, 2.0, 6], "target": [0, 1.5, 0], "fov_y_deg": 55, "near": 0.05, "far": 100})"),
         colonnade, "analytic"},
        {"closed-box",
         card(
             "closed-box",
             "closed box seen from inside: AO is exactly 0 when the radius exceeds the box", 10.0,
             R"({"eye": [0.2, 0.1, 0.3], "target": [1, -1, -1], "fov_y_deg": 90, "near": 0.01, "far": 100})"),
         closed_box, "analytic"},
    };
}

} // namespace

const std::vector<BuiltinScene>& builtin_scenes() {
    static const std::vector<BuiltinScene> catalogue = [] {
        std::vector<BuiltinScene> all = make_catalogue();
        for (BuiltinScene& h : hard_case_scenes()) {
            all.push_back(std::move(h));
        }
        for (BuiltinScene& o : orientation_scenes()) {
            all.push_back(std::move(o));
        }
        return all;
    }();
    return catalogue;
}

std::vector<const BuiltinScene*> workload_builtin_scenes() {
    std::vector<const BuiltinScene*> out;
    for (const BuiltinScene& s : builtin_scenes()) {
        if (s.group != "orientation") {
            out.push_back(&s);
        }
    }
    return out;
}

const BuiltinScene* find_builtin_scene(const std::string& name) {
    for (const BuiltinScene& s : builtin_scenes()) {
        if (s.name == name) {
            return &s;
        }
    }
    return nullptr;
}

} // namespace ssao
