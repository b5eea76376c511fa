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
# Fallback for running the executable outside CTest (CTest sets BREPSCOPE_SOURCE_DIR).
target_compile_definitions(step_tests PRIVATE BREPSCOPE_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
