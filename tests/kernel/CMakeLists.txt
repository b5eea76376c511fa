brepscope_test(kernel_tests
  SOURCES
    test_tolerance.cpp
    test_curves.cpp
    test_nurbs.cpp
    test_surfaces.cpp
    test_arc_length.cpp
    test_transforms.cpp
    test_same_geometry.cpp
  LIBS brepscope_kernel)
