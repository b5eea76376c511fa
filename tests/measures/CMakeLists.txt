brepscope_test(measures_tests
  SOURCES
    test_mass_properties.cpp
  LIBS brepscope_analysis)
