# The Embree path tracer that renders ambient-occlusion references.
add_library(ssao_reference STATIC
  ao_reference.cpp embree_scene.cpp reference_cache.cpp system_info.cpp)
target_include_directories(ssao_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No errno from sqrt: lets the direction loops vectorize (results are unchanged).
target_compile_options(ssao_reference PRIVATE -fno-math-errno)
add_dependencies(ssao_reference ssaobench_version)
target_include_directories(ssao_reference PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(ssao_reference
  PUBLIC ssao_scene embree TBB::tbb
  PRIVATE ssaobench_warnings PkgConfig::XXHASH)
