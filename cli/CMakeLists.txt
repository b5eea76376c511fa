# The commands as a library, so the CLI tests link the same objects the executable runs.
add_library(brepscope_cli_commands STATIC analyze.cpp batch.cpp batch_record.cpp check.cpp
                                          complexity.cpp import_report.cpp info.cpp
                                          symmetry.cpp tessellate.cpp worker_pool.cpp)
target_include_directories(brepscope_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brepscope_cli_commands PUBLIC brepscope_kernel brepscope_step
                                                    brepscope_analysis)
target_link_libraries(brepscope_cli_commands PRIVATE nlohmann_json::nlohmann_json)
brepscope_set_warnings(brepscope_cli_commands)

add_executable(brepscope main.cpp demo.cpp)
target_link_libraries(brepscope PRIVATE brepscope_cli_commands)
brepscope_set_warnings(brepscope)
install(TARGETS brepscope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
