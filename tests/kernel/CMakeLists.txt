brepscope_test(kernel_tests
  SOURCES
    test_tolerance.cpp
    test_curves.cpp
    test_nurbs.cpp
    test_surfaces.cpp
    test_arc_length.cpp
    test_gauss_legendre.cpp
    test_transforms.cpp
    test_same_geometry.cpp
    test_curve_join.cpp
    test_surface_join.cpp
  LIBS brepscope_kernel)
