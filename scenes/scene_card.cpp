#include "scenes/scene_card.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

#include "common/error.h"

#ifndef SSAOBENCH_SOURCE_DIR
#define SSAOBENCH_SOURCE_DIR "."
#endif

namespace ssao {

namespace {

using nlohmann::json;

class CardReader {
  public:
    explicit CardReader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        throw InputError(source_ + ": field '" + field + "': " + what);
    }

    void only_fields(const json& obj, const std::string& where,
                     const std::set<std::string>& allowed) const {
        if (!obj.is_object()) {
            fail(where.empty() ? "(top level)" : where, "expected an object");
        }
        for (const auto& [key, value] : obj.items()) {
            if (!allowed.count(key)) {
                std::string list;
                for (const std::string& a : allowed) {
                    list += (list.empty() ? "" : ", ") + a;
                }
                throw InputError(source_ + ": unknown field '" + join(where, key) +
                                 "' (expected one of: " + list + ")");
            }
        }
    }

    static std::string join(const std::string& where, const std::string& key) {
        return where.empty() ? key : where + "." + key;
    }

    double number(const json& v, const std::string& field) const {
        if (!v.is_number() || !std::isfinite(v.get<double>())) {
            fail(field, "expected a finite number, got " + v.dump());
        }
        return v.get<double>();
    }
    double positive(const json& v, const std::string& field) const {
        const double x = number(v, field);
        if (!(x > 0)) {
            fail(field, "expected a positive number, got " + v.dump());
        }
        return x;
    }
    std::string string(const json& v, const std::string& field) const {
        if (!v.is_string()) {
            fail(field, "expected a string, got " + v.dump());
        }
        return v.get<std::string>();
    }
    glm::dvec3 vec3(const json& v, const std::string& field) const {
        if (!v.is_array() || v.size() != 3) {
            fail(field, "expected an array of 3 numbers, got " + v.dump());
        }
        return {number(v[0], field + "[0]"), number(v[1], field + "[1]"),
                number(v[2], field + "[2]")};
    }
    glm::ivec2 resolution(const json& v, const std::string& field) const {
        if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() ||
            !v[1].is_number_integer() || v[0].get<long long>() < 1 || v[1].get<long long>() < 1 ||
            v[0].get<long long>() > 16384 || v[1].get<long long>() > 16384) {
            fail(field, "expected [width, height], integers in 1..16384, got " + v.dump());
        }
        return {v[0].get<int>(), v[1].get<int>()};
    }

    View view(const json& v, const std::string& field, std::size_t index) const {
        only_fields(v, field, {"name", "eye", "target", "up", "fov_y_deg", "near", "far"});
        View out;
        out.name = v.contains("name") ? string(v["name"], field + ".name") : std::to_string(index);
        out.eye = vec3(required(v, field, "eye"), field + ".eye");
        out.target = vec3(required(v, field, "target"), field + ".target");
        if (v.contains("up")) {
            out.up = vec3(v["up"], field + ".up");
        }
        out.fov_y_deg = positive(required(v, field, "fov_y_deg"), field + ".fov_y_deg");
        if (out.fov_y_deg >= 180) {
            fail(field + ".fov_y_deg", "expected a value below 180");
        }
        out.near = positive(required(v, field, "near"), field + ".near");
        out.far = positive(required(v, field, "far"), field + ".far");
        if (!(out.far > out.near)) {
            fail(field + ".far", "must be greater than near");
        }
        if (glm::length(out.target - out.eye) == 0) {
            fail(field + ".target", "coincides with eye");
        }
        if (glm::length(glm::cross(out.target - out.eye, out.up)) == 0) {
            fail(field + ".up", "is zero or parallel to the viewing direction");
        }
        return out;
    }

    const json& required(const json& obj, const std::string& where, const std::string& key) const {
        if (!obj.contains(key)) {
            fail(join(where, key), "is required");
        }
        return obj[key];
    }

    std::string source_;
};

void read_light(const CardReader& r, const json& v, SceneCard& card) {
    r.only_fields(v, "light", {"direction", "color"});
    if (v.contains("direction")) {
        const glm::dvec3 d = r.vec3(v["direction"], "light.direction");
        if (glm::length(d) == 0) {
            r.fail("light.direction", "must not be zero");
        }
        card.light.direction = glm::vec3(glm::normalize(d));
    }
    if (v.contains("color")) {
        const glm::dvec3 c = r.vec3(v["color"], "light.color");
        if (c.x < 0 || c.y < 0 || c.z < 0) {
            r.fail("light.color", "must not be negative");
        }
        card.light.color = glm::vec3(c);
    }
}

void read_transform(const CardReader& r, const json& v, SceneCard& card) {
    r.only_fields(v, "transform", {"scale", "translate"});
    if (v.contains("scale")) {
        card.scale = r.positive(v["scale"], "transform.scale");
    }
    if (v.contains("translate")) {
        card.translate = r.vec3(v["translate"], "transform.translate");
    }
}

