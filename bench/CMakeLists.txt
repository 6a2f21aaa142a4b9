# The ssaobench command (the driver) and its performance programs.
add_executable(ssaobench main.cpp progress.cpp cmd_scenes.cpp cmd_reference.cpp cmd_render.cpp
                         cmd_compare.cpp)
target_link_libraries(ssaobench PRIVATE ssao_reference ssao_renderer ssao_metrics ssao_scene
                                        CLI11::CLI11 ssaobench_warnings)

add_subdirectory(metrics)

if(SSAOBENCH_BUILD_PERF)
  add_subdirectory(perf)
endif()
