add_executable(ssaobench_tests
  test_camera.cpp test_sampler.cpp test_loaders.cpp test_cards.cpp test_reference.cpp
  test_cli.cpp test_shared_scenes.cpp test_renderer.cpp test_sweep.cpp
  test_hard_cases.cpp test_orientation.cpp test_oracles.cpp test_hemisphere_twin.cpp
  test_tuned_sweep.cpp test_method_files.cpp test_bad_options.cpp)
target_link_libraries(ssaobench_tests PRIVATE ssao_reference ssao_renderer ssao_scene GTest::gtest_main
                                              ssaobench_warnings)
target_compile_definitions(ssaobench_tests PRIVATE
  SSAOBENCH_BINARY="$<TARGET_FILE:ssaobench>"
  SSAOBENCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  SSAOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(ssaobench_tests ssaobench)
gtest_discover_tests(ssaobench_tests DISCOVERY_TIMEOUT 60)

# Rooted includes and the layering (tests/check_includes.py), and the
# checker's own planted violations.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Layering.IncludesAreRootedAndFollowTheLayers
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py ${PROJECT_SOURCE_DIR})
add_test(NAME Layering.TheCheckerFindsPlantedViolations
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py --selftest)

# The Snakemake workflow (workflow/): a tiny study equals one sweep, reruns do
# only what is missing, and the full study's dry run on the Slurm profile
# plans one job per shard. Debian's python3 (python3-yaml, with snakemake).
add_test(NAME Workflow.TinyStudyEqualsOneSweepAndTheFullStudyPlansOneJobPerShard
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/workflow/test_workflow.py $<TARGET_FILE:ssaobench>)

# scripts/scenes.py (the real scenes by checksum): check and fetch on a tiny
# manifest with a local mirror, and the project's scenes/manifest.json against
# the shared scenes (skipped, exit 77, when they are absent).
add_test(NAME Scripts.ScenesPyChecksAndFetchesByChecksum
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_scenes_script.py)
add_test(NAME Scripts.SceneManifestMatchesTheSharedScenes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_scenes_script.py
                 --shared ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(Scripts.SceneManifestMatchesTheSharedScenes PROPERTIES SKIP_RETURN_CODE 77)
# The report's teaser (scripts/report_teaser.py): what it pools, which methods
# lead within a budget, and no picture without an analysis.
add_test(NAME Scripts.TeaserPoolsScenesAndPicksTheLeadersWithinTheBudget
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_report_teaser.py)
set_tests_properties(Scripts.TeaserPoolsScenesAndPicksTheLeadersWithinTheBudget
                     PROPERTIES ENVIRONMENT MPLBACKEND=Agg)
# docs/methods.md is generated from the method files' headers: it must be current.
add_test(NAME Docs.MethodsPageIsCurrent
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/docs_methods.py
                 $<TARGET_FILE:ssaobench> --check)

# The other test binaries, a folder each (every test lives under tests/): the
# metrics', the tune's and the driver's own (registries, the folder layout).
add_subdirectory(metrics)
add_subdirectory(tune)
add_subdirectory(driver)
