# Meshing-complexity metrics and cyclic-symmetry analysis; kernel, and CGAL where needed
# (kept to few translation units).
brepscope_library(brepscope_analysis analysis SOURCES
  # One model under analysis (PartAnalysis), shared by its analyses: the topology views and
  # what their entities stand for in the file.
  src/session/part_analysis.cpp
  src/session/provenance.cpp
  src/session/solid_faces.cpp
  src/session/topology_view.cpp
  src/session/viewed_model.cpp
  # The meshing-complexity metric: base metrics (Section 3.1), negative metrics (Section 3.2)
  # with per-item explanations, their combination and the per-solid report.
  src/complexity/bad_angles.cpp
  src/complexity/bad_definitions.cpp
  src/complexity/base_metrics.cpp
  src/complexity/blend_groups.cpp
  src/complexity/cartesian_edges.cpp
  src/complexity/complexity_combination.cpp
  src/complexity/complexity_report.cpp
  src/complexity/inverse_topology_count.cpp
  src/complexity/negative_metrics.cpp
  src/complexity/rank_correlation.cpp
  src/complexity/small_features.cpp
  src/complexity/sweep_detection.cpp
  src/complexity/sweep_faces.cpp
  src/complexity/tangential_intersections.cpp
  # Cyclic symmetry about an axis: face classes, groups, patterns, and the sector cut.
  src/symmetry/axis_frame.cpp
  src/symmetry/axis_proposal.cpp
  src/symmetry/cyclic_faces.cpp
  src/symmetry/pattern.cpp
  src/symmetry/rotation_match.cpp
  src/symmetry/sector.cpp
  src/symmetry/sector_meridians.cpp
  src/symmetry/sector_plan.cpp
  src/symmetry/symmetry.cpp
  # Geometric measures: tessellation, mass properties, lengths, angles, distances, boxes.
  src/measures/angles.cpp
  src/measures/boundary_curve.cpp
  src/measures/bounding_box.cpp
  src/measures/cdt_cgal.cpp
  src/measures/chord_crossings.cpp
  src/measures/distances.cpp
  src/measures/domain_cuts.cpp
  src/measures/edge_sampling.cpp
  src/measures/face_domain.cpp
  src/measures/face_measures.cpp
  src/measures/face_quadrature.cpp
  src/measures/knot_lines.cpp
  src/measures/lengths.cpp
  src/measures/loop_closure.cpp
  src/measures/mass_properties.cpp
  src/measures/mesh_io.cpp
  src/measures/periods.cpp
  src/measures/quadrature_rules.cpp
  src/measures/rectangle_domains.cpp
  src/measures/tessellation.cpp
  src/measures/uv_imaging.cpp
)
target_link_libraries(brepscope_analysis PUBLIC brepscope_kernel)
# An internal header shared across domains (session/solid_faces.hpp) is named by its path
# under src/, as the white-box tests name every internal header.
target_include_directories(brepscope_analysis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

# CGAL (header-only; GMP/MPFR for its exact predicates) is used by one translation unit,
# src/measures/cdt_cgal.cpp. Consumers of the installed static library find it again
# (brepscopeConfig.cmake).
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
target_link_libraries(brepscope_analysis PRIVATE CGAL::CGAL)
