#include "brepscope/kernel/surface_of_extrusion.hpp"

#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"
#include "surface_normal.hpp"

namespace brepscope {

SurfaceOfExtrusion::SurfaceOfExtrusion(Curve swept_curve, const Vector3& direction)
    : curve_(std::move(swept_curve)), direction_(direction) {
    const double n = direction.squaredNorm();
    if (!(n > 0.0) || !std::isfinite(n)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "extrusion direction is a zero vector");
    }
}

Point3 SurfaceOfExtrusion::point(double u, double v) const {
    return brepscope::point(curve_, u) + v * direction_;
}

SurfaceDerivatives SurfaceOfExtrusion::derivatives(double u, double v) const {
    const CurveDerivatives c = brepscope::derivatives(curve_, u);
    return {c.point + v * direction_, c.d1, direction_, c.d2, Vector3::Zero(), Vector3::Zero()};
}

std::optional<Vector3> SurfaceOfExtrusion::unit_normal(double u, double v,
                                                       const Tolerance& tol) const {
    return detail::normal_from_derivatives(derivatives(u, v), u, v, domain(), tol,
                                           [&] { return singularities(tol); });
}

SurfaceOfExtrusion SurfaceOfExtrusion::transformed(const Transform& t) const {
    return SurfaceOfExtrusion(brepscope::transformed(curve_, t), t.linear() * direction_);
}

}  // namespace brepscope
