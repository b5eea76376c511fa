#include "brepscope/kernel/bspline_patches.hpp"

#include "brepscope/kernel/knot_vector.hpp"

namespace brepscope {

namespace {

// knots::find_span's answer for x, tried first at `last` (a span it returned before): where
// knots[last] <= x < knots[last + 1] it is that span, by the same ordering the search uses
// (a NaN fails the test and takes the search).
int span_from(const std::vector<double>& knots, int degree, double x, int& last) {
    if (last >= 0) {
        const auto i = static_cast<std::size_t>(last);
        if (knots[i] <= x && x < knots[i + 1]) {
            return last;
        }
    }
    last = knots::find_span(knots, degree, x);
    return last;
}

}  // namespace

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

namespace {

constexpr int kN = BSplinePatches::kMaxDegree + 1;

// The Horner sums of one patch, with the degrees and the number of homogeneous coordinates
// (3, or 4 with the weight) known at compile time so that the loops unroll; the operations
// and their order are those of the general loop, so the values are the same bit for bit.
// The second-derivative accumulators collect half the second derivative.
template <int Order, int P, int Q, int C>
void horner(const double (&c)[kN][kN][4], double s, double t, double (&f)[4], double (&fs)[4],
            double (&fss)[4], double (&ft)[4], double (&fst)[4], double (&ftt)[4]) {
#pragma GCC unroll 4
    for (int k = P; k >= 0; --k) {
        double r[4], rt[4] = {}, rtt[4] = {};
#pragma GCC unroll 4
        for (int i = 0; i < C; ++i) {
            r[i] = c[k][Q][i];
        }
#pragma GCC unroll 4
        for (int l = Q - 1; l >= 0; --l) {
#pragma GCC unroll 4
            for (int i = 0; i < C; ++i) {
                if constexpr (Order >= 2) {
                    rtt[i] = rtt[i] * t + rt[i];
                }
                rt[i] = rt[i] * t + r[i];
                r[i] = r[i] * t + c[k][l][i];
            }
        }
#pragma GCC unroll 4
        for (int i = 0; i < C; ++i) {
            if constexpr (Order >= 2) {
                fss[i] = fss[i] * s + fs[i];
                fst[i] = fst[i] * s + ft[i];
                ftt[i] = ftt[i] * s + rtt[i];
            }
            fs[i] = fs[i] * s + f[i];
            f[i] = f[i] * s + r[i];
            ft[i] = ft[i] * s + rt[i];
        }
    }
}

template <int Order, int P, int C>
void horner_q(int q, const double (&c)[kN][kN][4], double s, double t, double (&f)[4],
              double (&fs)[4], double (&fss)[4], double (&ft)[4], double (&fst)[4],
              double (&ftt)[4]) {
    switch (q) {
        case 0:
            return horner<Order, P, 0, C>(c, s, t, f, fs, fss, ft, fst, ftt);
        case 1:
            return horner<Order, P, 1, C>(c, s, t, f, fs, fss, ft, fst, ftt);
        case 2:
            return horner<Order, P, 2, C>(c, s, t, f, fs, fss, ft, fst, ftt);
        default:
            return horner<Order, P, 3, C>(c, s, t, f, fs, fss, ft, fst, ftt);
    }
}

template <int Order, int C>
void horner_pq(int p, int q, const double (&c)[kN][kN][4], double s, double t, double (&f)[4],
               double (&fs)[4], double (&fss)[4], double (&ft)[4], double (&fst)[4],
               double (&ftt)[4]) {
    switch (p) {
        case 0:
            return horner_q<Order, 0, C>(q, c, s, t, f, fs, fss, ft, fst, ftt);
        case 1:
            return horner_q<Order, 1, C>(q, c, s, t, f, fs, fss, ft, fst, ftt);
        case 2:
            return horner_q<Order, 2, C>(q, c, s, t, f, fs, fss, ft, fst, ftt);
        default:
            return horner_q<Order, 3, C>(q, c, s, t, f, fs, fss, ft, fst, ftt);
    }
}

}  // namespace

template <int Order>
SurfaceDerivatives BSplinePatches::evaluate(double u_in, double v_in) const {
    static_assert(kMaxDegree == 3, "horner_pq unrolls degrees 0 to 3");
    const SurfaceDomain dom = s_->domain();
    const double u = s_->is_u_periodic() ? dom.u.wrap(u_in) : u_in;
    const double v = s_->is_v_periodic() ? dom.v.wrap(v_in) : v_in;
    const int p = s_->u_degree(), q = s_->v_degree();
    const int su = span_from(s_->u_knots(), p, u, last_su_);
    const int sv = span_from(s_->v_knots(), q, v, last_sv_);
    const Patch& pt = patch(su, sv);
    const double s = (u - pt.u0) / pt.hu, t = (v - pt.v0) / pt.hv;
    // Horner in t for each power of s (the value and its t-derivatives), then in s.
    double f[4] = {}, fs[4] = {}, fss[4] = {}, ft[4] = {}, fst[4] = {}, ftt[4] = {};
    if (s_->weights().empty()) {
        horner_pq<Order, 3>(p, q, pt.c, s, t, f, fs, fss, ft, fst, ftt);
    } else {
        horner_pq<Order, 4>(p, q, pt.c, s, t, f, fs, fss, ft, fst, ftt);
    }
    const double iu = 1.0 / pt.hu, iv = 1.0 / pt.hv;
    const auto vec = [](const double* x, double scale) {
        return Vector3(x[0] * scale, x[1] * scale, x[2] * scale);
    };
    SurfaceDerivatives out{vec(f, 1.0),     vec(fs, iu),     vec(ft, iv),
                           Vector3::Zero(), Vector3::Zero(), Vector3::Zero()};
    if constexpr (Order >= 2) {
        out.duu = vec(fss, 2.0 * iu * iu);
        out.duv = vec(fst, iu * iv);
        out.dvv = vec(ftt, 2.0 * iv * iv);
    }
    if (!s_->weights().empty()) {
        const double w = f[3], wu = fs[3] * iu, wv = ft[3] * iv;
        const Vector3 pt3 = out.point / w;
        const Vector3 su_ = (out.du - wu * pt3) / w;
        const Vector3 sv_ = (out.dv - wv * pt3) / w;
        if constexpr (Order >= 2) {
            const double wuu = 2.0 * fss[3] * iu * iu, wuv = fst[3] * iu * iv,
                         wvv = 2.0 * ftt[3] * iv * iv;
            out.duu = (out.duu - 2.0 * wu * su_ - wuu * pt3) / w;
            out.dvv = (out.dvv - 2.0 * wv * sv_ - wvv * pt3) / w;
            out.duv = (out.duv - wu * sv_ - wv * su_ - wuv * pt3) / w;
        }
        out.point = pt3;
        out.du = su_;
        out.dv = sv_;
    }
    return out;
}

SurfaceDerivatives BSplinePatches::first_derivatives(double u, double v) const {
    return power_form_ ? evaluate<1>(u, v) : s_->first_derivatives(u, v);
}

SurfaceDerivatives BSplinePatches::derivatives(double u, double v) const {
    return power_form_ ? evaluate<2>(u, v) : s_->derivatives(u, v);
}

}  // namespace brepscope
