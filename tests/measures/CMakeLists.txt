brepscope_test(measures_tests
  SOURCES
    test_mass_properties.cpp
    test_bspline_quadrature.cpp
    test_tessellation.cpp
    test_angles_distances.cpp
    test_corpus.cpp
    test_bad_angles_corpus.cpp
  LIBS brepscope_analysis brepscope_step brepscope_fixtures)
