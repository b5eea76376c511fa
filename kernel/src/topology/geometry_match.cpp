#include "brepscope/kernel/topology/geometry_match.hpp"

#include "brepscope/kernel/same_geometry.hpp"

namespace brepscope::topology {

// Faces carry their own sense: for merging faces, surfaces that differ only in the
// direction of their normal are one point set (the maximal view checks the face normals at
// the shared edge separately).
bool same_underlying_surface(const Surface& a, const Surface& b, const Tolerance& tol) {
    return same_surface(a, b, tol, Orientation::ignore);
}

bool same_underlying_curve(const Curve& a, const Curve& b, const Tolerance& tol) {
    return same_curve(a, b, tol);
}

}  // namespace brepscope::topology
