# The Embree path tracer that renders ambient-occlusion references, and the
# part of it that needs no Embree (settings, cache keys, machine facts),
# which the renderer-only build uses to find references made elsewhere.
# The code that decides a reference's bits and an oracle's (their cache keys
# carry these hashes): the tracer, its sampler and settings, the camera, and
# this file's flags; the oracles besides.
set(TRACER_CODE ao_reference.cpp ao_reference.h ao_render.h embree_scene.cpp embree_scene.h
    sampler.h reference_settings.cpp reference_settings.h CMakeLists.txt
    ${PROJECT_SOURCE_DIR}/scenes/camera.cpp ${PROJECT_SOURCE_DIR}/scenes/camera.h)
list(TRANSFORM TRACER_CODE PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ REGEX "^[^/]")
file(GLOB ORACLE_CODE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oracles/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/oracles/*.h)
ssaobench_code_hash(tracer ${TRACER_CODE})
ssaobench_code_hash(oracles ${ORACLE_CODE})
add_library(ssao_reference_files STATIC reference_settings.cpp reference_cache.cpp system_info.cpp
  oracle_catalogue.cpp ${CODE_HASH_tracer_HEADER} ${CODE_HASH_oracles_HEADER})
target_include_directories(ssao_reference_files PUBLIC ${PROJECT_SOURCE_DIR})
add_dependencies(ssao_reference_files ssaobench_version)
target_include_directories(ssao_reference_files PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(ssao_reference_files PUBLIC ssao_scene PRIVATE ssaobench_warnings)
if(SSAOBENCH_RENDERER_ONLY)
  return()
endif()

add_library(ssao_reference STATIC ao_reference.cpp embree_scene.cpp embree_version.cpp
  oracles/oracle_registry.cpp oracles/onscreen.cpp oracles/depth_march.cpp
  oracles/layer_trace.cpp oracles/backface.cpp oracles/two_layer.cpp)
target_include_directories(ssao_reference PUBLIC ${PROJECT_SOURCE_DIR})
# No errno from sqrt: lets the direction loops vectorize (results are unchanged).
target_compile_options(ssao_reference PRIVATE -fno-math-errno)
target_link_libraries(ssao_reference
  PUBLIC ssao_reference_files ssao_scene embree TBB::tbb
  PRIVATE ssaobench_warnings PkgConfig::XXHASH)
