# Image metrics (issue 4): RMSE with reference-noise correction, bias and
# variance, SSIM, LDR-/HDR-FLIP and the VDP-style detection map, plus the
# scoring of one pair that `ssaobench compare` and the driver share.
# Images other than EXR are decoded by stb_image (libstb-dev), as the FLIP
# tool decodes them; OpenImageIO's 250 libraries cost every process 0.4 s.

add_library(ssao_metrics STATIC
  metric_image.cpp image_io.cpp colour_map.cpp picture.cpp line_ops.cpp
  rmse.cpp bootstrap.cpp bias_variance.cpp ssim.cpp flip.cpp vdp_style.cpp compare.cpp)
target_include_directories(ssao_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(ssao_metrics SYSTEM PRIVATE ${STB_INCLUDE_DIR})
# The colour tables (magma, viridis) are read from ../shared at run time; they
# are not part of the project.
target_compile_definitions(ssao_metrics PRIVATE
  SSAOBENCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
target_link_libraries(ssao_metrics
  PUBLIC ssao_scene
  PRIVATE ${STB_LIBRARY} TBB::tbb ssaobench_warnings)

if(SSAOBENCH_BUILD_TESTS)
  add_executable(ssao_metrics_tests
    test_rmse.cpp test_bootstrap.cpp test_bias_variance.cpp test_ssim.cpp test_flip.cpp test_vdp_style.cpp
    test_compare.cpp test_reference_memo.cpp)
  target_link_libraries(ssao_metrics_tests PRIVATE ssao_metrics ssao_scene GTest::gtest_main
                                                   ssaobench_warnings)
  target_compile_definitions(ssao_metrics_tests PRIVATE
    SSAOBENCH_BINARY="$<TARGET_FILE:ssaobench>"
    SSAOBENCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  add_dependencies(ssao_metrics_tests ssaobench)
  gtest_discover_tests(ssao_metrics_tests DISCOVERY_TIMEOUT 60)
endif()
