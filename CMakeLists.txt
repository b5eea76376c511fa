cmake_minimum_required(VERSION 3.25)
project(brepscope VERSION 0.1.0 DESCRIPTION "B-Rep kernel, STEP reader and meshing analyses"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(BREPSCOPE_WERROR "Treat compiler warnings as errors" OFF)
option(BREPSCOPE_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
option(BREPSCOPE_BUILD_BENCH "Build the Google Benchmark suite" ${PROJECT_IS_TOP_LEVEL})
option(BREPSCOPE_BUILD_CLI "Build the brepscope command" ON)
option(BREPSCOPE_BUILD_FIXTURES "Build the fixture generator" ${PROJECT_IS_TOP_LEVEL})
option(BREPSCOPE_BUILD_EXAMPLES "Build the library's example (examples/)" ${PROJECT_IS_TOP_LEVEL})
option(BREPSCOPE_PYTHON "Build the Python module (pybind11) and its pytest suite" OFF)
option(BREPSCOPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BREPSCOPE_LIBFUZZER
       "Build the pipeline fuzz target for libFuzzer (clang: every library instrumented)" OFF)

find_program(BREPSCOPE_CCACHE ccache)
if(BREPSCOPE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${BREPSCOPE_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BrepscopeWarnings)
include(BrepscopeLibrary)

if(BREPSCOPE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(BREPSCOPE_LIBFUZZER)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

include(GNUInstallDirs)

add_subdirectory(kernel)
add_subdirectory(step)
add_subdirectory(analysis)
if(BREPSCOPE_BUILD_CLI)
  # JSON read back (batch's records), for the CLI and its tests only.
  find_package(nlohmann_json 3.11 REQUIRED)
  add_subdirectory(cli)
endif()
if(BREPSCOPE_BUILD_FIXTURES)
  add_subdirectory(fixtures)
endif()
if(BREPSCOPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(BREPSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BREPSCOPE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(BREPSCOPE_PYTHON)
  if(NOT BREPSCOPE_BUILD_CLI)
    message(FATAL_ERROR "BREPSCOPE_PYTHON needs BREPSCOPE_BUILD_CLI (the module wraps its commands)")
  endif()
  add_subdirectory(python)
endif()

include(BrepscopeInstall)
