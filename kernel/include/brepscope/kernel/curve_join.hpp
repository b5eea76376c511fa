#pragma once

#include <optional>
#include <span>

#include "brepscope/kernel/bspline_curve.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// One piece of a chain of curves: `curve` over `range`, run from range.lo to range.hi, or
/// from hi to lo when `reversed`.
struct CurvePiece {
    const Curve* curve = nullptr;
    Interval range;
    bool reversed = false;
};

/// One exact B-spline running through the pieces in turn, each piece's end meeting the
/// next one's start within tol.linear (the gap is closed at the joint). Lines and B-splines
/// are taken as they are, circle and ellipse arcs as rational quadratics; every piece is
/// cut into Bézier segments, raised to the highest degree among them (exactly: degree
/// elevation does not change a curve) and joined by knots of full multiplicity, so the
/// result is C0 at every joint whatever the pieces' continuity. The result runs over
/// [0, L], L the sum of the pieces' range lengths, piece k over its own share.
///
/// nullopt when a piece is of another kind (parabola, hyperbola), a periodic B-spline, or
/// when consecutive pieces do not meet.
std::optional<BSplineCurve> join_curves(std::span<const CurvePiece> pieces, const Tolerance& tol);

}  // namespace brepscope
