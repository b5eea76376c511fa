#include "brepscope/kernel/topology/pcurve.hpp"

#include <cmath>
#include <type_traits>

#include "brepscope/kernel/surface_projection.hpp"

namespace brepscope::topology {

namespace {

// Samples at which a candidate p-curve is compared with its 3D curve (ends included); nine
// points catch any error of an affine fit that is not a true isoline (the error of a wrong
// fit is largest between the two fitted parameters and near the ends).
constexpr int kVerifySamples = 9;

template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

Point2 xy(const Point3& p) {
    return {p.x(), p.y()};
}

// The exact 2D image of a curve lying in a plane, in the plane's (u, v) = local (x, y).
struct PlanarImage {
    const Plane& plane;
    const Tolerance& tol;

    Point2 local(const Point3& p) const { return xy(plane.frame().to_local(p)); }
    Vector2 local_vector(const Vector3& d) const {
        return {d.dot(plane.frame().x()), d.dot(plane.frame().y())};
    }
    bool on_plane(const Point3& p) const { return tol.is_zero(plane.signed_distance(p)); }

    std::optional<PCurve> operator()(const Line& k) const {
        if (!on_plane(k.origin()) || !tol.perpendicular(k.direction(), plane.normal())) {
            return std::nullopt;
        }
        return PLine{local(k.origin()), local_vector(k.direction())};
    }
    std::optional<PCurve> operator()(const Circle& k) const {
        if (!on_plane(k.center()) || !tol.parallel(k.axis(), plane.normal())) {
            return std::nullopt;
        }
        return PConic{local(k.center()), k.radius() * local_vector(k.frame().x()),
                      k.radius() * local_vector(k.frame().y())};
    }
    std::optional<PCurve> operator()(const Ellipse& k) const {
        if (!on_plane(k.center()) || !tol.parallel(k.frame().z(), plane.normal())) {
            return std::nullopt;
        }
        return PConic{local(k.center()), k.semi_axis_1() * local_vector(k.frame().x()),
                      k.semi_axis_2() * local_vector(k.frame().y())};
    }
    std::optional<PCurve> operator()(const BSplineCurve& k) const {
        std::vector<Point2> poles;
        poles.reserve(k.poles().size());
        for (const Point3& p : k.poles()) {
            if (!on_plane(p)) {
                return std::nullopt;
            }
            poles.push_back(local(p));
        }
        return make_pbspline(k.degree(), k.knots(), poles, k.weights(), k.is_periodic());
    }
    template <class Other>
    std::optional<PCurve> operator()(const Other&) const {
        return std::nullopt;  // other conics: no exact 2D kind (yet); see the affine fit
    }
};

std::optional<Point2> uv_of(const Surface& s, const Point3& p, const Tolerance& tol) {
    const SurfaceProjection pr = project(s, p, tol);
    if (!(pr.distance <= tol.linear())) {
        return std::nullopt;
    }
    return Point2(pr.u, pr.v);
}

// A p-curve that is a straight line in (u, v): fitted through two interior samples.
std::optional<PCurve> affine_image(const Surface& s, const Curve& c, const Interval& r,
                                   const Tolerance& tol) {
    const double ta = r.lo + r.length() / 3.0;
    const double tb = r.lo + 2.0 * r.length() / 3.0;
    const auto a = uv_of(s, point(c, ta), tol);
    auto b = uv_of(s, point(c, tb), tol);
    if (!a || !b) {
        return std::nullopt;
    }
    *b += period_offset(s, *b, *a);
    const Vector2 d = (*b - *a) / (tb - ta);
    if (tol.same_parameter(d.x(), 0.0) && tol.same_parameter(d.y(), 0.0)) {
        return std::nullopt;
    }
    return PLine{*a - ta * d, d};
}

}  // namespace

PBSpline make_pbspline(int degree, std::vector<double> knots, const std::vector<Point2>& poles,
                       std::vector<double> weights, bool periodic) {
    std::vector<Point3> p3;
    p3.reserve(poles.size());
    for (const Point2& p : poles) {
        p3.emplace_back(p.x(), p.y(), 0.0);
    }
    return PBSpline{std::make_shared<const BSplineCurve>(degree, std::move(knots), std::move(p3),
                                                         std::move(weights), periodic)};
}

Point2 point(const PCurve& c, double t) {
    return std::visit(Overloaded{
                          [t](const PLine& k) -> Point2 { return k.origin + t * k.direction; },
                          [t](const PConic& k) -> Point2 {
                              return k.center + std::cos(t) * k.a + std::sin(t) * k.b;
                          },
                          [t](const PBSpline& k) -> Point2 { return xy(k.curve().point(t)); },
                      },
                      c);
}

Vector2 derivative(const PCurve& c, double t) {
    return std::visit(
        Overloaded{
            [](const PLine& k) -> Vector2 { return k.direction; },
            [t](const PConic& k) -> Vector2 { return -std::sin(t) * k.a + std::cos(t) * k.b; },
            [t](const PBSpline& k) -> Vector2 { return xy(k.curve().derivatives(t).d1); },
        },
        c);
}

PCurve shifted(const PCurve& c, const Vector2& offset) {
    return std::visit(
        Overloaded{
            [&](const PLine& k) -> PCurve {
                return PLine{k.origin + offset, k.direction};
            },
            [&](const PConic& k) -> PCurve {
                return PConic{k.center + offset, k.a, k.b};
            },
            [&](const PBSpline& k) -> PCurve {
                Transform t = Transform::Identity();
                t.translate(Vector3(offset.x(), offset.y(), 0.0));
                return PBSpline{std::make_shared<const BSplineCurve>(k.curve().transformed(t))};
            },
        },
        c);
}

std::string_view kind_name(const PCurve& c) {
    return std::visit(Overloaded{
                          [](const PLine&) -> std::string_view { return "line2d"; },
                          [](const PConic&) -> std::string_view { return "conic2d"; },
                          [](const PBSpline&) -> std::string_view { return "bspline2d"; },
                      },
                      c);
}

Vector2 period_offset(const Surface& surface, const Point2& from, const Point2& to) {
    Vector2 off = Vector2::Zero();
    if (is_u_periodic(surface)) {
        const double p = u_period(surface);
        off.x() = std::round((to.x() - from.x()) / p) * p;
    }
    if (is_v_periodic(surface)) {
        const double p = v_period(surface);
        off.y() = std::round((to.y() - from.y()) / p) * p;
    }
    return off;
}

double pcurve_deviation(const Surface& surface, const PCurve& pcurve, const Curve& curve,
                        const Interval& range, int samples) {
    double worst = 0.0;
    const int n = samples < 2 ? 2 : samples;
    for (int i = 0; i < n; ++i) {
        const double t = range.lo + range.length() * i / (n - 1);
        const Point2 uv = point(pcurve, t);
        worst = std::max(worst, (point(surface, uv.x(), uv.y()) - point(curve, t)).norm());
    }
    return worst;
}

std::optional<PCurve> pcurve_on_surface(const Surface& surface, const Curve& curve,
                                        const Interval& range, const Tolerance& tol) {
    if (!range.is_bounded() || !(range.length() > 0.0)) {
        return std::nullopt;
    }
    std::optional<PCurve> candidate;
    if (const auto* plane = std::get_if<Plane>(&surface)) {
        candidate = std::visit(PlanarImage{*plane, tol}, curve);
    } else {
        candidate = affine_image(surface, curve, range, tol);
    }
    if (candidate &&
        !(pcurve_deviation(surface, *candidate, curve, range, kVerifySamples) <= tol.linear())) {
        candidate.reset();
    }
    return candidate;
}

}  // namespace brepscope::topology
