#include "scenes/builtin/hard_cases.h"

#include <cmath>
#include <cstdio>

#include "scenes/builtin/mesh_builder.h"

namespace ssao {

namespace {

std::uint32_t grey(MeshBuilder& b) {
    return b.material("grey", glm::vec3(0.8f));
}

void ground(MeshBuilder& b, double half, std::uint32_t m) {
    b.quad({-half, 0, half}, {half, 0, half}, {half, 0, -half}, {-half, 0, -half}, m);
}

// A large plane, seen at grazing angles by the cards' views.
void grazing_plane(Scene& s) {
    MeshBuilder b(s);
    ground(b, 200, grey(b));
}

// A slab 0.02 thick standing 0.3 in front of a wall: the depth buffer sees
// only its front, so SSAO takes it for a solid block (thickness).
void thin_slab(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t m = grey(b);
    ground(b, 10, m);
    b.quad({-5, 0, -1}, {5, 0, -1}, {5, 5, -1}, {-5, 5, -1}, m);
    b.box({0, 1.0, -0.7}, {1.0, 1.0, 0.01}, 0, m);
}

// A closed box on the floor under a tabletop 0.25 R thick, seen from above:
// the tabletop is a wall between the camera and the box, which it hides
// whole, and the box shades the floor beside the table. One depth layer of
// slab 0.25 R holds the tabletop exactly and loses the box; a second layer
// (the box's top, the first front face behind the tabletop) recovers part.
void box_under_table(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t m = grey(b);
    ground(b, 10, m);
    b.box({0, 1.0, 0}, {1, 0.125, 1}, 0, m);
    b.box({0.575, 0.4, 0}, {0.375, 0.4, 0.8}, 0, m); // x 0.2 to 0.95, y 0 to 0.8
}

// A box far in front of a wall: a depth discontinuity, where SSAO draws halos.
void depth_discontinuity(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t m = grey(b);
    b.quad({-20, -20, -10}, {20, -20, -10}, {20, 20, -10}, {-20, 20, -10}, m);
    b.box({0, 0, 0}, {1, 1, 1}, 30, m);
}

// Pillars from 1 to 5e4 units away on a ground plane (near 0.01, far 1e5).
void huge_depth_range(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t m = grey(b);
    ground(b, 6e4, m);
    for (double d = 2; d < 5e4; d *= 3) {
        b.box({0.3 * d, 0.25 * d, -d}, {0.1 * d, 0.25 * d, 0.1 * d}, 0, m);
    }
}

// Two planes meeting at 10 degrees along the z axis: a sharp crease.
void crease_10(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t m = grey(b);
    const double a = 10.0 * M_PI / 180.0;
    const double L = 6;
    ground(b, L, m);
    b.quad({0, 0, L}, {0, 0, -L}, {L * std::cos(a), L * std::sin(a), -L},
           {L * std::cos(a), L * std::sin(a), L}, m);
}

// A low wall just outside the left edge of a top-down view of a floor: its
// occlusion of the floor at that edge is real but invisible to a
// screen-space method. (The view's half-width is 1.66 at the floor and
// 1.33 at the wall's top; the wall's inner face is at x = -1.8.)
void offscreen_occluders(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t m = grey(b);
    ground(b, 20, m);
    b.box({-1.9, 0.4, 0}, {0.1, 0.4, 3}, 0, m);
}

// Alpha-masked "leaves": quads whose mask is a disc pattern, above a floor.
void foliage(Scene& s) {
    MeshBuilder b(s);
    ground(b, 10, grey(b));
    const std::uint32_t leaf = b.material("leaf", glm::vec3(0.3f, 0.6f, 0.25f));
    AlphaMask mask;
    mask.width = mask.height = 32;
    mask.alpha.resize(32 * 32);
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 32; ++x) {
            const double dx = (x % 16) - 7.5;
            const double dy = (y % 16) - 7.5;
            mask.alpha[static_cast<std::size_t>(y) * 32 + x] = dx * dx + dy * dy < 36 ? 255 : 0;
        }
    }
    s.materials[leaf].alpha_mask = mask;
    const std::size_t first = s.positions.size();
    for (int k = 0; k < 6; ++k) {
        const double h = 0.4 + 0.3 * k;
        const double x = -1.5 + 0.6 * k;
        b.quad({x - 0.8, h, 0.8}, {x + 0.8, h, 0.8}, {x + 0.8, h + 0.4, -0.8},
               {x - 0.8, h + 0.4, -0.8}, leaf);
    }
    s.uvs.assign(s.positions.size(), glm::vec2(0.0f));
    const glm::vec2 corners[4] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    for (std::size_t v = first; v < s.positions.size(); ++v) {
        s.uvs[v] = corners[(v - first) % 4];
    }
}

