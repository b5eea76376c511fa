#pragma once

#include <vector>

#include "brepscope/kernel/interval.hpp"
#include "brepscope/kernel/types.hpp"

namespace brepscope {

/// The natural (u, v) domain of a surface.
struct SurfaceDomain {
    Interval u;
    Interval v;
};

/// An iso-parameter line that collapses to a single point: a sphere's pole, a cone's apex,
/// a revolved curve's end on the axis, a B-spline row of coincident poles.
struct Singularity {
    enum class Iso { u_constant, v_constant };
    Iso iso;
    double parameter;  ///< the value of u (u_constant) or v (v_constant)
    Point3 point;
};

using Singularities = std::vector<Singularity>;

}  // namespace brepscope
