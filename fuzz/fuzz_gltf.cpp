// libFuzzer harness for the glTF 2.0 reader (load_gltf: tinygltf, then our
// conversion): the input is a .glb when it starts with the binary magic,
// otherwise a .gltf. Referenced files are looked up beside it and are absent,
// so external buffers and images take their error paths; embedded ones
// (data: URIs, the GLB chunk) are read.
#include <cstring>

#include "fuzz/scene_checks.h"
#include "scenes/loaders/model_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const auto path = ssao::fuzz::write_input(data, size, binary ? "input.glb" : "input.gltf");
    ssao::fuzz::expect_result_or_input_error(
        [&] { ssao::fuzz::check_scene(ssao::load_gltf(path)); });
    return 0;
}
