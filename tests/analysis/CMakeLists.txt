# The analyses on builders' parts, the fixtures and the corpus (read with the STEP
# importer). The complexity report's determinism and the measures `analyze` shares are
# checked through the CLI's command library, which writes the report's JSON.
brepscope_test(analysis_tests
  SOURCES
    test_base_metrics.cpp
    test_base_metrics_corpus.cpp
    test_base_metrics_fixtures.cpp
    test_complexity_combination.cpp
    test_complexity_report_corpus.cpp
    test_cyclic_faces.cpp
    test_face_measures.cpp
    test_negative_fixtures.cpp
    test_negative_metrics.cpp
    test_rotation_match.cpp
    test_sector.cpp
    test_sweep_detection.cpp
    test_symmetry.cpp
    test_symmetry_corpus.cpp
    test_symmetry_fixtures.cpp
    test_topology_view.cpp
  LIBS brepscope_analysis brepscope_step brepscope_fixtures brepscope_cli_commands)
# White-box tests of pieces the library keeps internal (analysis/src/<domain>/*.hpp).
target_include_directories(analysis_tests PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)
