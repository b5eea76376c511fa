#include "periods.hpp"

#include <cmath>

namespace brepscope::analysis::measures::detail {

namespace {

double wrap_into(double t, double lo, double period) {
    double w = std::fmod(t - lo, period);
    if (w < 0.0) {
        w += period;
    }
    return lo + w;
}

}  // namespace

Periods periods(const Surface& s, const Tolerance& tol) {
    Periods p;
    const SurfaceDomain d = domain(s);
    p.u_lo = d.u.lo;
    p.v_lo = d.v.lo;
    if (is_u_periodic(s)) {
        p.u = u_period(s);
    } else if (closes_in_u(s, tol)) {
        p.u = d.u.length();
        p.u_wraps = true;
    }
    if (is_v_periodic(s)) {
        p.v = v_period(s);
    } else if (closes_in_v(s, tol)) {
        p.v = d.v.length();
        p.v_wraps = true;
    }
    return p;
}

Vector2 period_shift(const Periods& p, const Point2& from, const Point2& to) {
    Vector2 off = Vector2::Zero();
    if (p.u > 0.0) {
        off.x() = std::round((to.x() - from.x()) / p.u) * p.u;
    }
    if (p.v > 0.0) {
        off.y() = std::round((to.y() - from.y()) / p.v) * p.v;
    }
    return off;
}

Point2 FaceSurface::wrapped(const Point2& uv) const {
    Point2 w = uv;
    if (p_.u_wraps) {
        w.x() = wrap_into(w.x(), p_.u_lo, p_.u);
    }
    if (p_.v_wraps) {
        w.y() = wrap_into(w.y(), p_.v_lo, p_.v);
    }
    return w;
}

Point3 FaceSurface::point(const Point2& uv) const {
    const Point2 w = wrapped(uv);
    return brepscope::point(*s_, w.x(), w.y());
}

SurfaceDerivatives FaceSurface::derivatives(const Point2& uv) const {
    const Point2 w = wrapped(uv);
    return brepscope::derivatives(*s_, w.x(), w.y());
}

SurfaceDerivatives FaceSurface::first_derivatives(const Point2& uv) const {
    const Point2 w = wrapped(uv);
    if (patches_) {
        return patches_->first_derivatives(w.x(), w.y());
    }
    return brepscope::first_derivatives(*s_, w.x(), w.y());
}

std::optional<Vector3> FaceSurface::normal(const Point2& uv, const Tolerance& tol) const {
    const Point2 w = wrapped(uv);
    return unit_normal(*s_, w.x(), w.y(), tol);
}

}  // namespace brepscope::analysis::measures::detail
