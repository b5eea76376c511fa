brepscope_test(import_tests SOURCES import_entities_test.cpp import_assembly_test.cpp import_corpus_test.cpp
               export_roundtrip_test.cpp native_file_test.cpp pcurve_import_test.cpp
               query_files_test.cpp
               LIBS brepscope_step)
