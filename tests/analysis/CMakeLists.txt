brepscope_test(analysis_tests
  SOURCES
    test_complexity_combination.cpp
    test_negative_metrics.cpp
    test_rotation_match.cpp
    test_topology_view.cpp
  LIBS brepscope_analysis brepscope_fixtures)
# White-box tests of pieces the library keeps internal (analysis/src/<domain>/*.hpp).
target_include_directories(analysis_tests PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)

# Base metrics of the meshing-complexity paper: builders' parts, fixtures and the
# corpus (read with the STEP importer).
brepscope_test(base_metrics_tests
  SOURCES
    test_base_metrics.cpp
    test_base_metrics_corpus.cpp
    test_base_metrics_fixtures.cpp
    test_sweep_detection.cpp
  LIBS brepscope_analysis brepscope_step brepscope_fixtures)
target_include_directories(base_metrics_tests PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)

# The complexity report on the fixtures and the corpus, and the complexity / analyze /
# tessellate commands (the CLI's command library).
brepscope_test(cli_complexity_tests
  SOURCES
    test_cli_assembly.cpp
    test_cli_check.cpp
    test_cli_complexity.cpp
    test_cli_convert.cpp
    test_cli_exit_codes.cpp
    test_cli_query.cpp
    test_cli_tessellate.cpp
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
    test_symmetry_cli.cpp
    test_sector.cpp
    test_sector_cli.cpp
  LIBS brepscope_cli_commands brepscope_fixtures nlohmann_json::nlohmann_json)
target_include_directories(symmetry_tests PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)

# The CLI's heap reserve, in a binary of its own: it changes how the process allocates.
brepscope_test(cli_heap_tests
  SOURCES test_cli_heap.cpp
  LIBS brepscope_cli_commands)

# `brepscope batch`: worker processes (the built brepscope), faults, shards and resume.
brepscope_test(cli_batch_tests
  SOURCES test_cli_batch.cpp
  LIBS brepscope_cli_commands nlohmann_json::nlohmann_json)
target_compile_definitions(cli_batch_tests PRIVATE BREPSCOPE_EXE="$<TARGET_FILE:brepscope>")
add_dependencies(cli_batch_tests brepscope)
