# `ssaobench tune` (issue 17): each method's parameters searched by NLopt's
# BOBYQA (libnlopt-dev, through pkg-config) against the reference, with a
# closed-form calibration, leave one scene out.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

add_library(ssao_tune STATIC search.cpp calibration.cpp objective.cpp cross_validation.cpp)
target_include_directories(ssao_tune PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ssao_tune
  PUBLIC ssao_renderer ssao_scene nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::NLOPT ssaobench_warnings)

if(SSAOBENCH_BUILD_TESTS)
  add_executable(ssao_tune_tests test_tune.cpp)
  target_link_libraries(ssao_tune_tests PRIVATE ssao_tune ssao_reference GTest::gtest_main
                                                ssaobench_warnings)
  target_compile_definitions(ssao_tune_tests PRIVATE SSAOBENCH_BINARY="$<TARGET_FILE:ssaobench>")
  add_dependencies(ssao_tune_tests ssaobench)
  gtest_discover_tests(ssao_tune_tests DISCOVERY_TIMEOUT 60)
endif()
