brepscope_test(import_tests
  SOURCES
    test_entities.cpp
    test_assembly.cpp
    test_corpus.cpp
    test_export_roundtrip.cpp
    test_native_file.cpp
    test_pcurves.cpp
    test_query_files.cpp
  LIBS brepscope_step brepscope_fixtures)
