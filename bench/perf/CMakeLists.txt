# Performance programs: they print figures measured in one run; they are not
# tests. Results are committed under results/perf/.
add_executable(reference_rays reference_rays.cpp)
target_link_libraries(reference_rays PRIVATE ssao_reference ssao_scene CLI11::CLI11 ssaobench_warnings)
