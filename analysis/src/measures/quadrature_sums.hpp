#pragma once

// What one rule's points add up to on a face (Sums, PointBatch) and how the error of the
// highest of three rules is estimated from their differences (rule_error).

#include <algorithm>
#include <array>
#include <cstddef>

#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/types.hpp"
#include "periods.hpp"

namespace brepscope::analysis::measures::detail {

// The error estimate compares rules of n, n - 2 and n - 4 points per direction. A Gauss
// rule on a smooth (analytic) integrand converges geometrically, each two points more
// multiplying the error by about the same rate q: |I(n) - I(n-2)| is then about the error
// of I(n-2), and q is seen as the ratio of the last two differences, so the error of I(n)
// is about q |I(n) - I(n-2)|. Where the differences do not shrink by at least
// kEvidentRate (not yet converging, or an integrand with a kink) the estimate stays the
// plain difference, which bounds the lower rule's error; where they do, the extrapolated
// error is taken kRateSafety times over (on nist_ctc_02 that covers the true error of all
// but a few dozen of its 1,800 B-spline triangles taken one by one, and their sum 13 times
// over, where the plain difference overstates it 600 times).
constexpr int kErrorRuleDrop = 2;
constexpr double kEvidentRate = 0.1;
constexpr double kRateSafety = 10.0;
// No estimate claims less than this fraction of the value: the round-off of adding a rule's
// dozens of terms, whose (u, v) coordinates can be far larger than the piece they span
// (1e-12 is some 4,500 units of round-off, a hundredth of the default accuracy target).
constexpr double kRoundOffFraction = 1e-12;

// The error of the highest of three rules' values from the differences between them (step:
// the highest and the middle one; before: the middle and the lowest, used only when rated).
inline double rule_error(double step, double before, bool rated, double magnitude) {
    double error = step;
    if (rated) {
        if (before > 0.0 && step <= kEvidentRate * before) {
            error = kRateSafety * step * (step / before);
        }
    }
    return std::max(error, kRoundOffFraction * magnitude);
}

struct Sums {
    double area = 0.0;
    Vector3 moment = Vector3::Zero();
    double flux = 0.0;
    Vector3 second = Vector3::Zero();
    Vector3 normal = Vector3::Zero();      // ∫ n dA: what moving the reference needs
    Vector3 first_flux = Vector3::Zero();  // (∫ r_x n_x dA, ...)

    void add(const SurfaceDerivatives& d, const Point3& ref, double sense, double w) {
        const Vector3 n = d.du.cross(d.dv);
        const double j = n.norm();
        const Vector3 r = d.point - ref;
        area += w * j;
        moment += (w * j) * r;
        flux += w * sense * r.dot(n);
        second += (w * sense) * r.cwiseProduct(r).cwiseProduct(n);
        normal += (w * sense) * n;
        first_flux += (w * sense) * r.cwiseProduct(n);
    }
    void add(const Sums& o, double scale) {
        area += scale * o.area;
        moment += scale * o.moment;
        flux += scale * o.flux;
        second += scale * o.second;
        normal += scale * o.normal;
        first_flux += scale * o.first_flux;
    }
};

// A rule's points added to `out` in order, a batch at a time: the surface is evaluated at a
// batch's points first, then the sums run over them with their accumulators in registers
// (added one at a time between evaluations, which are calls, they go through memory). The
// arithmetic, and so every bit of the sums, is add()'s point by point.
class PointBatch {
  public:
    PointBatch(const detail::FaceSurface& s, const Point3& ref, double sense, Sums& out)
        : s_(&s), ref_(&ref), sense_(sense), out_(&out) {}
    PointBatch(const PointBatch&) = delete;
    PointBatch& operator=(const PointBatch&) = delete;
    ~PointBatch() { flush(); }

    void add(const Point2& p, double w) {
        d_[n_] = s_->first_derivatives(p);
        w_[n_] = w;
        if (++n_ == kSize) {
            flush();
        }
    }

  private:
    static constexpr std::size_t kSize = 32;
    void flush() {
        Sums acc = *out_;
        for (std::size_t k = 0; k < n_; ++k) {
            acc.add(d_[k], *ref_, sense_, w_[k]);
        }
        *out_ = acc;
        n_ = 0;
    }

    const detail::FaceSurface* s_;
    const Point3* ref_;
    double sense_;
    Sums* out_;
    std::size_t n_ = 0;
    std::array<SurfaceDerivatives, kSize> d_;
    std::array<double, kSize> w_;
};

// What the estimates compare of a rule's sums.
struct Estimated {
    double area = 0.0, flux = 0.0;
    Vector3 second = Vector3::Zero();
    Estimated() = default;
    explicit Estimated(const Sums& s) : area(s.area), flux(s.flux), second(s.second) {}
};

}  // namespace brepscope::analysis::measures::detail
