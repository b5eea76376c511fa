brepscope_library(brepscope_kernel kernel SOURCES
  src/arc_length.cpp
  src/bspline_curve.cpp
  src/bspline_patches.cpp
  src/bspline_surface.cpp
  src/circle.cpp
  src/conical_surface.cpp
  src/curve.cpp
  src/curve_join.cpp
  src/curve_projection.cpp
  src/cylindrical_surface.cpp
  src/ellipse.cpp
  src/frame.cpp
  src/knot_vector.cpp
  src/line.cpp
  src/plane.cpp
  src/gauss_legendre.cpp
  src/quadrature.cpp
  src/spherical_surface.cpp
  src/surface.cpp
  src/surface_of_extrusion.cpp
  src/surface_of_revolution.cpp
  src/surface_join.cpp
  src/surface_projection.cpp
  src/tolerance.cpp
  src/toroidal_surface.cpp
  src/version.cpp
  src/topology/analytic_ray_roots.cpp
  src/topology/builders.cpp
  src/topology/closest_point.cpp
  src/topology/diagnostic.cpp
  src/topology/euler_ops.cpp
  src/topology/face_containment.cpp
  src/topology/geometry_match.cpp
  src/topology/loop_geometry.cpp
  src/topology/maximal_view.cpp
  src/topology/model.cpp
  src/topology/model_compaction.cpp
  src/topology/natural_boundary.cpp
  src/topology/pcurve.cpp
  src/topology/point_classification.cpp
  src/topology/queries.cpp
  src/topology/query_index.cpp
  src/topology/query_index_build.cpp
  src/topology/ray_cast.cpp
  src/topology/structure_screen.cpp
  src/topology/validator/checker.cpp
  src/topology/validator/geometry.cpp
  src/topology/validator/nurbs.cpp
  src/topology/validator/shells.cpp
  src/topology/validator/structure.cpp
  src/topology/validator/uv_loops.cpp
)
target_link_libraries(brepscope_kernel PUBLIC Eigen3::Eigen)
target_compile_definitions(brepscope_kernel PRIVATE BREPSCOPE_VERSION="${PROJECT_VERSION}")
target_sources(brepscope_kernel PRIVATE src/conics.cpp)
target_sources(brepscope_kernel PRIVATE src/offset_surface.cpp)
target_sources(brepscope_kernel PRIVATE src/same_geometry.cpp)
target_sources(brepscope_kernel PRIVATE src/bspline_nearest.cpp src/bspline_projector.cpp)
# Builders beyond builders.hpp: polyhedra, profile patterns. Builders of particular parts
# (a rounded box, a bladed hub, ...) belong to the fixtures library, not here.
target_sources(brepscope_kernel PRIVATE src/topology/polyhedron.cpp src/topology/patterns.cpp)
target_sources(brepscope_kernel PRIVATE src/nurbs_construction.cpp)
# The native file: container, CRC-32C, model sections (docs/native-format.md).
target_sources(brepscope_kernel PRIVATE src/native/crc32c.cpp src/native/native_file.cpp
                                        src/native/geometry_records.cpp src/native/model_codec.cpp
                                        src/native/prefault.cpp)
