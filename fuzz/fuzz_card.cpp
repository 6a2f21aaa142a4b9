// libFuzzer harness for scene cards: read_scene_card, then what every command
// does next (load_scene: the built-in generator or the model, the transform,
// the precision check; a Camera for each view). A model the card names is
// looked up beside it and is absent; built-ins are generated.
#include "fuzz/scene_checks.h"
#include "scenes/camera.h"
#include "scenes/scene_card.h"
#include "scenes/scene_library.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = ssao::fuzz::write_input(data, size, "card.json");
    ssao::fuzz::expect_result_or_input_error([&] {
        const ssao::SceneCard card = ssao::read_scene_card(path);
        const ssao::Scene scene = ssao::load_scene(card);
        ssao::fuzz::check_scene(scene);
        ssao::fuzz::require(ssao::fuzz::finite(scene.ao_radius_world) && scene.ao_radius_world > 0,
                            "a card's AO radius that is not finite and positive");
        for (const ssao::View& view : scene.views) {
            const ssao::Camera camera(view, scene.resolution.x, scene.resolution.y);
            const glm::dvec3 d = camera.pixel_center_direction(0, 0);
            ssao::fuzz::require(ssao::fuzz::finite(d.x) && ssao::fuzz::finite(d.y) &&
                                    ssao::fuzz::finite(d.z),
                                "a camera ray that is not finite");
        }
    });
    return 0;
}
