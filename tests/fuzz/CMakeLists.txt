# Fuzzing past the parser: a structure-aware target that edits fixtures' entity graphs and
# runs import, the validator, the measures and both analyses on what imports.
# fuzz_pipeline_run is the target without libFuzzer (any compiler): the bounded run below,
# and the replay of saved inputs. With BREPSCOPE_LIBFUZZER (a clang build: see
# tests/fuzz/README.md) the same target is built for libFuzzer too.
add_library(brepscope_fuzz_pipeline STATIC entity_graph_mutator.cpp fuzz_pipeline.cpp)
target_link_libraries(brepscope_fuzz_pipeline PUBLIC brepscope_analysis brepscope_step)
target_compile_definitions(brepscope_fuzz_pipeline
                           PUBLIC BREPSCOPE_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/fixtures/step")
brepscope_set_warnings(brepscope_fuzz_pipeline)

add_executable(fuzz_pipeline_run fuzz_pipeline_run.cpp)
target_link_libraries(fuzz_pipeline_run PRIVATE brepscope_fuzz_pipeline)
brepscope_set_warnings(fuzz_pipeline_run)

set(BREPSCOPE_PIPELINE_FUZZ_RUNS 10000 CACHE STRING "Inputs of the bounded pipeline fuzz CTest")
set(BREPSCOPE_PIPELINE_FUZZ_SECONDS 25 CACHE STRING "Time cap of the bounded pipeline fuzz CTest")
add_test(NAME "pipeline_fuzz: bounded run"
         COMMAND fuzz_pipeline_run --runs ${BREPSCOPE_PIPELINE_FUZZ_RUNS}
                 --seconds ${BREPSCOPE_PIPELINE_FUZZ_SECONDS})
set_tests_properties("pipeline_fuzz: bounded run" PROPERTIES TIMEOUT 120)
file(GLOB reproducers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reproducers/*)
if(reproducers)
  add_test(NAME "pipeline_fuzz: reproducers" COMMAND fuzz_pipeline_run ${reproducers})
endif()

if(BREPSCOPE_LIBFUZZER)
  add_executable(fuzz_pipeline fuzz_pipeline_libfuzzer.cpp)
  target_link_libraries(fuzz_pipeline PRIVATE brepscope_fuzz_pipeline)
  target_link_options(fuzz_pipeline PRIVATE -fsanitize=fuzzer)
endif()

# The native file loader (docs/native-format.md): fuzz_native_run is the bounded run of the
# test suite and the replay of saved inputs; with BREPSCOPE_LIBFUZZER, fuzz_native is the
# libFuzzer target (seeds: fuzz_native_run --write-seeds DIR).
add_library(brepscope_fuzz_native STATIC fuzz_native.cpp)
target_link_libraries(brepscope_fuzz_native PUBLIC brepscope_step)
target_include_directories(brepscope_fuzz_native PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(brepscope_fuzz_native
                           PUBLIC BREPSCOPE_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/fixtures/step")
brepscope_set_warnings(brepscope_fuzz_native)
add_executable(fuzz_native_run fuzz_native_run.cpp)
target_link_libraries(fuzz_native_run PRIVATE brepscope_fuzz_native)
brepscope_set_warnings(fuzz_native_run)
set(BREPSCOPE_NATIVE_FUZZ_RUNS 20000 CACHE STRING "Inputs of the bounded native fuzz CTest")
set(BREPSCOPE_NATIVE_FUZZ_SECONDS 20 CACHE STRING "Time cap of the bounded native fuzz CTest")
add_test(NAME "native_fuzz: bounded run"
         COMMAND fuzz_native_run --runs ${BREPSCOPE_NATIVE_FUZZ_RUNS}
                 --seconds ${BREPSCOPE_NATIVE_FUZZ_SECONDS})
set_tests_properties("native_fuzz: bounded run" PROPERTIES TIMEOUT 120)
file(GLOB native_reproducers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/native_reproducers/*)
if(native_reproducers)
  add_test(NAME "native_fuzz: reproducers" COMMAND fuzz_native_run ${native_reproducers})
endif()
if(BREPSCOPE_LIBFUZZER)
  add_executable(fuzz_native fuzz_native_libfuzzer.cpp)
  target_link_libraries(fuzz_native PRIVATE brepscope_fuzz_native)
  target_link_options(fuzz_native PRIVATE -fsanitize=fuzzer)
endif()