// "scenes:PATH": PATH inside the scene root, relative and without "..".
void read_scene_root_model(const CardReader& r, const std::string& model,
                           const std::filesystem::path& scene_root, SceneCard& card) {
    const std::string rest = model.substr(kSceneRootPrefix.size());
    const std::filesystem::path relative(rest);
    bool inside = !rest.empty() && relative.is_relative() && !relative.has_root_path();
    for (const auto& part : relative) {
        inside = inside && part != "..";
    }
    if (!inside) {
        r.fail("model", "'" + model + "': expected a path inside the scene root after '" +
                            std::string(kSceneRootPrefix) +
                            "' (relative, no '..'), e.g. scenes:sibenik/sibenik.obj");
    }
    if (scene_root.empty()) {
        r.fail("model",
               "'" + model + "' needs a scene root (--scene-root DIR or $SSAOBENCH_SCENES)");
    }
    card.scene_path = rest;
    card.scene_root = scene_root;
    card.model = scene_root / relative;
}

void read_ground(const CardReader& r, const json& v, SceneCard& card) {
    r.only_fields(v, "ground", {"y", "half_size", "color"});
    GroundPlane g;
    g.y = r.number(r.required(v, "ground", "y"), "ground.y");
    if (v.contains("half_size")) {
        g.half_size = r.positive(v["half_size"], "ground.half_size");
    }
    if (v.contains("color")) {
        const glm::dvec3 c = r.vec3(v["color"], "ground.color");
        if (c.x < 0 || c.y < 0 || c.z < 0 || c.x > 1 || c.y > 1 || c.z > 1) {
            r.fail("ground.color", "expected 3 numbers in 0..1, got " + v["color"].dump());
        }
        g.color = glm::vec3(c);
    }
    card.ground = g;
}

} // namespace

std::filesystem::path default_scene_root() {
    if (const char* env = std::getenv("SSAOBENCH_SCENES"); env && *env) {
        return env;
    }
    return std::filesystem::path(SSAOBENCH_SOURCE_DIR) / ".." / "shared" / "scenes";
}

SceneCard parse_scene_card(const json& j, const std::string& source,
                           const std::filesystem::path& base_dir,
                           const std::filesystem::path& scene_root) {
    const CardReader r(source);
    r.only_fields(j, "",
                  {"name", "description", "paper_scene", "model", "builtin", "ao_radius",
                   "resolution", "views", "light", "transform", "ground"});
    SceneCard card;
    card.source = source;
    card.json = j;
    card.name = r.string(r.required(j, "", "name"), "name");
    if (j.contains("model") == j.contains("builtin")) {
        r.fail("model", "a card needs exactly one of 'model' (a file) or 'builtin' (a generator)");
    }
    if (j.contains("model")) {
        const std::string model = r.string(j["model"], "model");
        if (model.starts_with(kSceneRootPrefix)) {
            read_scene_root_model(r, model, scene_root, card);
        } else {
            card.model = base_dir / model;
        }
    } else {
        card.builtin = r.string(j["builtin"], "builtin");
    }
    if (j.contains("description")) {
        card.description = r.string(j["description"], "description");
    }
    if (j.contains("paper_scene")) {
        card.paper_scene = r.string(j["paper_scene"], "paper_scene");
    }
    card.ao_radius_world = r.positive(r.required(j, "", "ao_radius"), "ao_radius");
    if (j.contains("resolution")) {
        card.resolution = r.resolution(j["resolution"], "resolution");
    }
    const json& views = r.required(j, "", "views");
    if (!views.is_array() || views.empty()) {
        r.fail("views", "expected a non-empty array of views");
    }
    for (std::size_t i = 0; i < views.size(); ++i) {
        card.views.push_back(r.view(views[i], "views[" + std::to_string(i) + "]", i));
        for (std::size_t k = 0; k + 1 < card.views.size(); ++k) {
            if (card.views[k].name == card.views.back().name) { // a view's name names its files
                r.fail("views[" + std::to_string(i) + "].name",
                       "'" + card.views.back().name + "' is views[" + std::to_string(k) +
                           "]'s name too; each view needs its own (it names the view's files)");
            }
        }
    }
    if (j.contains("light")) {
        read_light(r, j["light"], card);
    }
    if (j.contains("transform")) {
        read_transform(r, j["transform"], card);
    }
    if (j.contains("ground")) {
        read_ground(r, j["ground"], card);
    }
    return card;
}

SceneCard read_scene_card(const std::filesystem::path& path,
                          const std::filesystem::path& scene_root) {
    std::error_code ec; // a path the system cannot look up fails to open below
    if (std::filesystem::is_directory(path, ec)) {
        throw InputError(path.string() + ": a folder, not a scene card (a .json file)");
    }
    std::ifstream in(path);
    if (!in) {
        throw InputError(path.string() + ": cannot open scene card");
    }
    json j;
    try {
        j = json::parse(in);
    } catch (const json::exception& e) { // syntax, or a number beyond double (1e999)
        throw InputError(path.string() + ": not valid JSON (" + e.what() + ")");
    }
    return parse_scene_card(j, path.string(), path.parent_path(), scene_root);
}

} // namespace ssao
