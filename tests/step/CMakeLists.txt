brepscope_test(step_tests SOURCES test_schema.cpp LIBS brepscope_step)
