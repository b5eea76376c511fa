#include "brepscope/kernel/topology/geometry_match.hpp"

#include <algorithm>
#include <cmath>

#include "brepscope/kernel/knot_vector.hpp"

namespace brepscope::topology {

namespace {

bool same_axis_line(const Axis& a, const Axis& b, const Tolerance& tol) {
    return tol.parallel(a.direction, b.direction) && tol.is_zero(a.distance(b.origin));
}

bool same_weights(const std::vector<double>& a, const std::vector<double>& b, const Tolerance& tol,
                  bool reversed) {
    if (a.empty() || b.empty()) {
        const auto& w = a.empty() ? b : a;
        return std::all_of(w.begin(), w.end(),
                           [&](double x) { return tol.same_parameter(x, 1.0); });
    }
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double wb = reversed ? b[b.size() - 1 - i] : b[i];
        if (!tol.same_parameter(a[i], wb)) {
            return false;
        }
    }
    return true;
}

std::vector<double> reversed_knots(const std::vector<double>& k) {
    std::vector<double> r(k.size());
    for (std::size_t i = 0; i < k.size(); ++i) {
        r[i] = -k[k.size() - 1 - i];
    }
    return r;
}

struct SurfaceMatch {
    const Tolerance& tol;

    bool operator()(const Plane& a, const Plane& b) const {
        return tol.parallel(a.normal(), b.normal()) && tol.is_zero(a.signed_distance(b.origin()));
    }
    bool operator()(const CylindricalSurface& a, const CylindricalSurface& b) const {
        return same_axis_line(a.axis(), b.axis(), tol) && tol.same_radius(a.radius(), b.radius());
    }
    bool operator()(const ConicalSurface& a, const ConicalSurface& b) const {
        return tol.parallel(a.axis().direction, b.axis().direction) &&
               tol.same_point(a.apex(), b.apex()) && tol.same_angle(a.semi_angle(), b.semi_angle());
    }
    bool operator()(const SphericalSurface& a, const SphericalSurface& b) const {
        return tol.same_point(a.center(), b.center()) && tol.same_radius(a.radius(), b.radius());
    }
    bool operator()(const ToroidalSurface& a, const ToroidalSurface& b) const {
        return tol.parallel(a.axis().direction, b.axis().direction) &&
               tol.same_point(a.frame().origin(), b.frame().origin()) &&
               tol.same_radius(a.major_radius(), b.major_radius()) &&
               tol.same_radius(a.minor_radius(), b.minor_radius());
    }
    bool operator()(const BSplineSurface& a, const BSplineSurface& b) const {
        if (a.u_degree() != b.u_degree() || a.v_degree() != b.v_degree() ||
            a.u_count() != b.u_count() || a.v_count() != b.v_count() ||
            !knots::same_knot_vector(a.u_knots(), b.u_knots(), a.u_degree(), tol) ||
            !knots::same_knot_vector(a.v_knots(), b.v_knots(), a.v_degree(), tol) ||
            !same_weights(a.weights(), b.weights(), tol, false)) {
            return false;
        }
        for (std::size_t i = 0; i < a.poles().size(); ++i) {
            if (!tol.same_point(a.poles()[i], b.poles()[i])) {
                return false;
            }
        }
        return true;
    }
    bool operator()(const SurfaceOfRevolution& a, const SurfaceOfRevolution& b) const {
        return same_axis_line(a.axis(), b.axis(), tol) &&
               same_underlying_curve(a.swept_curve(), b.swept_curve(), tol);
    }
    bool operator()(const SurfaceOfExtrusion& a, const SurfaceOfExtrusion& b) const {
        return tol.parallel(a.direction(), b.direction()) &&
               same_underlying_curve(a.swept_curve(), b.swept_curve(), tol);
    }
    template <class A, class B>
    bool operator()(const A&, const B&) const {
        return false;
    }
};

struct CurveMatch {
    const Tolerance& tol;

    bool operator()(const Line& a, const Line& b) const {
        return tol.parallel(a.direction(), b.direction()) &&
               tol.is_zero((b.origin() - a.point(a.parameter_of(b.origin()))).norm());
    }
    bool operator()(const Circle& a, const Circle& b) const {
        return tol.same_point(a.center(), b.center()) && tol.parallel(a.axis(), b.axis()) &&
               tol.same_radius(a.radius(), b.radius());
    }
    bool operator()(const Ellipse& a, const Ellipse& b) const {
        if (!tol.same_point(a.center(), b.center()) ||
            !tol.parallel(a.frame().z(), b.frame().z())) {
            return false;
        }
        const bool same_axes = tol.same_radius(a.semi_axis_1(), b.semi_axis_1()) &&
                               tol.same_radius(a.semi_axis_2(), b.semi_axis_2()) &&
                               tol.parallel(a.frame().x(), b.frame().x());
        const bool swapped = tol.same_radius(a.semi_axis_1(), b.semi_axis_2()) &&
                             tol.same_radius(a.semi_axis_2(), b.semi_axis_1()) &&
                             tol.parallel(a.frame().x(), b.frame().y());
        return same_axes || swapped;
    }
    bool operator()(const BSplineCurve& a, const BSplineCurve& b) const {
        if (a.degree() != b.degree() || a.poles().size() != b.poles().size()) {
            return false;
        }
        for (const bool rev : {false, true}) {
            const std::vector<double> kb = rev ? reversed_knots(b.knots()) : b.knots();
            if (!knots::same_knot_vector(a.knots(), kb, a.degree(), tol) ||
                !same_weights(a.weights(), b.weights(), tol, rev)) {
                continue;
            }
            bool poles = true;
            const std::size_t n = a.poles().size();
            for (std::size_t i = 0; i < n && poles; ++i) {
                poles = tol.same_point(a.poles()[i], b.poles()[rev ? n - 1 - i : i]);
            }
            if (poles) {
                return true;
            }
        }
        return false;
    }
    template <class A, class B>
    bool operator()(const A&, const B&) const {
        return false;
    }
};

}  // namespace

bool same_underlying_surface(const Surface& a, const Surface& b, const Tolerance& tol) {
    return std::visit(SurfaceMatch{tol}, a, b);
}

bool same_underlying_curve(const Curve& a, const Curve& b, const Tolerance& tol) {
    return std::visit(CurveMatch{tol}, a, b);
}

}  // namespace brepscope::topology
