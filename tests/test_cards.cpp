#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>

#include "common/error.h"
#include "scenes/builtin/builtin_scenes.h"
#include "scenes/scene_library.h"
#include "tests/test_util.h"

namespace ssao {
namespace {

using nlohmann::json;

json valid_card() {
    return json::parse(R"({"name": "sphere-on-plane", "builtin": "sphere-on-plane",
      "ao_radius": 1.0, "resolution": [64, 32],
      "views": [{"eye": [0, 2, 5], "target": [0, 0, 0], "up": [0, 1, 0],
                 "fov_y_deg": 60, "near": 0.05, "far": 100}],
      "light": {"direction": [-0.3, -1, -0.2], "color": [3, 3, 3]}})");
}

void expect_field_error(const json& card, const std::string& field) {
    try {
        parse_scene_card(card, "card.json", ".");
        FAIL() << "accepted " << card.dump();
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("card.json"), std::string::npos) << what;
        EXPECT_NE(what.find("'" + field + "'"), std::string::npos) << what;
    }
}

TEST(SceneCard, ParsesTheDocumentedExample) {
    const SceneCard c = parse_scene_card(valid_card(), "card.json", ".");
    EXPECT_EQ(c.name, "sphere-on-plane");
    EXPECT_EQ(c.resolution, glm::ivec2(64, 32));
    ASSERT_EQ(c.views.size(), 1u);
    EXPECT_EQ(c.views[0].name, "0");
    EXPECT_DOUBLE_EQ(c.views[0].eye.z, 5.0);
    EXPECT_NEAR(glm::length(c.light.direction), 1.0f, 1e-6f);
}

TEST(SceneCard, ModelIsRelativeToTheCard) {
    json j = valid_card();
    j.erase("builtin");
    j["model"] = "models/x.glb";
    const SceneCard c = parse_scene_card(j, "card.json", "cards");
    EXPECT_EQ(c.model->string(), "cards/models/x.glb");
}

// Sets an environment variable for one test and puts back what was there.
class ScopedEnv {
  public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* was = std::getenv(name)) {
            was_ = was;
        }
        set(value);
    }
    ~ScopedEnv() { set(was_ ? was_->c_str() : nullptr); }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;
    void set(const char* value) const {
        if (value) {
            setenv(name_, value, 1);
        } else {
            unsetenv(name_);
        }
    }

  private:
    const char* name_;
    std::optional<std::string> was_;
};

json model_card(const std::string& model) {
    json j = valid_card();
    j.erase("builtin");
    j["model"] = model;
    return j;
}

// A model "scenes:PATH" is PATH in the scene root, not in the card's folder;
// a path that leaves the root, or no root at all, is an error naming the
// field.
TEST(SceneCard, ScenesModelIsRelativeToTheSceneRoot) {
    const SceneCard c = parse_scene_card(model_card("scenes:x/y.obj"), "card.json", "cards",
                                         std::filesystem::path("roots") / "shared");
    EXPECT_EQ(c.model->string(), "roots/shared/x/y.obj");
    EXPECT_EQ(c.scene_path, "x/y.obj");
    EXPECT_EQ(c.scene_root.string(), "roots/shared");
    const SceneCard plain = parse_scene_card(model_card("x/y.obj"), "card.json", "cards", "roots");
    EXPECT_EQ(plain.model->string(), "cards/x/y.obj");
    EXPECT_TRUE(plain.scene_path.empty());
    for (const char* bad : {"scenes:", "scenes:/x/y.obj", "scenes:../y.obj", "scenes:x/../../y"}) {
        expect_field_error(model_card(bad), "model");
    }
    try {
        parse_scene_card(model_card("scenes:x/y.obj"), "card.json", ".", {});
        FAIL() << "a scenes: model with no scene root was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'model'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("scene root"), std::string::npos) << e.what();
    }
}

// The model is found and loaded in the root the card is read with.
TEST(SceneCard, ScenesModelLoadsFromTheGivenSceneRoot) {
    test::TempDir root;
    std::filesystem::create_directories(root / "x");
    test::write_text(root / "x" / "y.obj", "v 0 0 0\nv 1 0 0\nv 0 0 -1\nf 1 2 3\n");
    test::TempDir cards;
    test::write_text(cards / "card.json", model_card("scenes:x/y.obj").dump());
    const SceneCard card = read_scene_card(cards / "card.json", root.path());
    EXPECT_EQ(*card.model, root / "x" / "y.obj");
    EXPECT_EQ(load_scene(card).triangles.size(), 1u);
    const SceneCard named = resolve_scene_card("card", cards.path(), root.path());
    EXPECT_EQ(*named.model, root / "x" / "y.obj");
}

