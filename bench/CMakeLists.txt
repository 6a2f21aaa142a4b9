# The ssaobench command (the driver) and its performance programs.
if(SSAOBENCH_RENDERER_ONLY)
  # scenes, render, methods and `sweep --render-only`: no Embree, TBB or OpenImageIO.
  add_executable(ssaobench main.cpp progress.cpp cmd_scenes.cpp cmd_render.cpp cmd_methods.cpp
                           render_outputs.cpp sweep_csv.cpp sweep_render.cpp sweep_folder.cpp cmd_sweep.cpp)
  target_compile_definitions(ssaobench PRIVATE SSAOBENCH_RENDERER_ONLY)
  target_link_libraries(ssaobench PRIVATE ssao_renderer ssao_reference_files ssao_scene
                                          CLI11::CLI11 ssaobench_warnings)
else()
  add_executable(ssaobench main.cpp progress.cpp cmd_scenes.cpp cmd_reference.cpp cmd_oracle.cpp cmd_render.cpp
                           cmd_methods.cpp render_outputs.cpp reference_source.cpp reference_options.cpp
                           cmd_compare.cpp sweep_csv.cpp sweep_render.cpp sweep_folder.cpp sweep_score.cpp
                           cmd_sweep.cpp cmd_score.cpp cmd_check.cpp analyze.cpp error_budget.cpp
                           cmd_analyze.cpp cmd_reproduce.cpp)
  target_link_libraries(ssaobench PRIVATE ssao_reference ssao_renderer ssao_metrics ssao_scene
                                          CLI11::CLI11 ssaobench_warnings)
  target_compile_definitions(ssaobench PRIVATE SSAOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_subdirectory(metrics)
endif()

if(SSAOBENCH_BUILD_PERF)
  add_subdirectory(perf)
endif()
