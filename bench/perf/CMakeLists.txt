# Performance programs: they print figures measured in one run; they are not
# tests. Results are committed under results/perf/.
add_executable(ssao_speed ssao_speed.cpp)
target_link_libraries(ssao_speed PRIVATE ssao_renderer ssao_scene CLI11::CLI11 ssaobench_warnings)

if(NOT SSAOBENCH_RENDERER_ONLY)
  add_executable(reference_rays reference_rays.cpp)
  target_link_libraries(reference_rays PRIVATE ssao_reference ssao_scene CLI11::CLI11
                                               ssaobench_warnings)

  # The image metrics on a 512x512 pair (results/perf/metrics_speed.txt).
  add_executable(metrics_speed metrics_speed.cpp)
  target_link_libraries(metrics_speed PRIVATE ssao_metrics ssao_scene CLI11::CLI11
                                              ssaobench_warnings)
endif()