// With no root given: $SSAOBENCH_SCENES when set and not empty, else the
// project's ../shared/scenes (the folder the tests' SSAOBENCH_SHARED_DIR
// names), which exists as a path whether or not it exists on disk.
TEST(SceneCard, SceneRootIsTheEnvironmentsElseTheSharedScenes) {
    const ScopedEnv env("SSAOBENCH_SCENES", "/elsewhere/scenes");
    EXPECT_EQ(default_scene_root(), std::filesystem::path("/elsewhere/scenes"));
    test::TempDir cards;
    test::write_text(cards / "card.json", model_card("scenes:x/y.obj").dump());
    EXPECT_EQ(*read_scene_card(cards / "card.json").model,
              std::filesystem::path("/elsewhere/scenes/x/y.obj"));
    EXPECT_EQ(*resolve_scene_card("card", cards.path()).model,
              std::filesystem::path("/elsewhere/scenes/x/y.obj"));
    const std::filesystem::path shared = std::filesystem::path(SSAOBENCH_SHARED_DIR) / "scenes";
    env.set("");
    EXPECT_EQ(default_scene_root(), shared);
    env.set(nullptr);
    EXPECT_EQ(default_scene_root(), shared);
    EXPECT_EQ(*read_scene_card(cards / "card.json").model, shared / "x" / "y.obj");
}

