# The benchmark programs' own helpers (compiled from bench/ so that the test builds whether or
# not the benchmarks are).
brepscope_test(bench_tests
               SOURCES test_plot.cpp ${PROJECT_SOURCE_DIR}/bench/svg_plot.cpp)
target_include_directories(bench_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)

# The closed forms that decide the library corpus's disagreements (bench/closed_form_area.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME closed_form_area_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_closed_form_area.py)
  # And the rules that classify each disagreement (bench/library_corpus.py).
  add_test(NAME library_corpus_classes_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_library_corpus.py)
endif()

# The quadrature's error bounds hold on every fixture: each face against a far finer
# integration (bench/quadrature_check.cpp; it exits 1 on a face whose bound is broken). The
# bench's program when the benchmarks are built, else the same source built here.
if(TARGET brepscope_quadrature_check)
  set(brepscope_quadrature_check brepscope_quadrature_check)
else()
  add_executable(quadrature_bounds_check ${PROJECT_SOURCE_DIR}/bench/quadrature_check.cpp)
  target_link_libraries(quadrature_bounds_check PRIVATE brepscope_step brepscope_analysis)
  brepscope_set_warnings(quadrature_bounds_check)
  set(brepscope_quadrature_check quadrature_bounds_check)
endif()
file(GLOB brepscope_fixture_steps CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fixtures/step/*.step)
add_test(NAME quadrature_bounds_fixtures
         COMMAND ${brepscope_quadrature_check} ${brepscope_fixture_steps})
