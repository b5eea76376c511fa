brepscope_test(analysis_tests
  SOURCES
    test_complexity_combination.cpp
    test_negative_metrics.cpp
    test_rotation_match.cpp
    test_topology_view.cpp
  LIBS brepscope_analysis brepscope_fixtures)

# Base metrics of the meshing-complexity paper: builders' parts, fixtures and the
# corpus (read with the STEP importer).
brepscope_test(base_metrics_tests
  SOURCES
    test_base_metrics.cpp
    test_base_metrics_corpus.cpp
    test_base_metrics_fixtures.cpp
    test_sweep_detection.cpp
  LIBS brepscope_analysis brepscope_step brepscope_fixtures)

# The complexity report on the fixtures and the corpus, and the measures the analyses of
# `analyze` share (the CLI's command library writes the report's JSON).
brepscope_test(cli_complexity_tests
  SOURCES
    test_complexity_report_corpus.cpp
    test_face_measures.cpp
    test_negative_fixtures.cpp
  LIBS brepscope_cli_commands brepscope_fixtures nlohmann_json::nlohmann_json)

# Cyclic symmetry: builder-made parts, and every corpus solid with a proposed axis.
brepscope_test(symmetry_tests
  SOURCES
    test_cyclic_faces.cpp
    test_symmetry.cpp
    test_symmetry_corpus.cpp
    test_symmetry_fixtures.cpp
    test_sector.cpp
  LIBS brepscope_cli_commands brepscope_fixtures nlohmann_json::nlohmann_json)
