// libFuzzer harness for the Wavefront OBJ reader (load_obj: our pre-scan,
// tinyobjloader, then our conversion). A material library named by the input
// is looked up beside it; `fuzz.mtl` is written there from the input's tail
// after a line "#mtl" when there is one, so that MTL parsing is reached too.
#include <string_view>

#include "fuzz/scene_checks.h"
#include "scenes/loaders/model_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const std::size_t split = text.find("\n#mtl\n");
    const std::size_t obj_size = split == std::string_view::npos ? size : split + 1;
    if (split != std::string_view::npos) {
        const std::size_t mtl_start = split + 6;
        ssao::fuzz::write_input(data + mtl_start, size - mtl_start, "fuzz.mtl");
    } else {
        ssao::fuzz::write_input(data, 0, "fuzz.mtl");
    }
    const auto path = ssao::fuzz::write_input(data, obj_size, "input.obj");
    ssao::fuzz::expect_result_or_input_error(
        [&] { ssao::fuzz::check_scene(ssao::load_obj(path)); });
    return 0;
}
