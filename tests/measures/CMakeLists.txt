brepscope_test(measures_tests
  SOURCES
    test_mass_properties.cpp
    test_tessellation.cpp
  LIBS brepscope_analysis)
