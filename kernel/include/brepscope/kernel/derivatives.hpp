#pragma once

#include "brepscope/kernel/types.hpp"

namespace brepscope {

/// Position and first two derivatives of a curve at one parameter.
struct CurveDerivatives {
    Point3 point;
    Vector3 d1;
    Vector3 d2;
};

/// Position and first and second partial derivatives of a surface at (u, v).
struct SurfaceDerivatives {
    Point3 point;
    Vector3 du, dv;
    Vector3 duu, duv, dvv;
};

}  // namespace brepscope
