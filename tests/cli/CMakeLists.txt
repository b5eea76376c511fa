# The `brepscope` commands, run in process from the CLI's command library (the objects the
# executable runs): output, JSON keys, exit codes and bad arguments, on fixtures and on
# hand-written or damaged files. `batch` starts the built brepscope as its workers.
brepscope_test(cli_tests
  SOURCES
    test_assembly.cpp
    test_batch.cpp
    test_check.cpp
    test_complexity.cpp
    test_convert.cpp
    test_exit_codes.cpp
    test_query.cpp
    test_sector.cpp
    test_symmetry.cpp
    test_tessellate.cpp
  LIBS brepscope_cli_commands brepscope_fixtures nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE BREPSCOPE_EXE="$<TARGET_FILE:brepscope>")
add_dependencies(cli_tests brepscope)

# The CLI's heap reserve, in a binary of its own: it changes how the process allocates.
brepscope_test(cli_heap_tests
  SOURCES test_heap.cpp
  LIBS brepscope_cli_commands)
