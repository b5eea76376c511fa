# The benchmark programs' own helpers (compiled from bench/ so that the test builds whether or
# not the benchmarks are).
brepscope_test(bench_support_test
               SOURCES test_plot.cpp ${PROJECT_SOURCE_DIR}/bench/svg_plot.cpp)
target_include_directories(bench_support_test PRIVATE ${PROJECT_SOURCE_DIR}/bench)
