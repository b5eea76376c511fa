brepscope_test(topology_tests
  SOURCES
    test_model.cpp
    test_pcurve.cpp
    test_builders.cpp
    test_validator.cpp
    test_euler_ops.cpp
    test_maximal_view.cpp
    test_polyhedron_patterns.cpp
    test_nurbs_construction.cpp
    test_query_index.cpp
  LIBS brepscope_kernel)

# Not a test: prints sizeof of the entities and the footprint of a 100k-face model.
add_executable(topology_footprint footprint.cpp)
target_link_libraries(topology_footprint PRIVATE brepscope_kernel)
brepscope_set_warnings(topology_footprint)