// Two identical, coplanar, overlapping quads on a floor with a box: the
// rasterizer and the reference may pick either; both must give one surface.
void coplanar(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t m = grey(b);
    ground(b, 8, m);
    ground(b, 8, b.material("twin", glm::vec3(0.6f)));
    b.box({0, 0.5, 0}, {0.5, 0.5, 0.5}, 20, m);
}

// An open box seen from outside and from inside: back faces everywhere,
// drawn double-sided with normals faced toward the viewer.
void backfacing(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t m = grey(b);
    ground(b, 10, m);
    // Inward-facing walls without a roof, so the outside is seen from behind.
    b.quad({-1, 0, 1}, {-1, 0, -1}, {-1, 1.5, -1}, {-1, 1.5, 1}, m);
    b.quad({1, 0, -1}, {1, 0, 1}, {1, 1.5, 1}, {1, 1.5, -1}, m);
    b.quad({-1, 0, -1}, {1, 0, -1}, {1, 1.5, -1}, {-1, 1.5, -1}, m);
}

// A box and a floor with degenerate triangles mixed in (repeated indices,
// collinear vertices): they are dropped on load and counted.
void degenerate(Scene& s) {
    MeshBuilder b(s);
    const std::uint32_t m = grey(b);
    ground(b, 8, m);
    b.box({0, 0.5, 0}, {0.5, 0.5, 0.5}, 0, m);
    const auto base = static_cast<std::uint32_t>(s.positions.size());
    s.positions.insert(s.positions.end(), {{0, 1, 0}, {1, 1, 0}, {2, 1, 0}});
    s.normals.insert(s.normals.end(), 3, glm::vec3(0, 1, 0));
    s.triangles.insert(s.triangles.end(), {{base, base + 1, base + 2}, {base, base, base + 1}});
    s.triangle_materials.insert(s.triangle_materials.end(), 2, m);
}

// The analytic scenes under transforms, with the radius scaled alike: the
// same AO as at unit scale, or the harness's numbers break.
void corner(Scene& s) {
    find_builtin_scene("corner")->generate(s);
}

std::string number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string view(const std::string& name, glm::dvec3 eye, glm::dvec3 target, double fov,
                 double near, double far) {
    return R"({"name": ")" + name + R"(", "eye": [)" + number(eye.x) + "," + number(eye.y) + "," +
           number(eye.z) + R"(], "target": [)" + number(target.x) + "," + number(target.y) + "," +
           number(target.z) + R"(], "fov_y_deg": )" + number(fov) + R"(, "near": )" + number(near) +
           R"(, "far": )" + number(far) + "}";
}

std::string card(const std::string& name, const std::string& generator, const std::string& what,
                 double radius, const std::string& views, const std::string& transform = "") {
    return R"({"name": ")" + name + R"(", "builtin": ")" + generator +
           R"(", "description": "hard case: )" + what + R"(", "ao_radius": )" + number(radius) +
           R"(, "resolution": [512, 512], "views": [)" + views + "]" +
           (transform.empty() ? "" : R"(, "transform": )" + transform) +
           R"(, "light": {"direction": [-0.3, -1, -0.2], "color": [3, 3, 3]}})";
}

// The corner's view, scaled and translated like its geometry.
std::string corner_view(double scale, glm::dvec3 t) {
    return view("0", scale * glm::dvec3(4, 2.5, 4) + t, scale * glm::dvec3(0.5, 0.3, 0) + t, 60,
                0.05 * scale, 100 * scale);
}

} // namespace

