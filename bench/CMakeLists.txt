# The ssaobench command (the driver) and its performance programs.
# The renderer-only build (scenes, render, methods and `sweep --render-only`:
# no Embree or TBB) has these; the full build adds the rest.
set(SSAOBENCH_DRIVER_SOURCES main.cpp progress.cpp cmd_scenes.cpp cmd_render.cpp cmd_methods.cpp
    render_outputs.cpp sweep_csv.cpp sweep_tuned.cpp sweep_render.cpp sweep_folder.cpp cmd_sweep.cpp)
if(SSAOBENCH_RENDERER_ONLY)
  add_executable(ssaobench ${SSAOBENCH_DRIVER_SOURCES})
  target_compile_definitions(ssaobench PRIVATE SSAOBENCH_RENDERER_ONLY)
  target_link_libraries(ssaobench PRIVATE ssao_renderer ssao_reference_files ssao_scene
                                          CLI11::CLI11 ssaobench_warnings)
else()
  add_executable(ssaobench ${SSAOBENCH_DRIVER_SOURCES}
                           cmd_reference.cpp cmd_oracle.cpp reference_source.cpp reference_options.cpp
                           cmd_compare.cpp sweep_score.cpp cmd_score.cpp cmd_check.cpp analyze.cpp
                           error_budget.cpp cmd_analyze.cpp cmd_reproduce.cpp cmd_tune.cpp
                           sweep_merge.cpp cmd_merge.cpp)
  target_link_libraries(ssaobench PRIVATE ssao_reference ssao_renderer ssao_metrics ssao_tune
                                          ssao_scene CLI11::CLI11 ssaobench_warnings)
  target_compile_definitions(ssaobench PRIVATE SSAOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_subdirectory(metrics)
  add_subdirectory(tune)
endif()

if(SSAOBENCH_BUILD_PERF)
  add_subdirectory(perf)
endif()
