#pragma once

#include <optional>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

struct CurveProjection {
    double parameter;
    Point3 point;
    double distance;
};

/// The globally closest point of `c` to `p`, over `range` (default: the curve's natural
/// range; an unbounded curve must be a line or be given a bounded range). Analytic kinds
/// are solved in closed form; the others are sampled densely enough to separate local
/// minima (per knot span for B-splines), then each candidate is refined by safeguarded
/// Newton iteration to tol.parametric.
CurveProjection project(const Curve& c, const Point3& p, const Tolerance& tol,
                        std::optional<Interval> range = std::nullopt);

}  // namespace brepscope
