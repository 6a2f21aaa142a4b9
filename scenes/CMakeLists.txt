# Scene model, camera, loaders, cards and built-in scenes: the shared types
# every other part of ssaobench reads (no Embree, no GL); images are common/'s.
add_library(ssao_scene STATIC
  scene.cpp camera.cpp scene_card.cpp scene_library.cpp
  loaders/model_loader.cpp loaders/gltf_loader.cpp loaders/obj_loader.cpp
  builtin/mesh_builder.cpp builtin/builtin_scenes.cpp builtin/hard_cases.cpp
  builtin/orientation_cases.cpp)
target_include_directories(ssao_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(ssao_scene SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_compile_definitions(ssao_scene PRIVATE SSAOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ssao_scene
  PUBLIC ssao_common glm::glm nlohmann_json::nlohmann_json
  PRIVATE ssaobench_warnings TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader
          PkgConfig::XXHASH ${STB_LIBRARY})
