#pragma once

// Unit normal from partial derivatives, with the limit at a collapsed iso-line. Internal.

#include <optional>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope::detail {

/// Su × Sv normalised. Where Su vanishes (a row collapsed to a point, at v = v0) the normal
/// is the limit from inside the domain: Su(v0 + δ) ≈ δ Suv, so n ∝ ±Suv × Sv, with the sign
/// of δ pointing into the domain; likewise where Sv vanishes.
inline std::optional<Vector3> normal_from_derivatives(const SurfaceDerivatives& d, double u,
                                                      double v, const SurfaceDomain& dom,
                                                      const Tolerance& tol) {
    const bool du_zero = tol.is_zero_vector(d.du), dv_zero = tol.is_zero_vector(d.dv);
    if (!du_zero && !dv_zero && !tol.parallel(d.du, d.dv)) {
        return d.du.cross(d.dv).normalized();
    }
    Vector3 n = Vector3::Zero();
    if (du_zero && !dv_zero) {
        const double into = tol.same_parameter(v, dom.v.hi) ? -1.0 : 1.0;
        n = into * d.duv.cross(d.dv);
    } else if (dv_zero && !du_zero) {
        const double into = tol.same_parameter(u, dom.u.hi) ? -1.0 : 1.0;
        n = into * d.du.cross(d.duv);
    }
    if (!(n.squaredNorm() > 0.0)) {  // nothing to normalise: the normal is undefined here
        return std::nullopt;
    }
    return n.normalized();
}

}  // namespace brepscope::detail
