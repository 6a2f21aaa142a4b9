# libFuzzer harnesses for the readers of files users bring (issue 14): glTF,
# OBJ, scene cards and compare's EXR input. Each is registered twice with
# CTest: `fuzz.NAME.replay` runs every file of corpus/NAME (the seeds) and of
# results/reliability/fuzz-corpus/NAME (what the 15-minute runs found) once, and
# `fuzz.NAME.run` then fuzzes for a fixed number of inputs with a fixed seed,
# so that CI is repeatable on a loaded machine (run_fuzzer.sh).
set(SSAOBENCH_FUZZ_RUNS 20000 CACHE STRING "Inputs each harness tries in the CTest run")
set(SSAOBENCH_FUZZ_SEED 1 CACHE STRING "libFuzzer's -seed for the CTest run")

foreach(name gltf obj card exr_compare)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ssao_scene ssaobench_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(found ${PROJECT_SOURCE_DIR}/results/reliability/fuzz-corpus/${name})
  add_test(NAME fuzz.${name}.replay
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh replay $<TARGET_FILE:fuzz_${name}> ${corpus} ${found})
  add_test(NAME fuzz.${name}.run
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh run $<TARGET_FILE:fuzz_${name}> ${corpus}
                   ${SSAOBENCH_FUZZ_RUNS} ${SSAOBENCH_FUZZ_SEED} ${found})
endforeach()
target_link_libraries(fuzz_exr_compare PRIVATE ssao_metrics TBB::tbb)
# The metric kernels are run on every input that reads, but the readers are
# what is fuzzed: their filters keep ASan and UBSan but lose the coverage
# instrumentation, which made a 16 x 16 image cost 60 ms.
set_source_files_properties(flip.cpp vdp_style.cpp ssim.cpp bootstrap.cpp
  DIRECTORY ${PROJECT_SOURCE_DIR}/bench/metrics
  PROPERTIES COMPILE_OPTIONS -fno-sanitize=fuzzer-no-link)
