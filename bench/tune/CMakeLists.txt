# `ssaobench tune` (issue 17): each method's parameters searched by NLopt's
# BOBYQA (libnlopt-dev, through pkg-config) against the reference, with a
# closed-form calibration, leave one scene out.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

add_library(ssao_tune STATIC search.cpp calibration.cpp objective.cpp cross_validation.cpp)
target_include_directories(ssao_tune PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ssao_tune
  PUBLIC ssao_renderer ssao_scene nlohmann_json::nlohmann_json
  PRIVATE ssao_metrics
  PRIVATE PkgConfig::NLOPT ssaobench_warnings)
# Its tests: tests/tune/.
