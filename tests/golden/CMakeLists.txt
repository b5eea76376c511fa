# Golden results (README.md here): one CTest per golden file runs `brepscope analyze` on its
# STEP file and compares the JSON key by key with the reviewed golden. Corpus cases skip when
# ../shared/corpus is absent; fixture cases always run. scripts/update-golden regenerates.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND OR NOT TARGET brepscope)
  return()
endif()

set(golden_py ${CMAKE_CURRENT_SOURCE_DIR}/golden.py)
add_test(NAME "golden: every fixture and corpus file has a golden"
         COMMAND ${Python3_EXECUTABLE} ${golden_py} coverage)
set_tests_properties("golden: every fixture and corpus file has a golden" PROPERTIES
                     ENVIRONMENT "BREPSCOPE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# The results must not depend on the thread count: every file again on two threads, against
# the same goldens (written from one thread); nothing is written.
add_test(NAME "golden: two threads give the goldens"
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/update-golden
                 --exe $<TARGET_FILE:brepscope> --threads 2)
set_tests_properties("golden: two threads give the goldens" PROPERTIES
                     ENVIRONMENT "BREPSCOPE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                     TIMEOUT 300 LABELS golden)

foreach(set fixtures corpus)
  file(GLOB goldens CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${set}/*.json)
  foreach(g ${goldens})
    get_filename_component(json_name ${g} NAME)
    string(REGEX REPLACE "\\.json$" "" name ${json_name})
    set(test "golden: ${set}/${name}")
    add_test(NAME ${test}
             COMMAND ${Python3_EXECUTABLE} ${golden_py} check --exe $<TARGET_FILE:brepscope>
                     ${set}/${name})
    set_tests_properties(${test} PROPERTIES
                         ENVIRONMENT "BREPSCOPE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                         SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS golden)
  endforeach()
endforeach()
