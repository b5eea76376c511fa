#include "brepscope/kernel/same_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "brepscope/kernel/knot_vector.hpp"

namespace brepscope {

bool same_weight(double a, double b, const Tolerance& tol) {
    return std::abs(a - b) <= tol.parametric() * std::max({1.0, std::abs(a), std::abs(b)});
}

namespace {

bool point_on_line(const Point3& p, const Point3& o, const Vector3& d, const Tolerance& tol) {
    const Vector3 u = d.normalized();
    const Vector3 r = p - o;
    return tol.is_zero((r - r.dot(u) * u).norm());
}

template <class Pole>
bool same_poles(const std::vector<Pole>& a, const std::vector<Pole>& b, const Tolerance& tol) {
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(),
                      [&](const Pole& x, const Pole& y) { return tol.same_point(x, y); });
}

bool same_weights(const std::vector<double>& a, const std::vector<double>& b, std::size_t n,
                  const Tolerance& tol) {
    for (std::size_t i = 0; i < n; ++i) {
        const double wa = a.empty() ? 1.0 : a[i], wb = b.empty() ? 1.0 : b[i];
        if (!same_weight(wa, wb, tol))
            return false;
    }
    return true;
}

bool same_bspline(const BSplineCurve& a, const BSplineCurve& b, const Tolerance& tol) {
    if (a.degree() != b.degree() || a.poles().size() != b.poles().size())
        return false;
    const std::size_t n = a.poles().size();
    if (knots::same_knot_vector(a.knots(), b.knots(), a.degree(), tol) &&
        same_poles(a.poles(), b.poles(), tol) && same_weights(a.weights(), b.weights(), n, tol)) {
        return true;
    }
    // The same curve traversed backwards: reversed poles and weights, mirrored knots.
    std::vector<double> mirrored(b.knots().rbegin(), b.knots().rend());
    for (double& k : mirrored)
        k = -k;
    std::vector<Point3> poles(b.poles().rbegin(), b.poles().rend());
    std::vector<double> weights(b.weights().rbegin(), b.weights().rend());
    return knots::same_knot_vector(a.knots(), mirrored, a.degree(), tol) &&
           same_poles(a.poles(), poles, tol) && same_weights(a.weights(), weights, n, tol);
}

struct SameCurve {
    const Tolerance& tol;
    bool operator()(const Line& a, const Line& b) const {
        return tol.parallel(a.direction(), b.direction()) &&
               point_on_line(b.origin(), a.origin(), a.direction(), tol);
    }
    bool operator()(const Circle& a, const Circle& b) const {
        return tol.same_point(a.center(), b.center()) && tol.same_radius(a.radius(), b.radius()) &&
               tol.parallel(a.axis(), b.axis());
    }
    bool operator()(const Ellipse& a, const Ellipse& b) const {
        if (!tol.same_point(a.center(), b.center()) ||
            !tol.parallel(a.frame().z(), b.frame().z())) {
            return false;
        }
        // Semi-axes may be listed in either order, with the frame's x turned by 90°.
        if (tol.same_length(a.semi_axis_1(), b.semi_axis_1()) &&
            tol.same_length(a.semi_axis_2(), b.semi_axis_2())) {
            return tol.same_length(a.semi_axis_1(), a.semi_axis_2()) ||
                   tol.parallel(a.frame().x(), b.frame().x());
        }
        return tol.same_length(a.semi_axis_1(), b.semi_axis_2()) &&
               tol.same_length(a.semi_axis_2(), b.semi_axis_1()) &&
               tol.parallel(a.frame().x(), b.frame().y());
    }
    bool operator()(const Parabola& a, const Parabola& b) const {
        return tol.same_point(a.frame().origin(), b.frame().origin()) &&
               tol.same_length(a.focal_distance(), b.focal_distance()) &&
               tol.same_direction(a.frame().x(), b.frame().x()) &&
               tol.parallel(a.frame().z(), b.frame().z());
    }
    bool operator()(const Hyperbola& a, const Hyperbola& b) const {
        return tol.same_point(a.frame().origin(), b.frame().origin()) &&
               tol.same_length(a.semi_axis(), b.semi_axis()) &&
               tol.same_length(a.semi_imag_axis(), b.semi_imag_axis()) &&
               tol.same_direction(a.frame().x(), b.frame().x()) &&
               tol.parallel(a.frame().z(), b.frame().z());
    }
    bool operator()(const BSplineCurve& a, const BSplineCurve& b) const {
        return same_bspline(a, b, tol);
    }
    template <class A, class B>
    bool operator()(const A&, const B&) const {
        return false;
    }
};

struct SameSurface {
    const Tolerance& tol;
    Orientation orientation;
    bool operator()(const Plane& a, const Plane& b) const {
        const bool normals = orientation == Orientation::respect
                                 ? tol.same_direction(a.normal(), b.normal())
                                 : tol.parallel(a.normal(), b.normal());
        return normals && tol.is_zero(a.signed_distance(b.origin()));
    }
    bool operator()(const CylindricalSurface& a, const CylindricalSurface& b) const {
        return tol.same_radius(a.radius(), b.radius()) &&
               tol.parallel(a.axis().direction, b.axis().direction) &&
               tol.is_zero(a.axis().distance(b.axis().origin));
    }
    bool operator()(const ConicalSurface& a, const ConicalSurface& b) const {
        // ISO cones are double cones (v is unbounded): apex, axis line and semi-angle fix
        // the point set, and the normal points away from the axis on both nappes.
        return tol.same_angle(a.semi_angle(), b.semi_angle()) &&
               tol.parallel(a.axis().direction, b.axis().direction) &&
               tol.same_point(a.apex(), b.apex());
    }
    bool operator()(const SphericalSurface& a, const SphericalSurface& b) const {
        return tol.same_point(a.center(), b.center()) && tol.same_radius(a.radius(), b.radius());
    }
    bool operator()(const ToroidalSurface& a, const ToroidalSurface& b) const {
        return tol.same_point(a.frame().origin(), b.frame().origin()) &&
               tol.parallel(a.axis().direction, b.axis().direction) &&
               tol.same_radius(a.major_radius(), b.major_radius()) &&
               tol.same_radius(a.minor_radius(), b.minor_radius());
    }
    bool operator()(const BSplineSurface& a, const BSplineSurface& b) const {
        return a.u_degree() == b.u_degree() && a.v_degree() == b.v_degree() &&
               a.u_count() == b.u_count() && a.v_count() == b.v_count() &&
               knots::same_knot_vector(a.u_knots(), b.u_knots(), a.u_degree(), tol) &&
               knots::same_knot_vector(a.v_knots(), b.v_knots(), a.v_degree(), tol) &&
               same_poles(a.poles(), b.poles(), tol) &&
               same_weights(a.weights(), b.weights(), a.poles().size(), tol);
    }
    bool operator()(const SurfaceOfRevolution& a, const SurfaceOfRevolution& b) const {
        return tol.parallel(a.axis().direction, b.axis().direction) &&
               tol.is_zero(a.axis().distance(b.axis().origin)) &&
               same_curve(a.swept_curve(), b.swept_curve(), tol);
    }
    bool operator()(const SurfaceOfExtrusion& a, const SurfaceOfExtrusion& b) const {
        return tol.parallel(a.direction(), b.direction()) &&
               same_curve(a.swept_curve(), b.swept_curve(), tol);
    }
    bool operator()(const OffsetSurface& a, const OffsetSurface& b) const {
        return tol.same_length(a.distance(), b.distance()) &&
               same_surface(basis(a), basis(b), tol, orientation);
    }
    template <class A, class B>
    bool operator()(const A&, const B&) const {
        return false;
    }
};

}  // namespace

bool same_curve(const Curve& a, const Curve& b, const Tolerance& tol) {
    return std::visit(SameCurve{tol}, a, b);
}

bool same_surface(const Surface& a, const Surface& b, const Tolerance& tol,
                  Orientation orientation) {
    return std::visit(SameSurface{tol, orientation}, a, b);
}

}  // namespace brepscope
