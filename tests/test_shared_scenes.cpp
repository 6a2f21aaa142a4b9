// The real scenes of ../shared/scenes, when present: every model loads with
// the triangle count its README gives, and every project card loads.
#include <algorithm>

#include "common/error.h"
#include "scenes/loaders/model_loader.h"
#include "scenes/scene_library.h"
#include "tests/test_util.h"

namespace ssao {
namespace {

const std::filesystem::path kShared = SSAOBENCH_SHARED_DIR;

struct SharedModel {
    const char* file;
    std::size_t triangles; // as listed in shared/scenes/README.md
};

void PrintTo(const SharedModel& m, std::ostream* os) {
    *os << m.file;
}

class SharedScenes : public ::testing::TestWithParam<SharedModel> {};

TEST_P(SharedScenes, LoadsWithTheListedTriangleCount) {
    const std::filesystem::path path = kShared / "scenes" / GetParam().file;
    if (!std::filesystem::exists(path)) {
        GTEST_SKIP() << "shared scene not present: " << path;
    }
    const Scene s = load_model(path);
    // Zero-area triangles (the living room has some) are dropped and counted.
    EXPECT_EQ(s.triangles.size() + s.stats.dropped_degenerate, GetParam().triangles);
    EXPECT_EQ(s.normals.size(), s.positions.size());
    for (const glm::vec3& n : s.normals) {
        ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Models, SharedScenes,
    ::testing::Values(SharedModel{"sibenik/sibenik.obj", 75284},
                      SharedModel{"sponza-dabrovic/sponza.obj", 66450},
                      SharedModel{"cornell-box/CornellBox-Original.obj", 36},
                      SharedModel{"bunny/bunny.glb", 69451},
                      SharedModel{"dragon/dragon.glb", 100002},
                      SharedModel{"buddha/buddha.obj", 100000}, SharedModel{"lucy/lucy.glb", 33446},
                      SharedModel{"living-room/living-room.glb", 143163},
                      SharedModel{"lost-empire/lost_empire.obj", 224998},
                      SharedModel{"scrub-pine/scrubPine.obj", 527},
                      SharedModel{"sports-car/sportsCar.obj", 300603},
                      SharedModel{"mori-knob/testObj.obj", 11970}),
    [](const ::testing::TestParamInfo<SharedModel>& param_info) {
        std::string name = std::filesystem::path(param_info.param.file).parent_path().string();
        std::replace(name.begin(), name.end(), '-', '_');
        return name;
    });

// The second set's masks: Lost Empire's 14 map_d materials, and the pine's
// needles cut by their map_Kd's alpha (the bark's JPEG adds none).
TEST(SharedScenes, AlphaMasksOfTheSecondSet) {
    const auto masked = [](const std::string& file) {
        std::vector<std::string> names;
        for (const Material& m : load_model(kShared / "scenes" / file).materials) {
            if (m.alpha_mask) {
                names.push_back(m.name);
            }
        }
        return names;
    };
    if (!std::filesystem::exists(kShared / "scenes/scrub-pine")) {
        GTEST_SKIP() << "shared scenes not present: " << kShared / "scenes";
    }
    EXPECT_EQ(masked("scrub-pine/scrubPine.obj"), std::vector<std::string>{"SoftPine2"});
    EXPECT_EQ(masked("lost-empire/lost_empire.obj").size(), 14u);
    EXPECT_TRUE(masked("sports-car/sportsCar.obj").empty());
}

TEST(SharedScenes, EveryProjectCardLoads) {
    if (!std::filesystem::exists(kShared / "scenes")) {
        GTEST_SKIP() << "shared scenes not present: " << kShared / "scenes";
    }
    const auto cards = list_cards(default_cards_dir());
    EXPECT_GE(cards.size(), 12u);
    for (const auto& card_path : cards) {
        const SceneCard card = read_scene_card(card_path);
        if (card.model && !std::filesystem::exists(*card.model)) {
            ADD_FAILURE() << card_path << ": model missing: " << *card.model;
            continue;
        }
        const Scene s = load_scene(card);
        EXPECT_FALSE(s.views.empty()) << card_path;
        EXPECT_GT(s.triangles.size(), 0u) << card_path;
    }
}

} // namespace
} // namespace ssao
