#pragma once

// One face's integrals from its triangulation: its pieces (triangles, knot cells, slivers,
// Green pieces) integrated and refined where their estimates ask, and the checks that the
// pieces cover what the loops enclose.

#include <cstddef>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "measure_face.hpp"
#include "quadrature_rules.hpp"
#include "quadrature_sums.hpp"

namespace brepscope::analysis::measures::detail {

using topology::Model;

// A face re-sampled finer stops at this many boundary nodes (a bound on the work a face
// whose chords keep crossing can cause).
constexpr std::size_t kMaxResampledNodes = 200000;

// The sums of face tri.face's integrands about `ref` over its domain as `tri` has it: its
// pieces (triangles cut along knot lines, knot cells, slivers between the chords and the exact
// boundary, a plane's Green pieces) integrated by `rules` and, as `refine` allows, raised or
// split until the summed estimate meets its target. The estimates, the pieces counted and
// what the chords' crossings could misplace go into `out`. orient_by_loops: the normal's
// sense from the loops' (u, v) sense rather than the face's written one.
Sums integrate(const Model& m, const FaceTriangulation& tri, const Point3& ref,
               const Tolerance& tol, const Rules& rules, bool orient_by_loops,
               const QuadratureRefinement& refine, FaceIntegrals& out);

}  // namespace brepscope::analysis::measures::detail
