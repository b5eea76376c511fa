# Meshing-complexity metrics and cyclic-symmetry analysis; kernel, and CGAL where needed
# (kept to few translation units).
brepscope_library(brepscope_analysis analysis SOURCES
  src/axis_frame.cpp
  src/axis_proposal.cpp
  src/base_metrics.cpp
  src/cartesian_edges.cpp
  src/complexity_combination.cpp
  src/cyclic_faces.cpp
  src/part_analysis.cpp
  src/pattern.cpp
  # Negative metrics (Section 3.2) with per-item explanations, and the per-solid report.
  src/blend_groups.cpp
  src/complexity_report.cpp
  src/negative_metrics.cpp
  src/negative_provenance.cpp
  src/small_features.cpp
  src/tangential_intersections.cpp
  src/rank_correlation.cpp
  src/rotation_match.cpp
  src/sector.cpp
  src/symmetry.cpp
  src/sweep_detection.cpp
  src/sweep_faces.cpp
  src/topology_view.cpp
  src/viewed_model.cpp
  # Geometric measures: tessellation, mass properties, lengths, angles, distances, boxes.
  src/measures/angles.cpp
  src/measures/bounding_box.cpp
  src/measures/cdt_cgal.cpp
  src/measures/distances.cpp
  src/measures/face_domain.cpp
  src/measures/face_measures.cpp
  src/measures/lengths.cpp
  src/measures/mass_properties.cpp
  src/measures/periods.cpp
  src/measures/mesh_io.cpp
  src/measures/tessellation.cpp
)
target_link_libraries(brepscope_analysis PUBLIC brepscope_kernel)

# CGAL (header-only; GMP/MPFR for its exact predicates) is used by one translation unit,
# src/measures/cdt_cgal.cpp. Consumers of the installed static library find it again
# (brepscopeConfig.cmake).
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
target_link_libraries(brepscope_analysis PRIVATE CGAL::CGAL)
