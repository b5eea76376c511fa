find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One Catch2 main for every test executable, compiled once.
add_library(brepscope_catch_main STATIC catch_main.cpp)
target_link_libraries(brepscope_catch_main PUBLIC Catch2::Catch2)

# brepscope_test(<name> SOURCES ... LIBS ...): a Catch2 executable whose test cases are
# registered with CTest one by one.
function(brepscope_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE brepscope_catch_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  # Where tests find the source tree (and ../shared/corpus) when run outside CTest.
  target_compile_definitions(${name} PRIVATE BREPSCOPE_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  brepscope_set_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: "
                       PROPERTIES ENVIRONMENT "BREPSCOPE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(kernel)
add_subdirectory(topology)
add_subdirectory(step)
add_subdirectory(import)
add_subdirectory(analysis)
add_subdirectory(cli)
add_subdirectory(measures)
add_subdirectory(bench)
add_subdirectory(install)
add_subdirectory(fuzz)
add_subdirectory(report)
add_subdirectory(golden)
if(TARGET brepscope_fixtures)
  add_subdirectory(fixtures)
endif()
