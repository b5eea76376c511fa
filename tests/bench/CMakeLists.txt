# The benchmark programs' own helpers (compiled from bench/ so that the test builds whether or
# not the benchmarks are).
brepscope_test(bench_support_test
               SOURCES test_plot.cpp ${PROJECT_SOURCE_DIR}/bench/svg_plot.cpp)
target_include_directories(bench_support_test PRIVATE ${PROJECT_SOURCE_DIR}/bench)

# The closed forms that decide the library corpus's disagreements (bench/closed_form_area.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME closed_form_area_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_closed_form_area.py)
endif()