std::vector<BuiltinScene> hard_case_scenes() {
    // Pitch angle from the plane's normal: 85 and 89 degrees.
    const double t85 = std::tan(85.0 * M_PI / 180.0);
    const double t89 = std::tan(89.0 * M_PI / 180.0);
    const glm::dvec3 far(1e5, 1e5, -1e5);
    return {
        {"hard-grazing-85",
         card("hard-grazing-85", "hard-grazing-85", "a plane seen at 85 degrees from its normal",
              1.0, view("0", {0, 1, 0}, {0, 0, -t85}, 40, 0.05, 1000)),
         grazing_plane, "hard"},
        {"hard-grazing-89",
         card("hard-grazing-89", "hard-grazing-89", "a plane seen at 89 degrees from its normal",
              1.0, view("0", {0, 1, 0}, {0, 0, -t89}, 40, 0.05, 1000)),
         grazing_plane, "hard"},
        {"hard-thin-slab",
         card("hard-thin-slab", "hard-thin-slab",
              "a thin slab in front of a wall (depth-buffer thickness)", 1.0,
              view("0", {2.5, 1.5, 3}, {0, 1, -0.8}, 50, 0.05, 100)),
         thin_slab, "hard"},
        {"hard-box-under-table",
         card("hard-box-under-table", "hard-box-under-table",
              "a closed box hidden under a tabletop seen from above (what a second depth layer "
              "recovers)",
              1.0, view("0", {0, 5, 0.01}, {0, 0, 0}, 50, 0.05, 100)),
         box_under_table, "hard"},
        {"hard-depth-discontinuity",
         card("hard-depth-discontinuity", "hard-depth-discontinuity",
              "a box far in front of a wall (halos at depth discontinuities)", 1.0,
              view("0", {0, 0.5, 6}, {0, 0, -10}, 50, 0.05, 100)),
         depth_discontinuity, "hard"},
        {"hard-huge-depth-range",
         card("hard-huge-depth-range", "hard-huge-depth-range",
              "geometry from 1 to 5e4 units away (near 0.01, far 1e5)", 1.0,
              view("0", {0, 1.5, 0}, {5, 1.2, -50}, 60, 0.01, 1e5)),
         huge_depth_range, "hard"},
        {"hard-far-from-origin",
         card("hard-far-from-origin", "corner", "the corner translated by (1e5, 1e5, -1e5)", 1.0,
              corner_view(1, far), R"({"translate": [1e5, 1e5, -1e5]})"),
         corner, "hard"},
        {"hard-tiny",
         card("hard-tiny", "corner", "the corner at 1e-3 units, radius scaled with it", 1e-3,
              corner_view(1e-3, {0, 0, 0}), R"({"scale": 1e-3})"),
         corner, "hard"},
        {"hard-huge",
         card("hard-huge", "corner", "the corner at 1e4 units, radius scaled with it", 1e4,
              corner_view(1e4, {0, 0, 0}), R"({"scale": 1e4})"),
         corner, "hard"},
        {"hard-crease-10",
         card("hard-crease-10", "hard-crease-10", "two planes meeting at 10 degrees", 1.0,
              view("0", {3, 2.5, 4}, {1.5, 0.1, 0}, 50, 0.05, 100)),
         crease_10, "hard"},
        {"hard-offscreen-occluders",
         card(
             "hard-offscreen-occluders", "hard-offscreen-occluders",
             "a low wall just outside a top-down view of the floor it occludes", 1.0,
             R"({"name": "0", "eye": [0, 4, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov_y_deg": 45, "near": 0.05, "far": 100})"),
         offscreen_occluders, "hard"},
        {"hard-foliage",
         card("hard-foliage", "hard-foliage", "alpha-masked leaf quads above a floor", 1.0,
              view("0", {2, 3, 4}, {0, 0.8, 0}, 50, 0.05, 100)),
         foliage, "hard"},
        {"hard-coplanar",
         card("hard-coplanar", "hard-coplanar", "two coplanar overlapping floors", 1.0,
              view("0", {2.5, 2.5, 3}, {0, 0.3, 0}, 50, 0.05, 100)),
         coplanar, "hard"},
        {"hard-backfacing",
         card("hard-backfacing", "hard-backfacing",
              "an open box whose walls are seen from behind (double-sided)", 1.0,
              view("0", {3, 2.5, 3.5}, {0, 0.5, 0}, 50, 0.05, 100)),
         backfacing, "hard"},
        {"hard-degenerate",
         card("hard-degenerate", "hard-degenerate", "degenerate triangles mixed into a scene", 1.0,
              view("0", {2.5, 2.5, 3}, {0, 0.3, 0}, 50, 0.05, 100)),
         degenerate, "hard"},
    };
}

} // namespace ssao
