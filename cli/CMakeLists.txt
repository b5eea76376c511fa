add_executable(brepscope main.cpp analyze.cpp complexity.cpp demo.cpp info.cpp symmetry.cpp
                         tessellate.cpp)
target_link_libraries(brepscope PRIVATE brepscope_kernel brepscope_step brepscope_analysis)
brepscope_set_warnings(brepscope)
install(TARGETS brepscope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
