#pragma once

// Unit normal from partial derivatives, with the limit at a collapsed iso-line. Internal.

#include <optional>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope::detail {

/// Off the surface's singular iso-lines, a partial derivative this many times shorter than
/// the other one is taken for zero (a point where the surface collapses without a recorded
/// singularity). A derivative is a length per unit of parameter, so no linear tolerance
/// decides it: a regular face narrower than the tolerance, or a knot range much longer than
/// the face, has derivatives shorter than the tolerance and is still regular. Round-off in a
/// derivative evaluated from coincident poles is ~1e-16 of the coordinates, which a part
/// spans by a few orders of magnitude; real parametrisations differ in speed by far less
/// than this ratio (a sliver B-spline of the corpus: ~1e-3).
inline constexpr double kNegligibleDerivativeRatio = 1e-10;

/// Which of the partial derivatives at a point are zero, and whether Su x Sv is a normal.
struct DerivativeDegeneracy {
    bool du_zero = false, dv_zero = false;
    bool regular = true;  ///< Su x Sv normalised is the normal
};

/// Derivatives longer than the linear tolerance and not parallel are regular (as they
/// always were, without the look-up of singular iso-lines, which costs a scan of pole rows
/// or two curve evaluations). Otherwise a derivative is zero only on a singular iso-line of
/// the surface, `singular_lines()` (on a u = u0 line of collapse Sv vanishes, on a v = v0
/// line Su), or where it is negligible against the other one (kNegligibleDerivativeRatio).
template <class SingularLines>
DerivativeDegeneracy derivative_degeneracy(const SurfaceDerivatives& d, double u, double v,
                                           const Tolerance& tol,
                                           const SingularLines& singular_lines) {
    const double lu = d.du.norm(), lv = d.dv.norm();
    const bool parallel = tol.parallel(d.du, d.dv);
    if (lu > tol.linear() && lv > tol.linear() && !parallel) {
        return {};
    }
    DerivativeDegeneracy out;
    for (const Singularity& s : singular_lines()) {
        if (s.iso == Singularity::Iso::u_constant && tol.same_parameter(u, s.parameter)) {
            out.dv_zero = true;
        } else if (s.iso == Singularity::Iso::v_constant && tol.same_parameter(v, s.parameter)) {
            out.du_zero = true;
        }
    }
    if (!out.du_zero && !out.dv_zero) {
        out.du_zero = !(lu > kNegligibleDerivativeRatio * lv);
        out.dv_zero = !(lv > kNegligibleDerivativeRatio * lu);
    }
    out.regular = !out.du_zero && !out.dv_zero && !parallel;
    return out;
}

/// Su × Sv normalised. Where Su vanishes (a row collapsed to a point, at v = v0) the normal
/// is the limit from inside the domain: Su(v0 + δ) ≈ δ Suv, so n ∝ ±Suv × Sv, with the sign
/// of δ pointing into the domain; likewise where Sv vanishes. Which derivative vanishes is
/// derivative_degeneracy's decision.
template <class SingularLines>
std::optional<Vector3> normal_from_derivatives(const SurfaceDerivatives& d, double u, double v,
                                               const SurfaceDomain& dom, const Tolerance& tol,
                                               const SingularLines& singular_lines) {
    const DerivativeDegeneracy g = derivative_degeneracy(d, u, v, tol, singular_lines);
    if (g.regular) {
        return d.du.cross(d.dv).normalized();
    }
    Vector3 n = Vector3::Zero();
    if (g.du_zero && !g.dv_zero) {
        const double into = tol.same_parameter(v, dom.v.hi) ? -1.0 : 1.0;
        n = into * d.duv.cross(d.dv);
    } else if (g.dv_zero && !g.du_zero) {
        const double into = tol.same_parameter(u, dom.u.hi) ? -1.0 : 1.0;
        n = into * d.du.cross(d.duv);
    }
    if (!(n.squaredNorm() > 0.0)) {  // nothing to normalise: the normal is undefined here
        return std::nullopt;
    }
    return n.normalized();
}

}  // namespace brepscope::detail
