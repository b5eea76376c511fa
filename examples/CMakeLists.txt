# The library's worked example (README.md, "Using the library"): the public API only, built
# against the in-tree targets here and against the installed package by tests/install.
add_executable(brepscope_analyze_part analyze_part.cpp)
target_link_libraries(brepscope_analyze_part PRIVATE brepscope::step brepscope::analysis)
set_target_properties(brepscope_analyze_part PROPERTIES OUTPUT_NAME analyze_part)
brepscope_set_warnings(brepscope_analyze_part)

if(BREPSCOPE_BUILD_TESTS)
  # Its whole output on two fixtures with cyclic groups, as `brepscope analyze` reports them.
  string(REPEAT "solid 0: cyclic group of 9 faces, step 40 deg, full circle\n" 5 hub_groups)
  set(expected_bossed_hub_9 "^solid 0: C 0\\.411705 \\(easy\\)\n${hub_groups}$")
  set(expected_flange_7
      "^solid 0: C 1 \\(sweepable\\)\nsolid 0: cyclic group of 7 faces, step 51\\.4286 deg, full circle\n$")
  foreach(part bossed_hub_9 flange_7)
    add_test(NAME "example: analyze_part ${part}.step"
             COMMAND brepscope_analyze_part ${PROJECT_SOURCE_DIR}/fixtures/step/${part}.step)
    set_tests_properties("example: analyze_part ${part}.step" PROPERTIES
                         PASS_REGULAR_EXPRESSION "${expected_${part}}")
  endforeach()
endif()
