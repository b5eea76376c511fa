#include "brepscope/kernel/bspline_patches.hpp"

#include "brepscope/kernel/knot_vector.hpp"

namespace brepscope {

BSplinePatches::BSplinePatches(const BSplineSurface& s)
    : s_(&s), power_form_(s.u_degree() <= kMaxDegree && s.v_degree() <= kMaxDegree) {}

const BSplinePatches::Patch& BSplinePatches::patch(int su, int sv) const {
    if (index_.empty()) {
        index_.assign(s_->u_knots().size() * s_->v_knots().size(), 0);
    }
    int& at =
        index_[static_cast<std::size_t>(sv) * s_->u_knots().size() + static_cast<std::size_t>(su)];
    if (at > 0) {
        return patches_[static_cast<std::size_t>(at - 1)];
    }
    const int p = s_->u_degree(), q = s_->v_degree();
    const std::vector<double>& uk = s_->u_knots();
    const std::vector<double>& vk = s_->v_knots();
    Patch out;
    out.u0 = uk[static_cast<std::size_t>(su)];
    out.hu = uk[static_cast<std::size_t>(su + 1)] - out.u0;
    out.v0 = vk[static_cast<std::size_t>(sv)];
    out.hv = vk[static_cast<std::size_t>(sv + 1)] - out.v0;
    // The span's basis polynomials by their Taylor coefficients at its start (all
    // derivatives there, from the span's own side): bu[a][k] = N_a^(k)(u0) hu^k / k!.
    double du[kN * kN], dv[kN * kN];
    knots::basis_derivatives(uk, p, su, out.u0, p, du);
    knots::basis_derivatives(vk, q, sv, out.v0, q, dv);
    double bu[kN][kN] = {}, bv[kN][kN] = {};
    double scale = 1.0;
    for (int k = 0; k <= p; ++k) {
        for (int a = 0; a <= p; ++a) {
            bu[a][k] = du[k * (p + 1) + a] * scale;
        }
        scale *= out.hu / (k + 1);
    }
    scale = 1.0;
    for (int l = 0; l <= q; ++l) {
        for (int b = 0; b <= q; ++b) {
            bv[b][l] = dv[l * (q + 1) + b] * scale;
        }
        scale *= out.hv / (l + 1);
    }
    const bool rational = !s_->weights().empty();
    for (int a = 0; a <= p; ++a) {
        for (int b = 0; b <= q; ++b) {
            const int i = su - p + a, j = sv - q + b;
            const double w = rational ? s_->weight(i, j) : 1.0;
            const Point3& pole = s_->pole(i, j);
            const double pw[4] = {w * pole.x(), w * pole.y(), w * pole.z(), w};
            for (int k = 0; k <= p; ++k) {
                for (int l = 0; l <= q; ++l) {
                    const double n = bu[a][k] * bv[b][l];
                    for (int c = 0; c < 4; ++c) {
                        out.c[k][l][c] += n * pw[c];
                    }
                }
            }
        }
    }
    patches_.push_back(out);
    at = static_cast<int>(patches_.size());
    return patches_.back();
}

SurfaceDerivatives BSplinePatches::first_derivatives(double u_in, double v_in) const {
    if (!power_form_) {
        return s_->first_derivatives(u_in, v_in);
    }
    const SurfaceDomain dom = s_->domain();
    const double u = s_->is_u_periodic() ? dom.u.wrap(u_in) : u_in;
    const double v = s_->is_v_periodic() ? dom.v.wrap(v_in) : v_in;
    const int p = s_->u_degree(), q = s_->v_degree();
    const int su = knots::find_span(s_->u_knots(), p, u);
    const int sv = knots::find_span(s_->v_knots(), q, v);
    const Patch& pt = patch(su, sv);
    if (!(pt.hu > 0.0) || !(pt.hv > 0.0)) {
        return s_->first_derivatives(u_in, v_in);
    }
    const double s = (u - pt.u0) / pt.hu, t = (v - pt.v0) / pt.hv;
    // Horner in t for each power of s (value and t-derivative), then in s.
    double f[4] = {}, fs[4] = {}, ft[4] = {};
    for (int k = p; k >= 0; --k) {
        double r[4], rt[4] = {};
        for (int c = 0; c < 4; ++c) {
            r[c] = pt.c[k][q][c];
        }
        for (int l = q - 1; l >= 0; --l) {
            for (int c = 0; c < 4; ++c) {
                rt[c] = rt[c] * t + r[c];
                r[c] = r[c] * t + pt.c[k][l][c];
            }
        }
        for (int c = 0; c < 4; ++c) {
            fs[c] = fs[c] * s + f[c];
            f[c] = f[c] * s + r[c];
            ft[c] = ft[c] * s + rt[c];
        }
    }
    const double iu = 1.0 / pt.hu, iv = 1.0 / pt.hv;
    const Vector3 pw(f[0], f[1], f[2]);
    const Vector3 pu = Vector3(fs[0], fs[1], fs[2]) * iu;
    const Vector3 pv = Vector3(ft[0], ft[1], ft[2]) * iv;
    SurfaceDerivatives out{pw, pu, pv, Vector3::Zero(), Vector3::Zero(), Vector3::Zero()};
    if (!s_->weights().empty()) {
        const double w = f[3], wu = fs[3] * iu, wv = ft[3] * iv;
        out.point = pw / w;
        out.du = (pu - wu * out.point) / w;
        out.dv = (pv - wv * out.point) / w;
    }
    return out;
}

}  // namespace brepscope
