brepscope_test(step_tests
  SOURCES
    test_corpus.cpp
    test_diagnostics.cpp
    test_hostile.cpp
    test_schema.cpp
    test_strings.cpp
    test_structure.cpp
    test_values.cpp
    test_writer_and_cycles.cpp
  LIBS brepscope_step)

# ---- Fuzzing: a libFuzzer target built with clang (the project's compiler may be GCC).
# step_fuzz_seeds writes the seed corpus; the step_fuzz test runs a bounded campaign.
add_executable(step_fuzz_seeds fuzz_seeds.cpp)
brepscope_set_warnings(step_fuzz_seeds)
set(fuzz_seed_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz_seeds)
set(fuzz_work_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz_work)
add_test(NAME "step_fuzz: write seed corpus" COMMAND step_fuzz_seeds ${fuzz_seed_dir})
set_tests_properties("step_fuzz: write seed corpus" PROPERTIES FIXTURES_SETUP step_fuzz_seeds)

set(BREPSCOPE_FUZZ_RUNS 300000 CACHE STRING "Executions of the bounded step_fuzz CTest")
set(BREPSCOPE_FUZZ_SECONDS 25 CACHE STRING "Time cap of the bounded step_fuzz CTest")

find_program(BREPSCOPE_FUZZ_CXX NAMES clang++-14 clang++)
if(BREPSCOPE_FUZZ_CXX AND NOT DEFINED BREPSCOPE_FUZZ_USABLE)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
  file(WRITE ${probe} "#include <cstdint>\n#include <cstddef>\nextern \"C\" int "
                      "LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${BREPSCOPE_FUZZ_CXX} -std=c++20 -fsanitize=fuzzer,address,undefined
                          ${probe} -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                  RESULT_VARIABLE probe_rc OUTPUT_QUIET ERROR_QUIET)
  if(probe_rc EQUAL 0)
    set(BREPSCOPE_FUZZ_USABLE ON CACHE BOOL "clang++ can build libFuzzer targets")
  else()
    set(BREPSCOPE_FUZZ_USABLE OFF CACHE BOOL "clang++ can build libFuzzer targets")
  endif()
endif()

if(BREPSCOPE_FUZZ_CXX AND BREPSCOPE_FUZZ_USABLE)
  # The reader and its parser (src/parse/); not import/, export/ or native/.
  file(GLOB step_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/step/src/*.cpp
                                           ${PROJECT_SOURCE_DIR}/step/src/parse/*.cpp)
  file(GLOB_RECURSE step_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/step/include/*.hpp
                                                    ${PROJECT_SOURCE_DIR}/step/src/*.hpp)
  set(fuzz_flags -std=c++20 -O1 -g -fno-omit-frame-pointer
                 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                 -I${PROJECT_SOURCE_DIR}/step/include)
  set(fuzz_objects)
  foreach(src IN LISTS step_sources ITEMS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_part21.cpp)
    get_filename_component(stem ${src} NAME_WE)
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/fuzz_objects/${stem}.o)
    add_custom_command(OUTPUT ${obj}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/fuzz_objects
      COMMAND ${BREPSCOPE_FUZZ_CXX} ${fuzz_flags} -c ${src} -o ${obj}
      DEPENDS ${src} ${step_headers}
      COMMENT "clang (libFuzzer) ${stem}.cpp" VERBATIM)
    list(APPEND fuzz_objects ${obj})
  endforeach()
  set(fuzz_exe ${CMAKE_CURRENT_BINARY_DIR}/step_fuzz_part21)
  add_custom_command(OUTPUT ${fuzz_exe}
    COMMAND ${BREPSCOPE_FUZZ_CXX} -fsanitize=fuzzer,address,undefined ${fuzz_objects}
            -o ${fuzz_exe}
    DEPENDS ${fuzz_objects}
    COMMENT "Linking the libFuzzer target step_fuzz_part21" VERBATIM)
  add_custom_target(step_fuzzer ALL DEPENDS ${fuzz_exe})
  add_dependencies(step_tests step_fuzzer step_fuzz_seeds)
  add_test(NAME "step_fuzz: prepare work directory"
           COMMAND ${CMAKE_COMMAND} -E make_directory ${fuzz_work_dir})
  add_test(NAME "step_fuzz: libFuzzer"
           COMMAND ${fuzz_exe} -runs=${BREPSCOPE_FUZZ_RUNS}
                   -max_total_time=${BREPSCOPE_FUZZ_SECONDS} -max_len=4096 -timeout=10
                   -rss_limit_mb=2048 -dict=${CMAKE_CURRENT_SOURCE_DIR}/part21.dict
                   -print_final_stats=1 ${fuzz_work_dir} ${fuzz_seed_dir})
  set_tests_properties("step_fuzz: prepare work directory" PROPERTIES
                       FIXTURES_SETUP step_fuzz_work)
  set_tests_properties("step_fuzz: libFuzzer" PROPERTIES
                       FIXTURES_REQUIRED "step_fuzz_seeds;step_fuzz_work"
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1"
                       TIMEOUT 120)
else()
  add_dependencies(step_tests step_fuzz_seeds)
  add_test(NAME "step_fuzz: libFuzzer"
           COMMAND ${CMAKE_COMMAND} -E echo
                   "SKIP: clang++ with libFuzzer (clang-14, libclang-rt-14-dev) not available")
  set_tests_properties("step_fuzz: libFuzzer" PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")
endif()