// An absent scenes: model names the root and how to get it: the project's
// manifest says whether scripts/scenes.py can fetch it.
TEST(SceneCard, AnAbsentScenesModelSaysHowToGetIt) {
    test::TempDir root;
    const auto message = [&](const std::string& model) {
        try {
            load_scene(parse_scene_card(model_card(model), "card.json", ".", root.path()));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("(loaded)");
    };
    const std::string sibenik = message("scenes:sibenik/sibenik.obj");
    EXPECT_NE(sibenik.find("card.json: field 'model'"), std::string::npos) << sibenik;
    EXPECT_NE(sibenik.find("absent from the scene root " + root.path().string()), std::string::npos)
        << sibenik;
    EXPECT_NE(sibenik.find("scripts/scenes.py fetch --root '" + root.path().string() + "' sibenik"),
              std::string::npos)
        << sibenik;
    const std::string bunny = message("scenes:bunny/bunny.glb");
    EXPECT_NE(bunny.find("no download reproduces"), std::string::npos) << bunny;
    EXPECT_NE(bunny.find("https://github.com/"), std::string::npos) << bunny;
    EXPECT_NE(message("scenes:nothing/x.obj").find("scripts/scenes.py"), std::string::npos);
}

TEST(SceneCard, UnknownFieldsAndWrongTypesNameTheField) {
    json j = valid_card();
    // Two views of one name: the second's files overwrote the first's.
    j["views"] = json::array({j["views"][0], j["views"][0]});
    j["views"][0]["name"] = j["views"][1]["name"] = "front";
    expect_field_error(j, "views[1].name");
    j = valid_card();
    j["radius"] = 1;
    expect_field_error(j, "radius");
    j = valid_card();
    j["views"][0]["fov"] = 60;
    expect_field_error(j, "views[0].fov");
    j = valid_card();
    j["ao_radius"] = "big";
    expect_field_error(j, "ao_radius");
    j = valid_card();
    j["ao_radius"] = 0;
    expect_field_error(j, "ao_radius");
    j = valid_card();
    j["ao_radius"] = -1;
    expect_field_error(j, "ao_radius");
    j = valid_card();
    j["resolution"] = {64};
    expect_field_error(j, "resolution");
    j = valid_card();
    j["views"][0]["eye"] = {0, 1};
    expect_field_error(j, "views[0].eye");
    j = valid_card();
    j["views"][0]["far"] = 0.01;
    expect_field_error(j, "views[0].far");
    j = valid_card();
    j["light"]["color"] = {1, -1, 1};
    expect_field_error(j, "light.color");
    j = valid_card();
    j.erase("views");
    expect_field_error(j, "views");
    j = valid_card();
    j["model"] = "x.glb"; // both model and builtin
    expect_field_error(j, "model");
}

TEST(SceneCard, FileErrorsNameTheFile) {
    test::TempDir dir;
    test::write_text(dir / "bad.json", "{\"name\": ");
    EXPECT_THROW(read_scene_card(dir / "bad.json"), InputError);
    EXPECT_THROW(read_scene_card(dir / "absent.json"), InputError);
    EXPECT_THROW(resolve_scene_card("no-such-scene", dir.path()), InputError);
}

TEST(SceneCard, EveryBuiltinSceneLoadsThroughItsCard) {
    for (const BuiltinScene& b : builtin_scenes()) {
        const Scene s = load_scene(resolve_scene_card(b.name, "."));
        EXPECT_EQ(s.name, b.name);
        EXPECT_GT(s.triangles.size(), 0u);
        // hard-degenerate mixes in 2 degenerate triangles on purpose.
        EXPECT_EQ(s.stats.dropped_degenerate, b.name == "hard-degenerate" ? 2u : 0u) << b.name;
        EXPECT_FALSE(s.views.empty());
    }
}

TEST(SceneCard, TransformScalesAndTranslatesTheModel) {
    json j = valid_card();
    j["transform"] = {{"scale", 2.0}, {"translate", {1e5, 0, 0}}};
    const Scene s = load_scene(parse_scene_card(j, "card.json", "."));
    const Bounds b = s.bounds();
    EXPECT_NEAR(b.center().x, 1e5, 1e-6);
    EXPECT_NEAR(b.max.y, 4.0, 1e-9); // the unit sphere's top, at y = 2, scaled
}

// A card's ground: two triangles facing +y under the model, their own
// material, and a different geometry hash (the reference cache's key).
TEST(SceneCard, GroundAddsAQuadFacingUpUnderTheModel) {
    json j = valid_card();
    const Scene bare = load_scene(parse_scene_card(j, "card.json", "."));
    j["ground"] = {{"y", -1.5}, {"color", {0.5, 0.5, 0.5}}};
    const Scene s = load_scene(parse_scene_card(j, "card.json", "."));
    ASSERT_EQ(s.triangles.size(), bare.triangles.size() + 2);
    const Bounds b = bare.bounds();
    const double half = 2.5 * std::max(b.max.x - b.min.x, b.max.z - b.min.z);
    for (std::size_t t = bare.triangles.size(); t < s.triangles.size(); ++t) {
        const glm::uvec3 tri = s.triangles[t];
        const glm::dvec3 n = glm::cross(s.positions[tri[1]] - s.positions[tri[0]],
                                        s.positions[tri[2]] - s.positions[tri[0]]);
        EXPECT_GT(n.y, 0.0);                                   // counter-clockwise from above
        EXPECT_NEAR(n.y, 4 * half * half, 1e-6 * half * half); // twice a half-square
        EXPECT_EQ(s.materials[s.triangle_materials[t]].name, "ground");
        for (int k = 0; k < 3; ++k) {
            EXPECT_DOUBLE_EQ(s.positions[tri[k]].y, -1.5);
            EXPECT_EQ(s.normals[tri[k]], glm::vec3(0, 1, 0));
        }
    }
    EXPECT_NE(geometry_hash(s), geometry_hash(bare));
    j["ground"] = {{"y", 0}, {"half_size", 3}};
    EXPECT_NEAR(load_scene(parse_scene_card(j, "card.json", ".")).bounds().max.x,
                std::max(b.max.x, b.center().x + 3), 1e-9);

    j["ground"] = {{"height", 0}};
    expect_field_error(j, "ground.height");
    j["ground"] = json::object();
    expect_field_error(j, "ground.y");
    j["ground"] = {{"y", 0}, {"half_size", 0}};
    expect_field_error(j, "ground.half_size");
    j["ground"] = {{"y", 0}, {"color", {2, 0, 0}}};
    expect_field_error(j, "ground.color");
}

// Far from the origin, double then float precision run out: a card whose
// coordinates cannot resolve the AO radius is bad input naming what to move
// (an eye beyond about 1e18 made Embree abort), while one at 1e8 loads.
TEST(SceneCard, CoordinatesBeyondPrecisionAreRejectedNamingWhatToMove) {
    const auto message = [](const json& j) {
        try {
            load_scene(parse_scene_card(j, "card.json", "."));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("(loaded)");
    };
    json far = valid_card();
    far["transform"] = {{"translate", {1e16, 0, 0}}};
    far["views"][0]["eye"] = {1e16, 3, 6};
    far["views"][0]["target"] = {1e16, 0, 0};
    EXPECT_NE(message(far).find("card.json: coordinates reach 1e+16 (the geometry)"),
              std::string::npos)
        << message(far);
    EXPECT_NE(message(far).find("transform.translate"), std::string::npos);
    json eye = valid_card();
    eye["views"][0]["eye"] = {1e20, 3, 6};
    EXPECT_NE(message(eye).find("view '"), std::string::npos) << message(eye);
    EXPECT_NE(message(eye).find("move the eye"), std::string::npos) << message(eye);
    json distant = valid_card(); // double is fine, but float about the centre is not
    distant["views"][0]["eye"] = {1e7, 3, 6};
    EXPECT_NE(message(distant).find("float spacing"), std::string::npos) << message(distant);
    json near = valid_card();
    near["transform"] = {{"translate", {1e8, 0, 0}}};
    near["views"][0]["eye"] = {1e8, 3, 6};
    near["views"][0]["target"] = {1e8, 0, 0};
    EXPECT_EQ(message(near), "(loaded)");
}

} // namespace
} // namespace ssao
