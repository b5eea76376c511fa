brepscope_test(analysis_tests
  SOURCES
    test_complexity_combination.cpp
    test_negative_metrics.cpp
    test_rotation_match.cpp
    test_topology_view.cpp
  LIBS brepscope_analysis)
