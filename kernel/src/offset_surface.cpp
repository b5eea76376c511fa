#include "brepscope/kernel/offset_surface.hpp"

#include <cmath>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/surface.hpp"
#include "surface_normal.hpp"

namespace brepscope {

namespace {
// Step of the central differences for the offset's second derivatives, relative to the
// parameter's magnitude: near the cube root of the machine epsilon, which balances the
// truncation and rounding errors of a central difference.
constexpr double kSecondDerivativeStep = 6e-6;

struct NormalDerivatives {
    Vector3 n, nu, nv;
    bool defined;
};

// The unit normal and its partial derivatives: with m = Su × Sv, n = m/|m| and
// n_u = (m_u − n (n·m_u)) / |m|.
NormalDerivatives normal_derivatives(const Surface& s, const SurfaceDerivatives& d, double u,
                                     double v) {
    const Vector3 m = d.du.cross(d.dv);
    const double len = m.norm();
    const Tolerance tol;
    const auto singular_lines = [&] { return singularities(s, tol); };
    if (!detail::derivative_degeneracy(d, u, v, tol, singular_lines).regular) {
        // At a singular point only the limit normal is known.
        const auto n = detail::normal_from_derivatives(d, u, v, domain(s), tol, singular_lines);
        return {n.value_or(Vector3::Zero()), Vector3::Zero(), Vector3::Zero(), false};
    }
    const Vector3 n = m / len;
    const Vector3 mu = d.duu.cross(d.dv) + d.du.cross(d.duv);
    const Vector3 mv = d.duv.cross(d.dv) + d.du.cross(d.dvv);
    return {n, (mu - n * n.dot(mu)) / len, (mv - n * n.dot(mv)) / len, true};
}

double step_for(double t) {
    return kSecondDerivativeStep * std::max(1.0, std::abs(t));
}
}  // namespace

OffsetSurface::OffsetSurface(std::shared_ptr<const SurfaceHolder> basis, double distance)
    : basis_(std::move(basis)), distance_(distance) {
    if (!basis_ || !std::isfinite(distance)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "offset surface needs a basis and a finite distance");
    }
}

OffsetSurface offset(Surface basis_surface, double distance) {
    return OffsetSurface(
        std::make_shared<const SurfaceHolder>(SurfaceHolder{std::move(basis_surface)}), distance);
}

Point3 OffsetSurface::point(double u, double v) const {
    const Surface& s = basis(*this);
    const SurfaceDerivatives d = brepscope::derivatives(s, u, v);
    const NormalDerivatives nd = normal_derivatives(s, d, u, v);
    return d.point + distance_ * nd.n;
}

SurfaceDerivatives OffsetSurface::derivatives(double u, double v) const {
    const Surface& s = basis(*this);
    auto first = [&](double a, double b) {
        const SurfaceDerivatives d = brepscope::derivatives(s, a, b);
        const NormalDerivatives nd = normal_derivatives(s, d, a, b);
        return SurfaceDerivatives{d.point + distance_ * nd.n,
                                  d.du + distance_ * nd.nu,
                                  d.dv + distance_ * nd.nv,
                                  d.duu,
                                  d.duv,
                                  d.dvv};
    };
    SurfaceDerivatives out = first(u, v);
    const double hu = step_for(u), hv = step_for(v);
    const SurfaceDerivatives up = first(u + hu, v), um = first(u - hu, v);
    const SurfaceDerivatives vp = first(u, v + hv), vm = first(u, v - hv);
    out.duu = (up.du - um.du) / (2.0 * hu);
    out.dvv = (vp.dv - vm.dv) / (2.0 * hv);
    out.duv = 0.5 * ((vp.du - vm.du) / (2.0 * hv) + (up.dv - um.dv) / (2.0 * hu));
    return out;
}

std::optional<Vector3> OffsetSurface::unit_normal(double u, double v, const Tolerance& tol) const {
    // Parallel surfaces share their normals (away from the basis's focal points).
    return brepscope::unit_normal(basis(*this), u, v, tol);
}

SurfaceDomain OffsetSurface::domain() const {
    return brepscope::domain(basis(*this));
}
bool OffsetSurface::is_u_periodic() const {
    return brepscope::is_u_periodic(basis(*this));
}
bool OffsetSurface::is_v_periodic() const {
    return brepscope::is_v_periodic(basis(*this));
}
double OffsetSurface::u_period() const {
    return brepscope::u_period(basis(*this));
}
double OffsetSurface::v_period() const {
    return brepscope::v_period(basis(*this));
}

Singularities OffsetSurface::singularities(const Tolerance& tol) const {
    // A basis singularity stays one only where the offset iso-line still collapses (a
    // sphere's pole does; a cone's apex opens into a circle).
    constexpr int kProbes = 7;
    Singularities out;
    const SurfaceDomain d = domain();
    for (const Singularity& s : brepscope::singularities(basis(*this), tol)) {
        const bool u_iso = s.iso == Singularity::Iso::u_constant;
        const Interval other = u_iso ? d.v : d.u;
        const Interval probe = other.is_bounded() ? other : Interval{-1.0, 1.0};
        auto at = [&](double t) { return u_iso ? point(s.parameter, t) : point(t, s.parameter); };
        const Point3 first = at(probe.lo);
        bool collapsed = true;
        for (int i = 1; i <= kProbes && collapsed; ++i) {
            collapsed = tol.same_point(first, at(probe.lo + probe.length() * i / (kProbes + 1)));
        }
        if (collapsed) {
            out.push_back({s.iso, s.parameter, first});
        }
    }
    return out;
}

OffsetSurface OffsetSurface::transformed(const Transform& t) const {
    return offset(brepscope::transformed(basis(*this), t), distance_);
}

}  // namespace brepscope
