# Meshing-complexity metrics and cyclic-symmetry analysis; kernel, and CGAL where needed
# (kept to few translation units).
brepscope_library(brepscope_analysis analysis SOURCES
  src/complexity_combination.cpp
  src/rank_correlation.cpp
  src/rotation_match.cpp
  src/topology_view.cpp
)
target_link_libraries(brepscope_analysis PUBLIC brepscope_kernel)
