#pragma once

// The steps of the mass properties that FaceMeasures shares with face_mass_table.

#include <span>

#include "brepscope/analysis/measures/bounding_box.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/analysis/measures/tessellation.hpp"

namespace brepscope::analysis::measures::detail {

/// Local refinement of one face's quadrature: pieces are split, the most disagreeing
/// first, until the summed disagreement of the two rules is within relative_accuracy of the
/// face's area (and of area × length_scale for the flux) or max_splits is reached.
struct QuadratureRefinement {
    double relative_accuracy = 0.0;  ///< 0: no refinement
    double length_scale = 0.0;
    int max_splits = 0;
};

/// Integrates one face whose domain is given by `tri` (from triangulate_face). Triangles of
/// a surface that is only piecewise smooth (a B-spline's knot lines) are first cut along
/// those lines, so that the rule sees a smooth integrand on every piece. A whole band round a
/// cylinder's or cone's axis, which the measures leave untriangulated (FaceTriangulation::band,
/// FaceIntegrals::triangulated), takes the band's own rule.
FaceIntegrals integrate_face(const topology::Model& model, const FaceTriangulation& tri,
                             const ModelSampling& sampling, const Point3& reference,
                             const Tolerance& tol, int gauss_points = kDefaultGaussPoints,
                             bool orient_by_loops = true, const QuadratureRefinement& refine = {});

/// triangulate_face() from the face's domain, already imaged on `sampling` (face_domain()).
FaceTriangulation triangulate_domain(const topology::Model& model, topology::FaceId face,
                                     FaceDomain domain, const ModelSampling& sampling,
                                     const Tolerance& tol);

/// The edges of `faces` sampled for quadrature (options' chordal deviation, or its fraction of
/// the model size).
ModelSampling mass_sampling(const topology::Model& m, std::span<const topology::FaceId> faces,
                            const Tolerance& tol, const MassOptions& options);

/// The centre of the sampled edges' box of `faces`: the origin of the moments.
Point3 reference_point(const ModelSampling& sampling, std::span<const topology::FaceId> faces,
                       const topology::Model& m);

/// What the quadrature takes of face f: its domain on `sampling`, triangulated unless the
/// quadrature integrates it without triangles (a whole band round a cylinder's or cone's
/// axis, see FaceIntegrals::triangulated), which the face's box does not need either.
FaceTriangulation quadrature_triangulation(const topology::Model& m, topology::FaceId f,
                                           const ModelSampling& sampling, const Tolerance& tol);

/// One face's integrals from its triangulation `tri` on `sampling`: re-sampled alone while
/// its boundary chords cross, then as options.max_adaptive_levels say. `size` is the model
/// size the flux accuracy is relative to.
FaceIntegrals measure_face(const topology::Model& m, topology::FaceId f,
                           const FaceTriangulation& tri, const ModelSampling& sampling,
                           const Point3& ref, const Tolerance& tol, const MassOptions& options,
                           double size);

/// Face integrals taken about `from`, moved to be about `to`.
FaceIntegrals about(const FaceIntegrals& fi, const Point3& from, const Point3& to);

/// The totals of face integrals taken about `ref` (failed faces listed, not summed).
MassProperties total_of(std::span<const FaceIntegrals> faces, const Point3& ref);

/// Tight box of face f from its triangulation (edges' exact boxes, interior maxima by Newton
/// from the triangles' centres), the face moved by `moved` when given.
Box3 face_box_from(const topology::Model& m, topology::FaceId f, const FaceTriangulation& tri,
                   const Tolerance& tol, const Transform* moved);

}  // namespace brepscope::analysis::measures::detail
