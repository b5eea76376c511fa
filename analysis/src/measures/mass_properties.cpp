#include "brepscope/analysis/measures/mass_properties.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <tuple>

#include "brepscope/kernel/gauss_legendre.hpp"
#include "brepscope/kernel/knot_vector.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "internal.hpp"
#include "measure_face.hpp"
#include "periods.hpp"

namespace brepscope::analysis::measures {

using namespace topology;

namespace {

// The exact boundary of a projected piece (no p-curve) is found by point inversion to this
// parametric accuracy and this fraction of the linear tolerance: a boundary off by δ costs
// perimeter × δ of area, so the Newton iteration runs to near round-off rather than to the
// model's tolerances (its steps stop at 1e-3 of the linear tolerance, 5e-5 mm on a typical
// file: 1e-7 of a small face's area).
constexpr double kBoundaryInversionParametric = 1e-15;
constexpr double kBoundaryInversionLinearFraction = 1e-6;
// Bisections locating where a projected boundary meets a patch border: 2^-40 of the piece.
constexpr int kBorderBisections = 40;
// A kink closer than this fraction to a piece's end is split at the middle instead (the
// child beside it would be a sliver of nothing).
constexpr double kKinkMargin = 1e-6;
// A face re-sampled finer stops at this many boundary nodes (a bound on the work a face
// whose chords keep crossing can cause).
constexpr std::size_t kMaxResampledNodes = 200000;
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
double rule_error(double step, double before, bool rated, double magnitude) {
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

// Collapsed (Duffy) product rule on the triangle a, b, c (counter-clockwise).
void triangle_rule(const detail::FaceSurface& s, const Point2& a, const Point2& b, const Point2& c,
                   const GaussLegendre& g, const Point3& ref, double sense, Sums& out) {
    const Vector2 e1 = b - a, e2 = c - a;
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    PointBatch batch(s, ref, sense, out);
    for (std::size_t j = 0; j < g.x.size(); ++j) {
        const double eta = g.x[j];
        for (std::size_t i = 0; i < g.x.size(); ++i) {
            const double xi = g.x[i];
            const Point2 p = a + (xi * (1.0 - eta)) * e1 + eta * e2;
            const double w = g.w[i] * g.w[j] * (1.0 - eta) * det;
            batch.add(p, w);
        }
    }
}

// The exact boundary between two boundary points of one half-edge: its (u, v) image and
// derivative at fraction tau of the chord.
struct BoundaryCurve {
    const detail::FaceSurface* s;
    const Curve* curve = nullptr;    // projected pieces
    const PCurve* pcurve = nullptr;  // p-curve pieces
    Vector2 offset = Vector2::Zero();
    double t0 = 0.0, t1 = 0.0;
    Point2 a, b;
    // The segment the sliver is taken from: the chord a -> b, or on a near rectangle the
    // stretch of its side beside the piece (see NearRectangle).
    Point2 c0, c1;
    // A sliver beside a near rectangle's side whose base is its image moved straight onto
    // the side (coordinate base_axis set to base_value) rather than c0 -> c1: -1 for none.
    int base_axis = -1;
    double base_value = 0.0;
    // Where the image passes, by tau: the boundary samples of a piece spanning several
    // chords (Newton's starts and the unwrapping follow them); empty for one chord's piece,
    // whose chord serves.
    std::vector<std::pair<double, Point2>> guide;
    const Tolerance* tol;
    // A projected piece whose image is known to be the straight segment s0 -> s1.
    bool straight = false;
    Point2 s0, s1;

    // border_bits, when given, is set to the borders the image lies on there (borders()).
    // start, when given, is where Newton starts for a projected piece (else on the chord).
    void eval(double tau, Point2* uv, Vector2* duv, int* border_bits = nullptr,
              const Point2* start = nullptr) const {
        const double t = t0 + tau * (t1 - t0);
        if (straight) {
            *uv = s0 + tau * (s1 - s0);
            *duv = s1 - s0;
            return;
        }
        if (pcurve) {
            *uv = point(*pcurve, t) + offset;
            *duv = derivative(*pcurve, t) * (t1 - t0);
            return;
        }
        const CurveDerivatives cd = derivatives(*curve, t);
        const Point2 chord = near_point(tau);
        const NearFoot nf = start ? foot_from(*start, cd.point) : foot(tau, cd.point);
        const SurfaceProjection& pr = nf.projection;
        Point2 q(pr.u, pr.v);
        // An edge that leaves its patch (farther than the patch edge allows) projects onto
        // the patch border: there the image runs along the border.
        const bool on_u = on_border(pr.u, 0), on_v = on_border(pr.v, 1);
        if (border_bits) {
            *border_bits = (on_u ? 1 : 0) | (on_v ? 2 : 0);
        }
        q += detail::period_shift(s->periods(), q, chord);
        *uv = q;
        // γ' exactly: differentiating the foot point's conditions (S − C)·Su = (S − C)·Sv = 0
        // along the curve; the residual's curvature terms matter for an edge that runs a
        // little off its surface. On a border, that parameter stays fixed. (The derivatives
        // are the inversion's own at the foot: q differs from it by whole periods.)
        const SurfaceDerivatives& sd = nf.derivatives;
        const Vector3 r = sd.point - cd.point;
        const double huu = sd.du.squaredNorm() + r.dot(sd.duu);
        const double huv = sd.du.dot(sd.dv) + r.dot(sd.duv);
        const double hvv = sd.dv.squaredNorm() + r.dot(sd.dvv);
        const double gu = sd.du.dot(cd.d1), gv = sd.dv.dot(cd.d1);
        Vector2 d = Vector2::Zero();
        if (on_u && on_v) {
            // A patch corner: the image stands still.
        } else if (on_v) {
            d.x() = huu > 0.0 ? gu / huu : 0.0;
        } else if (on_u) {
            d.y() = hvv > 0.0 ? gv / hvv : 0.0;
        } else {
            const double det = huu * hvv - huv * huv;
            if (std::abs(det) > 0.0) {
                d = Vector2(hvv * gu - huv * gv, huu * gv - huv * gu) / det;
            }
        }
        *duv = d * (t1 - t0);
    }

    // A point near the image at tau: on the chord, or between the guide's samples.
    Point2 near_point(double tau) const {
        if (guide.empty()) {
            return a + tau * (b - a);
        }
        const auto after = std::upper_bound(
            guide.begin(), guide.end(), tau,
            [](double x, const std::pair<double, Point2>& g) { return x < g.first; });
        if (after == guide.begin()) {
            return guide.front().second;
        }
        if (after == guide.end()) {
            return guide.back().second;
        }
        const auto& [t_lo, p_lo] = *(after - 1);
        const auto& [t_hi, p_hi] = *after;
        const double f = t_hi > t_lo ? (tau - t_lo) / (t_hi - t_lo) : 0.0;
        return p_lo + f * (p_hi - p_lo);
    }

    // Which borders the image at tau lies on (bit 0: u, bit 1: v); 0 for p-curve pieces.
    int borders(double tau) const {
        if (pcurve || straight) {
            return 0;
        }
        const SurfaceProjection pr = foot(tau, point(*curve, t0 + tau * (t1 - t0))).projection;
        return (on_border(pr.u, 0) ? 1 : 0) | (on_border(pr.v, 1) ? 2 : 0);
    }

    // The foot point on the surface of the projected piece's point c at tau: the boundary
    // runs near its chord, so Newton from the chord's point.
    NearFoot foot(double tau, const Point3& c) const { return foot_from(near_point(tau), c); }
    // The same from a point near the image.
    NearFoot foot_from(const Point2& near, const Point3& c) const {
        const Point2 guess = s->wrapped(near);
        const Tolerance inversion =
            tol->with_parametric(kBoundaryInversionParametric)
                .with_linear(kBoundaryInversionLinearFraction * tol->linear());
        if (const BSplinePatches* patches = s->patches()) {
            return near_foot(*patches, c, guess.x(), guess.y(), inversion, tol->linear());
        }
        return near_foot(s->surface(), c, guess.x(), guess.y(), inversion, tol->linear());
    }

    // Where in (lo, hi) the image reaches or leaves a border, when its ends differ (the
    // image has a kink there, which a Gauss rule across converges to only slowly); nullopt
    // when they do not.
    std::optional<double> border_change(double lo, double hi) const {
        return border_change(lo, hi, borders(lo), borders(hi), kBorderBisections);
    }
    // The same where the borders at lo and hi are known, in so many bisections.
    std::optional<double> border_change(double lo, double hi, int at_lo, int at_hi,
                                        int bisections) const {
        if (at_lo == at_hi) {
            return std::nullopt;
        }
        for (int i = 0; i < bisections; ++i) {
            const double mid = 0.5 * (lo + hi);
            if (borders(mid) == at_lo) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return 0.5 * (lo + hi);
    }

    // Whether parameter x of direction dir (0: u, 1: v) lies on a border of the surface's
    // bounded, open domain, where projection clamps.
    bool on_border(double x, int dir) const {
        if (s->periods().closed(dir)) {
            return false;
        }
        const Interval& range = dir == 0 ? s->domain().u : s->domain().v;
        return range.is_bounded() &&
               (tol->same_parameter(x, range.lo) || tol->same_parameter(x, range.hi));
    }
};

// The knot lines of a piecewise smooth surface (B-spline knots, a swept B-spline's), by
// parameter direction, with the direction's period where it is closed.
struct KnotLines {
    std::vector<double> at[2];
    double period[2] = {0.0, 0.0};
};

// Calls visit(line) for every knot line of direction axis, and every copy of one a whole
// number of periods away, that can fall inside [lo, hi] (the caller tests where it falls).
template <class Visit>
void knot_lines_near(const KnotLines& lines, int axis, double lo, double hi, Visit&& visit) {
    const std::vector<double>& at = lines.at[axis];
    if (at.empty()) {
        return;
    }
    const double period = lines.period[axis];
    const double m0 = period > 0.0 ? std::floor((lo - at.back()) / period) : 0.0;
    const double m1 = period > 0.0 ? std::ceil((hi - at.front()) / period) : 0.0;
    // The lines are sorted: only those near [lo, hi] are visited, a little wider than the
    // shifted interval so that rounding of k + m × period loses none.
    const double slack = 1e-9 * (std::abs(lo) + std::abs(hi) + period);
    for (double m = m0; m <= m1; m += 1.0) {
        const double shift = m * period;
        auto it = std::lower_bound(at.begin(), at.end(), lo - shift - slack);
        for (; it != at.end() && *it <= hi - shift + slack; ++it) {
            visit(*it + shift);
        }
    }
}

// Fractions s in (margin, 1 - margin) at which x0 + s (x1 - x0) meets a knot line of
// direction axis, appended to out.
void line_crossings(const KnotLines& lines, int axis, double x0, double x1, double margin,
                    std::vector<double>& out) {
    if (!(std::abs(x1 - x0) > 0.0)) {
        return;
    }
    knot_lines_near(lines, axis, std::min(x0, x1), std::max(x0, x1), [&](double line) {
        const double f = (line - x0) / (x1 - x0);
        if (f > margin && f < 1.0 - margin) {
            out.push_back(f);
        }
    });
}

// A boundary curve's image node after node along tau: each node's image starts Newton from
// the last one's, moved along its tangent (nearer than the chord, so the inversion takes
// fewer steps).
struct ImageWalk {
    bool have_last = false;
    double last_tau = 0.0;
    Point2 last_gamma = Point2::Zero();
    Vector2 last_dgamma = Vector2::Zero();

    void next(const BoundaryCurve& bc, double tau, Point2* gamma, Vector2* dgamma,
              int* borders) {
        const Point2 predicted = last_gamma + (tau - last_tau) * last_dgamma;
        bc.eval(tau, gamma, dgamma, borders, have_last ? &predicted : nullptr);
        have_last = true;
        last_tau = tau;
        last_gamma = *gamma;
        last_dgamma = *dgamma;
    }
};

// ∫∫ g over the map x(tau, lambda) = c(tau) + lambda (γ(tau) − c(tau)) with its signed
// Jacobian, for tau in [tau0, tau1]: the region between the chord and the exact boundary.
// Where the segment from c(tau) to γ(tau) crosses a knot line (lines, if any), the λ rule
// runs on each side of it: the integrand kinks there.
// Returns whether the image's nodes disagree on which patch borders they lie on (the image
// kinks between them).
bool sliver_rule(const detail::FaceSurface& s, const BoundaryCurve& bc, double tau0, double tau1,
                 const GaussLegendre& gt, const GaussLegendre& gl, const Point3& ref, double sense,
                 const KnotLines* lines, Sums& out) {
    int any_border = 0, all_borders = 3;
    const Vector2 chord = bc.c1 - bc.c0;
    const double span = tau1 - tau0;
    PointBatch batch(s, ref, sense, out);
    std::vector<double> cuts;  // where a segment meets a knot line, as fractions of it
    ImageWalk walk;
    for (std::size_t i = 0; i < gt.x.size(); ++i) {
        const double tau = tau0 + span * gt.x[i];
        Point2 gamma;
        Vector2 dgamma;
        int borders = 0;
        walk.next(bc, tau, &gamma, &dgamma, &borders);
        any_border |= borders;
        all_borders &= borders;
        Point2 c = bc.c0 + tau * chord;
        Vector2 dc = chord;
        if (bc.base_axis >= 0) {
            c = gamma;
            c[bc.base_axis] = bc.base_value;
            dc = dgamma;
            dc[bc.base_axis] = 0.0;
        }
        const Vector2 dl = gamma - c;
        cuts.clear();
        if (lines) {
            line_crossings(*lines, 0, c.x(), gamma.x(), 0.0, cuts);
            line_crossings(*lines, 1, c.y(), gamma.y(), 0.0, cuts);
            std::sort(cuts.begin(), cuts.end());
        }
        for (std::size_t part = 0; part <= cuts.size(); ++part) {
            const double l0 = part == 0 ? 0.0 : cuts[part - 1];
            const double l1 = part == cuts.size() ? 1.0 : cuts[part];
            for (std::size_t j = 0; j < gl.x.size(); ++j) {
                const double lambda = l0 + (l1 - l0) * gl.x[j];
                const Vector2 dtau = (1.0 - lambda) * dc + lambda * dgamma;
                const double det = dtau.x() * dl.y() - dtau.y() * dl.x();
                const Point2 p = c + lambda * dl;
                batch.add(p, span * gt.w[i] * (l1 - l0) * gl.w[j] * det);
            }
        }
    }
    return any_border != all_borders;
}

// A plane face by Green's theorem: ∬_D g du dv = ∮ G dv round the loops (each running with
// the domain on its left, as a valid face's do), where G(u, v) = ∫ g(s, v) ds from u_ref to u
// and u_ref is any constant of the loop (its terms over a closed loop cancel). On a plane
// every integrand g of Sums is a polynomial of degree at most 2 in (u, v), so the inner
// integral is exact with 2 points, and along a straight piece so is the outer one (G is
// cubic there). Only curved pieces need a rule of their own, and no triangle nor sliver is
// needed: the boundary is integrated exactly where it runs.
void green_inner(PointBatch& batch, const Point2& uv, double u_ref, double w,
                 const GaussLegendre& inner) {
    const double du = uv.x() - u_ref;
    for (std::size_t k = 0; k < inner.x.size(); ++k) {
        batch.add(Point2(u_ref + du * inner.x[k], uv.y()), w * du * inner.w[k]);
    }
}

// ∫ G dv along bc's image for tau in [tau0, tau1] by the rule gt.
void green_rule(const detail::FaceSurface& s, const BoundaryCurve& bc, double tau0, double tau1,
                const GaussLegendre& gt, const GaussLegendre& inner, double u_ref,
                const Point3& ref, double sense, Sums& out) {
    const double span = tau1 - tau0;
    PointBatch batch(s, ref, sense, out);
    ImageWalk walk;
    for (std::size_t i = 0; i < gt.x.size(); ++i) {
        const double tau = tau0 + span * gt.x[i];
        Point2 gamma;
        Vector2 dgamma;
        walk.next(bc, tau, &gamma, &dgamma, nullptr);
        green_inner(batch, gamma, u_ref, span * gt.w[i] * dgamma.y(), inner);
    }
}

// The same along the straight segment a -> b, exactly (rule: the 2-point one).
void green_segment(const detail::FaceSurface& s, const Point2& a, const Point2& b,
                   const GaussLegendre& rule, double u_ref, const Point3& ref, double sense,
                   Sums& out) {
    const Vector2 d = b - a;
    PointBatch batch(s, ref, sense, out);
    for (std::size_t i = 0; i < rule.x.size(); ++i) {
        green_inner(batch, a + rule.x[i] * d, u_ref, rule.w[i] * d.y(), rule);
    }
}

bool same_uv(const Point2& a, const Point2& b, const Tolerance& tol) {
    return tol.same_parameter(a.x(), b.x()) && tol.same_parameter(a.y(), b.y());
}

// Crossings of a face's boundary chords whose share of the face's (u, v) area is at most
// this fraction change nothing the quadrature's own accuracy target would notice: where two
// boundary curves meet tangentially (a cusp) their chords may cross a round-off apart.
constexpr double kHarmlessCrossingFraction = 1e-10;

// Crossings that a finer sampling leaves with at least this share of the area they could
// misplace are not the sampling's.
constexpr double kPersistentCrossing = 0.9;
// The round-off allowed between the loops' signed areas and the triangles' areas, in units of
// the machine epsilon times the sum of the shoelace terms' magnitudes (both sums are exact up
// to a few rounding errors per term; triangles re-add the same terms in another order).
constexpr double kShoelaceRoundOff = 64.0;

// Chords of a face's boundary polygons in (u, v) that cross another chord, and the area that
// can be misplaced there ((u, v) area times the surface's area element at the crossing: at
// a pole, where (u, v) area is no area, nothing).
struct ChordCrossings {
    std::size_t chords = 0;
    double area = 0.0;
};

double shoelace(const std::vector<Point2>& p, std::size_t from, std::size_t to, const Point2& x) {
    // The polygon x, p[from], ..., p[to] (indices modulo p.size()).
    const std::size_t n = p.size();
    double twice = 0.0;
    Point2 prev = x;
    for (std::size_t k = from;; k = (k + 1) % n) {
        twice += prev.x() * p[k].y() - p[k].x() * prev.y();
        prev = p[k];
        if (k == to % n) {
            break;
        }
    }
    twice += prev.x() * x.y() - x.x() * prev.y();
    return 0.5 * twice;
}

// The area two simple polygons share, from their boundaries (Green's theorem): each taken
// counter-clockwise, the parts of either boundary inside the other bound the intersection.
// An edge is cut wherever another edge comes within round-off of crossing it: a cut too many
// only splits a part, a cut missed (a crossing at a vertex, read a round-off beyond both of
// its edges) joins an inside part to an outside one. Coordinates are taken from the first
// polygon's first point, so a part read on the wrong side near there weighs little. Every
// pair of edges is tried: it is for the rare loops that cross.
double intersection_area(const std::vector<Point2>& a_in, const std::vector<Point2>& b_in) {
    if (a_in.size() < 3 || b_in.size() < 3) {
        return 0.0;
    }
    const Point2 origin = a_in.front();
    const auto ccw = [&](const std::vector<Point2>& p) {
        std::vector<Point2> q;
        for (const Point2& x : p) {
            q.push_back(Point2(x - origin));
        }
        double twice = 0.0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const Point2& u = q[i];
            const Point2& v = q[(i + 1) % q.size()];
            twice += u.x() * v.y() - v.x() * u.y();
        }
        if (twice < 0.0) {
            std::reverse(q.begin(), q.end());
        }
        return q;
    };
    const std::vector<Point2> a = ccw(a_in), b = ccw(b_in);
    const auto inside = [](const std::vector<Point2>& p, const Point2& x) {
        bool in = false;
        for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
            if ((p[i].y() > x.y()) != (p[j].y() > x.y()) &&
                x.x() <
                    p[j].x() + (x.y() - p[j].y()) * (p[i].x() - p[j].x()) / (p[i].y() - p[j].y())) {
                in = !in;
            }
        }
        return in;
    };
    const auto cross = [](const Vector2& e, const Vector2& f) {
        return e.x() * f.y() - e.y() * f.x();
    };
    constexpr double kSlack = 1e-9;  // of an edge's parameter, and of parallelism
    // Each pair of edges is tested once and cuts both, so the two boundaries agree on where
    // they cross. Edges along one line (polygons sampled alike about a point they share:
    // a hole touching the rim) overlap instead: a stretch both boundaries run the same way
    // bounds the intersection once (taken from the first polygon), a stretch they run
    // opposite ways not at all.
    struct Overlap {
        double lo, hi;
        bool same_way;
    };
    std::vector<std::vector<double>> cuts_a(a.size()), cuts_b(b.size());
    std::vector<std::vector<Overlap>> along_a(a.size()), along_b(b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Point2& s0 = a[i];
        const Vector2 d = a[(i + 1) % a.size()] - s0;
        for (std::size_t j = 0; j < b.size(); ++j) {
            const Point2& t0 = b[j];
            const Vector2 e = b[(j + 1) % b.size()] - t0;
            const double den = cross(d, e);
            if (std::abs(den) <= kSlack * d.norm() * e.norm()) {
                if (std::abs(cross(t0 - s0, d)) > kSlack * d.norm() * (d.norm() + e.norm())) {
                    continue;  // parallel, apart
                }
                const double dd = d.squaredNorm(), ee = e.squaredNorm();
                if (!(dd > 0.0) || !(ee > 0.0)) {
                    continue;  // a zero-length edge overlaps nothing
                }
                const double u0 = (t0 - s0).dot(d) / dd, u1 = (t0 + e - s0).dot(d) / dd;
                const double lo = std::max(0.0, std::min(u0, u1)),
                             hi = std::min(1.0, std::max(u0, u1));
                if (!(hi > lo)) {
                    continue;
                }
                const bool same = d.dot(e) > 0.0;
                const double w_lo = (s0 + lo * d - t0).dot(e) / ee,
                             w_hi = (s0 + hi * d - t0).dot(e) / ee;
                cuts_a[i].insert(cuts_a[i].end(), {lo, hi});
                along_a[i].push_back({lo, hi, same});
                const double b_lo = std::clamp(std::min(w_lo, w_hi), 0.0, 1.0),
                             b_hi = std::clamp(std::max(w_lo, w_hi), 0.0, 1.0);
                cuts_b[j].insert(cuts_b[j].end(), {b_lo, b_hi});
                along_b[j].push_back({b_lo, b_hi, same});
                continue;
            }
            const double t = cross(t0 - s0, e) / den, w = cross(t0 - s0, d) / den;
            if (t > -kSlack && t < 1.0 + kSlack && w > -kSlack && w < 1.0 + kSlack) {
                cuts_a[i].push_back(std::clamp(t, 0.0, 1.0));
                cuts_b[j].push_back(std::clamp(w, 0.0, 1.0));
            }
        }
    }
    // Twice the area swept by p's edges where they bound the intersection.
    const auto part = [&](const std::vector<Point2>& p, std::vector<std::vector<double>>& cuts,
                          const std::vector<std::vector<Overlap>>& along,
                          const std::vector<Point2>& q, bool first) {
        double twice = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Point2& s0 = p[i];
            const Vector2 d = p[(i + 1) % p.size()] - s0;
            std::vector<double>& c = cuts[i];
            c.push_back(0.0);
            c.push_back(1.0);
            std::sort(c.begin(), c.end());
            for (std::size_t k = 0; k + 1 < c.size(); ++k) {
                if (!(c[k + 1] > c[k])) {
                    continue;
                }
                const double mid = 0.5 * (c[k] + c[k + 1]);
                bool counts = false, decided = false;
                for (const Overlap& o : along[i]) {
                    if (mid > o.lo && mid < o.hi) {
                        counts = first && o.same_way;
                        decided = true;
                        break;
                    }
                }
                const Point2 x0 = s0 + c[k] * d, x1 = s0 + c[k + 1] * d;
                if (decided ? counts : inside(q, Point2(0.5 * (x0 + x1)))) {
                    twice += x0.x() * x1.y() - x1.x() * x0.y();
                }
            }
        }
        return twice;
    };
    return 0.5 * (part(a, cuts_a, along_a, b, true) + part(b, cuts_b, along_b, a, false));
}

// Crossings at a point farther than the parametric tolerance from all four of the chords'
// ends (samples a round-off apart, as a B-spline's nearly repeated knots give, meet their
// neighbours only at such ends). Chord i of a loop runs from its point i to point i + 1. Two
// chords of one loop crossing at x cut it in two, x, p[i + 1], ..., p[j] and the rest: the
// smaller is what changes sides; chords of two loops can misplace the smaller loop. A sweep
// in u over the chords' extents, so n chords cost about n log n.
template <class Jacobian>
ChordCrossings crossing_chords(const std::vector<std::vector<Point2>>& loops,
                               const Jacobian& jacobian, const Tolerance& tol) {
    ChordCrossings out;
    struct Chord {
        std::size_t loop, i;
        Point2 a, b;
    };
    std::vector<Chord> chords;
    std::vector<double> loop_area;
    for (std::size_t l = 0; l < loops.size(); ++l) {
        const std::vector<Point2>& p = loops[l];
        const std::size_t n = p.size();
        double twice = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const Point2& a = p[i];
            const Point2& b = p[(i + 1) % n];
            twice += a.x() * b.y() - b.x() * a.y();
            if (!same_uv(a, b, tol)) {
                chords.push_back({l, i, a, b});
            }
        }
        loop_area.push_back(0.5 * twice);
    }
    std::vector<std::size_t> order(chords.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    const auto lo_u = [&](std::size_t i) { return std::min(chords[i].a.x(), chords[i].b.x()); };
    const auto hi_u = [&](std::size_t i) { return std::max(chords[i].a.x(), chords[i].b.x()); };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return lo_u(a) < lo_u(b); });
    const auto orient = [](const Point2& a, const Point2& b, const Point2& c) {
        const Vector2 e = b - a, f = c - a;
        return e.x() * f.y() - e.y() * f.x();
    };
    std::vector<bool> crossed(chords.size(), false);
    struct Between {
        std::size_t loop_a, loop_b;
        Point2 x;
    };
    std::vector<Between> between;  // crossings of two loops, loop_a < loop_b
    for (std::size_t k = 0; k < order.size(); ++k) {
        const Chord& ci = chords[order[k]];
        const Point2 &a = ci.a, &b = ci.b;
        for (std::size_t l = k + 1; l < order.size() && lo_u(order[l]) <= hi_u(order[k]); ++l) {
            const Chord& cj = chords[order[l]];
            const Point2 &c = cj.a, &d = cj.b;
            if (std::max(c.y(), d.y()) < std::min(a.y(), b.y()) ||
                std::max(a.y(), b.y()) < std::min(c.y(), d.y())) {
                continue;
            }
            const double d1 = orient(c, d, a), d2 = orient(c, d, b);
            const double d3 = orient(a, b, c), d4 = orient(a, b, d);
            if (!((d1 < 0.0 && d2 > 0.0) || (d1 > 0.0 && d2 < 0.0)) ||
                !((d3 < 0.0 && d4 > 0.0) || (d3 > 0.0 && d4 < 0.0))) {
                continue;
            }
            const Point2 x = a + (d1 / (d1 - d2)) * (b - a);
            if (same_uv(x, a, tol) || same_uv(x, b, tol) || same_uv(x, c, tol) ||
                same_uv(x, d, tol)) {
                continue;
            }
            crossed[order[k]] = true;
            crossed[order[l]] = true;
            if (ci.loop == cj.loop) {
                const std::size_t i = std::min(ci.i, cj.i), j = std::max(ci.i, cj.i);
                const double part = shoelace(loops[ci.loop], i + 1, j, x);
                out.area +=
                    jacobian(x) * std::min(std::abs(part), std::abs(loop_area[ci.loop] - part));
            } else {
                between.push_back({std::min(ci.loop, cj.loop), std::max(ci.loop, cj.loop), x});
            }
        }
    }
    // Two loops crossing each other: one of them was meant inside the other (a hole in the
    // outer loop) or beside it (two holes), and what their polygons misplace is the smaller
    // loop's part on the wrong side of the other: the smaller of their intersection and the
    // smaller loop less it. (Counting the pieces between consecutive crossings instead fails
    // where loops touch at a shared vertex, a hole tangent to the outer boundary: a crossing
    // at the vertex is not one, and an odd count leaves no pairing.)
    std::stable_sort(between.begin(), between.end(), [](const Between& p, const Between& q) {
        return std::tie(p.loop_a, p.loop_b) < std::tie(q.loop_a, q.loop_b);
    });
    for (std::size_t g = 0; g < between.size();) {
        std::size_t h = g;
        while (h < between.size() && between[h].loop_a == between[g].loop_a &&
               between[h].loop_b == between[g].loop_b) {
            ++h;
        }
        const std::size_t la = between[g].loop_a, lb = between[g].loop_b;
        const double common = intersection_area(loops[la], loops[lb]);
        const double smaller = std::min(std::abs(loop_area[la]), std::abs(loop_area[lb]));
        // Polygons that touch along a stretch (a sample of one on a chord of the other) can
        // defeat the boundary classification; an intersection it cannot have says so, and
        // the whole smaller loop is then what may be misplaced.
        const double slack = 1e-9 * std::max(smaller, 1e-300);
        const bool sound = common > -slack && common < smaller + slack;
        out.area += jacobian(between[g].x) *
                    (sound ? std::max(0.0, std::min(common, smaller - common)) : smaller);
        g = h;
    }
    out.chords = static_cast<std::size_t>(std::count(crossed.begin(), crossed.end(), true));
    return out;
}

// Whether the piece t0..t1 of curve c has a straight (u, v) image on the elementary surface
// s of revolution (cylinder, cone, sphere, torus). Projection onto such a surface keeps a
// point's half-plane through the axis and, on a circle about the axis, its height along
// the profile (both by symmetry), so the image is an iso-parametric line where the piece
// is a circle about the axis (a parallel, v constant), or lies in one half-plane through
// the axis (a ruling line, a torus's meridian circle: u constant). Judged at the accuracy
// the exact boundary is found with elsewhere (kBoundaryInversionLinearFraction of the
// linear tolerance): a piece within the model's tolerance of such a line, but not that
// close, keeps its sliver.
bool along_iso_line(const Curve& c, double t0, double t1, const Surface& s,
                    const Tolerance& model_tol) {
    if (!std::holds_alternative<CylindricalSurface>(s) &&
        !std::holds_alternative<ConicalSurface>(s) &&
        !std::holds_alternative<SphericalSurface>(s) &&
        !std::holds_alternative<ToroidalSurface>(s)) {
        return false;
    }
    const std::optional<Axis> axis = rotation_axis(s);
    if (!axis) {
        return false;
    }
    const Tolerance tol =
        model_tol.with_linear(kBoundaryInversionLinearFraction * model_tol.linear());
    const Vector3& d = axis->direction;
    // The part of x - origin normal to the axis.
    const auto radial = [&](const Point3& x) {
        const Vector3 r = x - axis->origin;
        return Vector3(r - r.dot(d) * d);
    };
    if (const auto* circle = std::get_if<Circle>(&c)) {
        const Vector3& n = circle->axis();
        const double r = circle->radius();
        // A parallel: centred on the axis, in a plane normal to it.
        if (tol.is_zero(axis->distance(circle->center())) && tol.is_zero(n.cross(d).norm() * r)) {
            return true;
        }
        // A circle in a plane through the axis that does not reach it.
        return tol.is_zero(std::abs(n.dot(d)) * r) &&
               tol.is_zero(std::abs((circle->center() - axis->origin).dot(n))) &&
               axis->distance(circle->center()) > r + tol.linear();
    }
    if (std::holds_alternative<Line>(c)) {
        // Both ends, and so the segment, in one half-plane through the axis.
        const Point3 a = point(c, t0), b = point(c, t1);
        const Vector3 ra = radial(a), rb = radial(b);
        const Vector3 normal = ra.cross(d);
        return !tol.is_zero(ra.norm()) && !tol.is_zero(rb.norm()) && ra.dot(rb) > 0.0 &&
               tol.is_zero(std::abs((b - a).dot(normal)) / normal.norm());
    }
    return false;
}

bool straight_image(const Model& m, const BoundaryPoint& p, UvSource src, const Surface& s) {
    if (src == UvSource::pole || src == UvSource::gap) {
        return true;
    }
    const HalfEdge& he = m.half_edge(p.half_edge);
    if (src == UvSource::pcurve) {
        return std::holds_alternative<PLine>(m.pcurve(he.pcurve));
    }
    const Edge& e = m.edge(he.edge);
    return std::holds_alternative<Plane>(s) && std::holds_alternative<Line>(m.curve(e.curve));
}

// Lines of the (u, v) domain across which the surface is only piecewise smooth: a
// B-spline's knot lines (and their copies a period apart). A Gauss rule across one converges
// only algebraically, on either side spectrally, so the triangles are cut along them.
void add_knots(std::span<const double> knots, const Interval& dom, const Tolerance& tol,
               std::vector<double>& out) {
    for (const double k : knots::distinct(knots, tol).values) {
        if (k >= dom.lo && k <= dom.hi) {
            out.push_back(k);
        }
    }
}

void add_curve_knots(const Curve& c, const Tolerance& tol, std::vector<double>& out) {
    if (const auto* b = std::get_if<BSplineCurve>(&c)) {
        add_knots(b->knots(), knots::domain(b->knots(), b->degree()), tol, out);
    }
}

void add_surface_knots(const Surface& s, const Tolerance& tol, KnotLines& out) {
    if (const auto* b = std::get_if<BSplineSurface>(&s)) {
        add_knots(b->u_knots(), b->domain().u, tol, out.at[0]);
        add_knots(b->v_knots(), b->domain().v, tol, out.at[1]);
    } else if (const auto* r = std::get_if<SurfaceOfRevolution>(&s)) {
        add_curve_knots(r->swept_curve(), tol, out.at[0]);
    } else if (const auto* e = std::get_if<SurfaceOfExtrusion>(&s)) {
        add_curve_knots(e->swept_curve(), tol, out.at[0]);
    } else if (const auto* o = std::get_if<OffsetSurface>(&s)) {
        add_surface_knots(o->basis_holder().surface, tol, out);
    }
}

KnotLines knot_lines(const Surface& s, const detail::Periods& p, const Tolerance& tol) {
    KnotLines out;
    add_surface_knots(s, tol, out);
    std::sort(out.at[0].begin(), out.at[0].end());
    std::sort(out.at[1].begin(), out.at[1].end());
    out.period[0] = p.u;
    out.period[1] = p.v;
    return out;
}

using Polygon = std::vector<Point2>;

// Splits a convex polygon by the line {x[axis] = c} into the parts below and above it.
void split_polygon(const Polygon& poly, int axis, double c, Polygon& below, Polygon& above) {
    below.clear();
    above.clear();
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Point2& p = poly[i];
        const Point2& q = poly[(i + 1) % n];
        const double dp = p[axis] - c, dq = q[axis] - c;
        if (dp <= 0.0) {
            below.push_back(p);
        }
        if (dp >= 0.0) {
            above.push_back(p);
        }
        if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
            const Point2 x = p + (dp / (dp - dq)) * (q - p);
            below.push_back(x);
            above.push_back(x);
        }
    }
}

// The triangle a, b, c cut along the knot lines that cross it, as counter-clockwise
// triangles (a fan over each convex piece).
void cut_along_knots(const Point2& a, const Point2& b, const Point2& c, const KnotLines& lines,
                     const Tolerance& tol, std::vector<std::array<Point2, 3>>& out) {
    std::vector<Polygon> pieces{Polygon{a, b, c}};
    Polygon below, above;
    for (int axis = 0; axis < 2; ++axis) {
        const double lo = std::min({a[axis], b[axis], c[axis]});
        const double hi = std::max({a[axis], b[axis], c[axis]});
        knot_lines_near(lines, axis, lo, hi, [&](double line) {
            if (!(line > lo && line < hi) || tol.same_parameter(line, lo) ||
                tol.same_parameter(line, hi)) {
                return;
            }
            std::vector<Polygon> next;
            next.reserve(pieces.size() + 1);
            for (const Polygon& poly : pieces) {
                split_polygon(poly, axis, line, below, above);
                if (below.size() >= 3) {
                    next.push_back(below);
                }
                if (above.size() >= 3) {
                    next.push_back(above);
                }
            }
            pieces = std::move(next);
        });
    }
    for (const Polygon& poly : pieces) {
        for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
            out.push_back({poly[0], poly[i], poly[i + 1]});
        }
    }
}

// Where between `from` and `to` the image's coordinate `axis` reaches x, by regula falsi
// (Illinois; the boundary is smooth there, so a few evaluations find it to the kink margin);
// nullopt when the two do not bracket it.
std::optional<double> image_reaches(const BoundaryCurve& bc, int axis, double x, double from,
                                    double to, const double* off_at_from = nullptr) {
    const auto off = [&](double t) {
        Point2 uv;
        Vector2 unused;
        bc.eval(t, &uv, &unused);
        return uv[axis] - x;
    };
    double t0 = from, f0 = off_at_from ? *off_at_from : off(from), t1 = to, f1 = off(to);
    if (!(f0 * f1 < 0.0)) {
        return std::nullopt;
    }
    double at = t1;
    for (int step = 0; step < kBorderBisections && f0 * f1 < 0.0; ++step) {
        at = t1 - f1 * (t1 - t0) / (f1 - f0);
        const double f = off(at);
        if (f * f1 < 0.0) {
            t0 = t1;
            f0 = f1;
        } else {
            f0 *= 0.5;
        }
        t1 = at;
        f1 = f;
        if (!(std::abs(t1 - t0) > kKinkMargin * kKinkMargin)) {
            break;
        }
    }
    return at;
}

// Where the exact boundary crosses the knot line that its chord crosses at tau (coordinate
// axis): between tau and the end on the other side of the line from the boundary's point
// there, by regula falsi (Illinois; the boundary is smooth there, so a few evaluations find
// the crossing to the kink margin). An end (0 or 1) when the boundary does not cross there.
double boundary_crossing(const BoundaryCurve& bc, int axis, double tau) {
    const double line = bc.c0[axis] + tau * (bc.c1[axis] - bc.c0[axis]);
    Point2 uv;
    Vector2 unused;
    bc.eval(tau, &uv, &unused);
    const double at = uv[axis] - line;
    const bool toward_start = (at > 0.0) == (bc.c1[axis] > bc.c0[axis]);
    const double end = toward_start ? 0.0 : 1.0;
    return image_reaches(bc, axis, line, tau, end, &at).value_or(end);
}

// Tensor-product rule on the (u, v) rectangle [lo, hi].
void rectangle_rule(const detail::FaceSurface& s, const Point2& lo, const Point2& hi,
                    const GaussLegendre& g, const Point3& ref, double sense, Sums& out) {
    const Vector2 size = hi - lo;
    const double area = size.x() * size.y();
    // Beyond the degrees the power-form patches take, the grid's sums over the poles are
    // factored: each v node's row sums serve all its u nodes.
    if (const BSplinePatches* patches = s.patches(); patches && !patches->power_form()) {
        const std::size_t n = g.x.size();
        std::vector<double> us(n), vs(n);
        for (std::size_t i = 0; i < n; ++i) {
            us[i] = lo.x() + g.x[i] * size.x();
            vs[i] = lo.y() + g.x[i] * size.y();
        }
        std::vector<SurfaceDerivatives> d(n * n);
        patches->surface().first_derivatives_grid(us, vs, d);
        for (std::size_t j = 0; j < n; ++j) {
            for (std::size_t i = 0; i < n; ++i) {
                out.add(d[j * n + i], ref, sense, g.w[i] * g.w[j] * area);
            }
        }
        return;
    }
    PointBatch batch(s, ref, sense, out);
    for (std::size_t j = 0; j < g.x.size(); ++j) {
        const double v = lo.y() + g.x[j] * size.y();
        for (std::size_t i = 0; i < g.x.size(); ++i) {
            batch.add(Point2(lo.x() + g.x[i] * size.x(), v), g.w[i] * g.w[j] * area);
        }
    }
}

// What the estimates compare of a rule's sums.
struct Estimated {
    double area = 0.0, flux = 0.0;
    Vector3 second = Vector3::Zero();
    Estimated() = default;
    explicit Estimated(const Sums& s) : area(s.area), flux(s.flux), second(s.second) {}
};

// A piece of a face's quadrature: a (u, v) triangle, or the part tau in [tau0, tau1] of a
// curved-boundary sliver, with the sums of its highest rule so far (order points per
// direction) and of the rule two points lower, and the estimated errors (the second flux,
// the centroid's, is held to the accuracy too, in area x length^2).
struct Piece {
    std::array<Point2, 3> triangle;  // a cell's: its lowest and highest corners first
    int sliver = -1;                 // index of its boundary curve, or -1 for a triangle or cell
    bool cell = false;               // a rectangle of the knot grid (WholeRectangle)
    bool green = false;              // a curved boundary piece of a plane's Green integral
    double tau0 = 0.0, tau1 = 1.0;
    int order = 0;
    Sums hi;             // the highest rule's sums
    Estimated mid;       // and what the estimate needs of the rule two points lower
    bool rated = false;  // whether the estimate uses the rate from a third rule
    double area_error = 0.0, flux_error = 0.0, second_error = 0.0;
};

struct Rules {
    /// By points per direction, 1 to the face's highest order.
    std::vector<GaussLegendre> by_points;
    const GaussLegendre& g(int n) const { return by_points[static_cast<std::size_t>(n)]; }
    /// The λ direction of a sliver: its Jacobian is linear in λ and the sliver is thin, so
    /// half the points suffice.
    const GaussLegendre& across(int n) const { return g(std::max(1, (n + 1) / 2)); }
    /// On a plane (an affine map of (u, v)) every integrand is a polynomial of degree at
    /// most 2 in (u, v): area, ∫ n and the flux are at most linear, ∫ r_i² n_i quadratic.
    /// The collapsed rule with 2 points per direction is exact for it (degree 3 in the
    /// collapsed direction, with its (1 − η) factor), so a plane's triangles take that rule
    /// alone, with no error to estimate, and its slivers 2 points across (their integrand
    /// is of degree 3 in λ: the same polynomial times a Jacobian linear in λ).
    GaussLegendre exact_quadratic;
    int highest = 1;  ///< the face's full order
};

bool affine_parametrisation(const Surface& s) {
    return std::holds_alternative<Plane>(s);
}

// The exact boundary from point i of loop l to the next.
BoundaryCurve boundary_curve(const Model& m, const DomainLoop& l, std::size_t i,
                             const detail::FaceSurface& s, const Tolerance& tol) {
    const BoundaryPoint& p = l.points[i];
    const BoundaryPoint& q = l.points[(i + 1) % l.points.size()];
    const HalfEdge& he = m.half_edge(p.half_edge);
    BoundaryCurve bc;
    bc.s = &s;
    bc.tol = &tol;
    bc.t0 = p.t;
    // A piece's last segment ends at its half-edge's end parameter: the next point starts
    // the next half-edge (or, closing a loop of one closed edge, is its first sample, the
    // same point a period of the curve back).
    const double ts = m.start_parameter(p.half_edge), te = m.end_parameter(p.half_edge);
    const bool along = q.half_edge == p.half_edge && (q.t - p.t) * (te - ts) > 0.0;
    bc.t1 = along ? q.t : te;
    bc.a = p.uv;
    bc.b = q.uv;
    bc.c0 = bc.a;
    bc.c1 = bc.b;
    if (l.source[i] == UvSource::pcurve) {
        bc.pcurve = &m.pcurve(he.pcurve);
        bc.offset = l.offset[i];
    } else {
        bc.curve = &m.curve(m.edge(he.edge).curve);
    }
    return bc;
}

// Whether piece i of loop l, whose exact boundary is bc, has a straight (u, v) image known
// without evaluating it: a p-curve line, a line on a plane, a curve along an iso-line of a
// surface of revolution.
bool straight_piece(const Model& m, const DomainLoop& l, std::size_t i, const BoundaryCurve& bc,
                    const Surface& surface, const Tolerance& tol) {
    return straight_image(m, l.points[i], l.source[i], surface) ||
           (bc.curve && along_iso_line(*bc.curve, bc.t0, bc.t1, surface, tol));
}

// Interior points of each boundary piece at which a whole-rectangle domain is checked to
// run along a side.
constexpr int kSideChecks = 5;

// A face whose domain is its B-spline surface's whole parameter rectangle (an untrimmed
// patch, as lofts, sweeps and fills are often exported) is integrated cell by cell of the
// knot grid with tensor-product rules: on a cell the surface is one polynomial piece, and
// no triangle needs cutting along knot lines nor any sliver integrating (the boundary is
// the rectangle's sides). `off` is how far (in parameter) the boundary strays from them.
struct WholeRectangle : FaceTriangulation::Band {
    // The area a boundary `off` from the sides can add or leave out, at the mean area element
    // of a face of that area.
    double strip(double area) const {
        const Vector2 size = hi - lo;
        return off * 2.0 * (size.x() + size.y()) * std::abs(area) / (size.x() * size.y());
    }
};

// Whether the domain's one loop runs round the rectangle [lo, hi] along its sides only, once:
// every boundary piece (its ends and kSideChecks points between) on a common side. `off` is
// how far (in parameter) it strays from them. A band's virtual cut (FaceDomain::band_cut)
// qualifies where it runs along a side.
std::optional<WholeRectangle> loop_round_rectangle(const Model& m, const FaceDomain& domain,
                                                   const detail::FaceSurface& s,
                                                   const Tolerance& tol, const Point2& lo,
                                                   const Point2& hi) {
    if (domain.loops.size() != 1) {
        return std::nullopt;
    }
    const double side[4] = {lo.x(), hi.x(), lo.y(), hi.y()};
    WholeRectangle out{{lo, hi, 0.0}};
    // The sides point x lies on (bit k: side[k]), the farthest it is from one noted.
    const auto sides = [&](const Point2& x) {
        int on = 0;
        for (int k = 0; k < 4; ++k) {
            if (tol.same_parameter(x[k / 2], side[k])) {
                on |= 1 << k;
                out.off = std::max(out.off, std::abs(x[k / 2] - side[k]));
            }
        }
        return on;
    };
    const DomainLoop& l = domain.loops.front();
    const std::size_t n = l.points.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (l.source[i] == UvSource::gap) {
            return std::nullopt;
        }
        int common = sides(l.points[i].uv) & sides(l.points[(i + 1) % n].uv);
        if (l.source[i] != UvSource::pole) {  // a pole's image is its chord
            const BoundaryCurve bc = boundary_curve(m, l, i, s, tol);
            // An image known to be straight is its chord, on the sides its ends share.
            const bool straight = straight_piece(m, l, i, bc, s.surface(), tol);
            for (int k = 1; k <= kSideChecks && common != 0 && !straight; ++k) {
                Point2 x;
                Vector2 unused;
                bc.eval(static_cast<double>(k) / (kSideChecks + 1), &x, &unused);
                common &= sides(x);
            }
        }
        if (common == 0) {
            return std::nullopt;
        }
    }
    // Along the sides only, the loop goes round the rectangle once or not at all.
    const Vector2 size = out.hi - out.lo;
    const double band = 2.0 * (size.x() + size.y()) * tol.parametric();
    if (!(std::abs(std::abs(l.signed_area) - size.x() * size.y()) <= band)) {
        return std::nullopt;
    }
    return out;
}

std::optional<WholeRectangle> whole_rectangle(const Model& m, const FaceDomain& domain,
                                              const detail::FaceSurface& s, const Surface& surface,
                                              const Tolerance& tol) {
    if (!std::holds_alternative<BSplineSurface>(surface) || s.periods().closed(0) ||
        s.periods().closed(1) || domain.band_cut) {
        return std::nullopt;
    }
    const SurfaceDomain& dom = s.domain();
    if (!dom.u.is_bounded() || !dom.v.is_bounded()) {
        return std::nullopt;
    }
    return loop_round_rectangle(m, domain, s, tol, Point2(dom.u.lo, dom.v.lo),
                                Point2(dom.u.hi, dom.v.hi));
}

// A B-spline face whose one loop runs close beside the sides of a (u, v) rectangle, without
// lying on them (a trimmed sweep whose edges are projected, a patch whose p-curves stray a
// little from its borders), is the rectangle's knot cells plus, for every boundary piece, the
// signed sliver between the piece and the stretch of side beside it: each boundary point is
// moved onto the nearest side (a corner when near two), the moved points are the base
// polygon, and the segments from each point to its moved copy cancel between the two pieces
// that share it. The base polygon must go round the rectangle once. A periodic band's two
// copies of its cut (FaceDomain::band_cut) are a period apart, so their slivers cancel, and
// the base polygon, a period wide, integrates as the rectangle [lo, lo + period] does.
// Near is within kNearSideReach of the rectangle's extent: the sliver then is thin, as the
// λ rule across it needs. A run of one edge's pieces along one side (no corner) is one sliver
// whose base is its image moved straight onto the side: the chords, which the triangles
// needed, need not cut it (see side_run_cuts for where it is cut instead).
constexpr double kNearSideReach = 1e-2;

struct NearRectangle {
    Point2 lo, hi;
    std::vector<Point2> base;   // by loop point: its copy on the rectangle's sides
    std::vector<int> sides;     // by loop point: the sides it is beside (bit 2d: lo of d)
    std::vector<bool> skipped;  // by piece: a band's cut (no sliver)
    // By side (2d: lo of direction d, 2d + 1: hi): no knot line parallel to it lies within
    // reach of it, short of the side itself.
    std::array<bool, 4> along_free{};
};

std::optional<NearRectangle> near_rectangle(const Model& m, const FaceDomain& domain,
                                            const detail::FaceSurface& s, const Surface& surface,
                                            const KnotLines& lines, const Tolerance& tol) {
    if (!std::holds_alternative<BSplineSurface>(surface) || domain.loops.size() != 1) {
        return std::nullopt;
    }
    const DomainLoop& l = domain.loops.front();
    const std::size_t n = l.points.size();
    if (n < 3 || seam_only_loop(m, l.loop)) {
        return std::nullopt;
    }
    Eigen::AlignedBox2d box;
    for (const BoundaryPoint& p : l.points) {
        box.extend(p.uv);
    }
    NearRectangle out{box.min(), box.max(), {}, {}, {}, {}};
    int band = -1;  // the direction a band's cut runs across
    if (domain.band_cut) {
        const bool cu = s.periods().closed(0), cv = s.periods().closed(1);
        if (cu == cv) {
            return std::nullopt;
        }
        band = cu ? 0 : 1;
        const Interval& range = band == 0 ? s.domain().u : s.domain().v;
        if (!range.is_bounded()) {
            return std::nullopt;
        }
        out.lo[band] = range.lo;
        out.hi[band] = range.lo + s.periods().along(band);
    }
    const Vector2 size = out.hi - out.lo;
    if (!(size.x() > 0.0 && size.y() > 0.0)) {
        return std::nullopt;
    }
    const Vector2 reach = kNearSideReach * size;
    // The sides a moved point lies on (bit 2d: lo of direction d, bit 2d + 1: hi); the
    // point moved onto them.
    const auto onto_sides = [&](const Point2& p, Point2& moved) {
        int on = 0;
        moved = p;
        for (int d = 0; d < 2; ++d) {
            if (d == band) {
                continue;
            }
            if (std::abs(p[d] - out.lo[d]) <= reach[d]) {
                moved[d] = out.lo[d];
                on |= 1 << (2 * d);
            } else if (std::abs(out.hi[d] - p[d]) <= reach[d]) {
                moved[d] = out.hi[d];
                on |= 1 << (2 * d + 1);
            }
        }
        return on;
    };
    out.base.resize(n);
    out.sides.resize(n);
    std::vector<int>& sides = out.sides;
    for (std::size_t i = 0; i < n; ++i) {
        sides[i] = onto_sides(l.points[i].uv, out.base[i]);
        if (sides[i] == 0) {
            return std::nullopt;
        }
    }
    for (int side = 0; side < 4; ++side) {
        const int d = side / 2;
        const double at = side % 2 == 0 ? out.lo[d] : out.hi[d];
        // (The patch's own border, in a direction that does not close, is no line the
        // sliver can cross: the image stays on the patch.)
        const Interval& range = d == 0 ? s.domain().u : s.domain().v;
        const bool open = !s.periods().closed(d) && range.is_bounded();
        bool free = true;
        knot_lines_near(lines, d, at - reach[d], at + reach[d], [&](double line) {
            const bool border =
                open && (tol.same_parameter(line, range.lo) || tol.same_parameter(line, range.hi));
            free =
                free && (border || tol.same_parameter(line, at) || std::abs(line - at) > reach[d]);
        });
        out.along_free[static_cast<std::size_t>(side)] = free;
    }
    out.skipped.assign(n, false);
    std::vector<std::size_t> cuts;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        if (l.source[i] == UvSource::gap) {
            return std::nullopt;
        }
        const int common = sides[i] & sides[j];
        if (common == 0) {
            if (band >= 0 && l.source[i] == UvSource::pole) {
                cuts.push_back(i);
                out.skipped[i] = true;
                continue;
            }
            return std::nullopt;
        }
        if (l.source[i] == UvSource::pole) {
            continue;  // straight: its ends say where it runs
        }
        // The piece's middle beside the same side as its ends.
        Point2 mid, moved;
        Vector2 unused;
        boundary_curve(m, l, i, s, tol).eval(0.5, &mid, &unused);
        if ((onto_sides(mid, moved) & common) == 0) {
            return std::nullopt;
        }
    }
    if (band >= 0) {
        // The cut and its copy: one the other reversed, a period on or back.
        if (cuts.size() != 2) {
            return std::nullopt;
        }
        const std::size_t c = cuts[0], d = cuts[1];
        const Point2 &c0 = l.points[c].uv, &c1 = l.points[(c + 1) % n].uv;
        const Point2 &d0 = l.points[d].uv, &d1 = l.points[(d + 1) % n].uv;
        Vector2 period = Vector2::Zero();
        period[band] = s.periods().along(band);
        bool copies = false;
        for (const double k : {1.0, -1.0}) {
            copies =
                copies || (same_uv(d0, c1 + k * period, tol) && same_uv(d1, c0 + k * period, tol));
        }
        if (!copies) {
            return std::nullopt;
        }
    }
    // Round the rectangle once, the way the loop runs.
    const double area = topology::signed_area(out.base);
    const double band_area = 2.0 * (size.x() + size.y()) * tol.parametric();
    if (!(std::abs(std::abs(area) - size.x() * size.y()) <= band_area) ||
        (area > 0.0) != (l.signed_area > 0.0)) {
        return std::nullopt;
    }
    return out;
}

// A cylinder or cone face that is a whole band round its axis: u over one full turn, v
// between two circles about the axis (a hole's wall, a countersink). With S = o + ρ(v)(cos u x
// + sin u y) + v z and ρ affine in v (constant on a cylinder), Su × Sv = ρ (cos u x + sin u y
// − ρ' z): every integrand of Sums (|Su × Sv|, r, r·n, r∘r∘n, n, r∘n with r = S − ref) is a
// trigonometric polynomial of degree at most 3 in u whose coefficients are polynomials of
// degree at most 3 in v, as long as ρ keeps one sign (no apex inside: |ρ| is then ±ρ; an apex
// at one end is allowed). Over a whole period N equally spaced u nodes integrate degree
// below N exactly, and a K-point Gauss rule in v degree 2K − 1: kBandUNodes and kBandVNodes
// leave two degrees spare in each.
constexpr int kBandUNodes = 6;
constexpr int kBandVNodes = 3;

std::optional<WholeRectangle> whole_band(const Model& m, const FaceDomain& domain,
                                         const detail::FaceSurface& s, const Surface& surface,
                                         const Tolerance& tol) {
    const auto* cone = std::get_if<ConicalSurface>(&surface);
    if ((!cone && !std::holds_alternative<CylindricalSurface>(surface)) || !s.periods().closed(0) ||
        domain.loops.size() != 1 || domain.loops.front().points.empty()) {
        return std::nullopt;
    }
    Eigen::AlignedBox2d box;
    for (const BoundaryPoint& p : domain.loops.front().points) {
        box.extend(p.uv);
    }
    const double period = s.periods().along(0);
    if (!tol.same_parameter(box.max().x() - box.min().x(), period)) {
        return std::nullopt;
    }
    const Point2 lo = box.min();
    const Point2 hi(lo.x() + period, box.max().y());
    if (tol.same_parameter(lo.y(), hi.y())) {
        return std::nullopt;  // no width: the triangles say what it is
    }
    if (cone) {
        const double rho_lo = cone->radius() + lo.y() * std::tan(cone->semi_angle());
        const double rho_hi = cone->radius() + hi.y() * std::tan(cone->semi_angle());
        // An end at the apex may lie a round-off beyond it.
        if (rho_lo * rho_hi < 0.0 && !tol.is_zero(rho_lo) && !tol.is_zero(rho_hi)) {
            return std::nullopt;
        }
    }
    return loop_round_rectangle(m, domain, s, tol, lo, hi);
}

// The band's sums by the rule whole_band describes: exact but for round-off.
void band_rule(const detail::FaceSurface& s, const WholeRectangle& band, const Point3& ref,
               double sense, Sums& out) {
    const GaussLegendre& g = gauss_legendre_rule(kBandVNodes);
    const Vector2 size = band.hi - band.lo;
    const double du = size.x() / kBandUNodes;
    PointBatch batch(s, ref, sense, out);
    for (std::size_t j = 0; j < g.x.size(); ++j) {
        const double v = band.lo.y() + g.x[j] * size.y();
        for (int i = 0; i < kBandUNodes; ++i) {
            batch.add(Point2(band.lo.x() + (i + 0.5) * du, v), du * g.w[j] * size.y());
        }
    }
}

// The cells of the knot grid over the rectangle: consecutive distinct lines of each
// direction.
std::vector<double> cell_lines(const std::vector<double>& lines, double lo, double hi,
                               const Tolerance& tol) {
    std::vector<double> out{lo};
    for (const double x : lines) {
        if (x > lo && x < hi && !tol.same_parameter(x, out.back()) && !tol.same_parameter(x, hi)) {
            out.push_back(x);
        }
    }
    out.push_back(hi);
    return out;
}

// The knots of a boundary curve's edge curve or p-curve, as fractions of the curve's tau.
std::vector<double> curve_knot_fractions(const BoundaryCurve& bc, const Tolerance& tol) {
    std::vector<double> knots_at;
    if (bc.curve) {
        add_curve_knots(*bc.curve, tol, knots_at);
    } else if (const auto* pb = std::get_if<PBSpline>(bc.pcurve)) {
        add_curve_knots(pb->curve(), tol, knots_at);
    }
    for (double& t : knots_at) {
        t = (t - bc.t0) / (bc.t1 - bc.t0);
    }
    return knots_at;
}

// Where a sliver whose base is its image moved onto a side (BoundaryCurve::base_axis) must be
// cut, found between consecutive samples of its guide: where the image crosses a knot line
// across the side (the base crosses it there too), and where it reaches or leaves a border
// of the patch (an edge beside the patch, its feet clamped there: with the base on that
// border the sliver is nothing on one side of the kink, and neither rule need see the rest).
// Bisections locating a kink between half-samples: 2^-24 of a sample's spacing (what the
// sliver then gets wrong is of the square of that).
constexpr int kSideBisections = 24;

std::vector<double> side_run_cuts(const BoundaryCurve& bc, const KnotLines& lines,
                                  const Tolerance& tol) {
    // The boundary curve's own knots (a piece spans several of its samples): the image is
    // only piecewise smooth across them.
    std::vector<double> cuts = curve_knot_fractions(bc, tol);
    const int along = 1 - bc.base_axis;
    const std::vector<std::pair<double, Point2>>& g = bc.guide;
    // The borders at each sample and half-way to the next.
    std::vector<int> borders(g.size()), half_way(g.size());
    for (std::size_t k = 0; k < g.size(); ++k) {
        borders[k] = bc.borders(g[k].first);
        if (k + 1 < g.size()) {
            half_way[k] = bc.borders(0.5 * (g[k].first + g[k + 1].first));
        }
    }
    for (std::size_t k = 0; k + 1 < g.size(); ++k) {
        const double lo = g[k].first, hi = g[k + 1].first;
        knot_lines_near(
            lines, along, std::min(g[k].second[along], g[k + 1].second[along]),
            std::max(g[k].second[along], g[k + 1].second[along]), [&](double line) {
                // A sample's foot can lie a little either side of the image's:
                // the bracket reaches to the neighbouring samples.
                const double from = k > 0 ? g[k - 1].first : lo;
                const double to = k + 2 < g.size() ? g[k + 2].first : hi;
                if (const auto at = image_reaches(bc, along, line, from, to)) {
                    cuts.push_back(*at);
                } else if (const auto near_lo = image_reaches(bc, along, line, lo, hi)) {
                    cuts.push_back(*near_lo);
                }
            });
        const double mid = 0.5 * (lo + hi);
        if (const auto kink = bc.border_change(lo, mid, borders[k], half_way[k], kSideBisections)) {
            cuts.push_back(*kink);
        }
        if (const auto kink =
                bc.border_change(mid, hi, half_way[k], borders[k + 1], kSideBisections)) {
            cuts.push_back(*kink);
        }
    }
    std::sort(cuts.begin(), cuts.end());
    std::vector<double> out;
    for (const double c : cuts) {
        if (c > kKinkMargin && c < 1.0 - kKinkMargin &&
            (out.empty() || c - out.back() > kKinkMargin)) {
            out.push_back(c);
        }
    }
    return out;
}

// `piece` (a stretch tau in [0, 1] of a boundary curve) as the parts between consecutive
// `cuts` (sorted), each longer than kKinkMargin.
void add_cut(Piece piece, const std::vector<double>& cuts, std::vector<Piece>& pieces) {
    double from = 0.0;
    for (const double tau : cuts) {
        if (tau - from > kKinkMargin) {
            Piece part = piece;
            part.tau0 = from;
            part.tau1 = tau;
            pieces.push_back(part);
            from = tau;
        }
    }
    piece.tau0 = from;
    pieces.push_back(piece);
}

// The sliver between bc's base and its exact boundary as pieces of the quadrature, counted
// with `scale` (+1 or -1: which side of the base the face lies on). Where the base and the
// exact boundary cross a knot line the sliver is only piecewise smooth in tau too: it starts
// as pieces split at both crossings (between them the λ rule is split at the line, see
// sliver_rule).
void add_sliver(const BoundaryCurve& bc, double scale, const KnotLines& lines,
                std::vector<BoundaryCurve>& curves, std::vector<double>& curve_scale,
                std::vector<Piece>& pieces, std::vector<double> cuts = {}) {
    Piece piece;
    piece.triangle.fill(Point2::Zero());  // unused by a sliver
    piece.sliver = static_cast<int>(curves.size());
    curves.push_back(bc);
    curve_scale.push_back(scale);
    // (A base on a side comes with its cuts: see side_run_cuts.)
    for (int axis = 0; axis < 2 && bc.base_axis < 0; ++axis) {
        std::vector<double> chord_cuts;
        line_crossings(lines, axis, bc.c0[axis], bc.c1[axis], kKinkMargin, chord_cuts);
        for (const double tau : chord_cuts) {
            cuts.push_back(tau);
            const double image = boundary_crossing(bc, axis, tau);
            if (image > kKinkMargin && image < 1.0 - kKinkMargin) {
                cuts.push_back(image);
            }
        }
    }
    std::sort(cuts.begin(), cuts.end());
    add_cut(piece, cuts, pieces);
}

Sums integrate(const Model& m, const FaceTriangulation& tri, const Point3& ref,
               const Tolerance& tol, const Rules& rules, bool orient_by_loops,
               const QuadratureRefinement& refine, FaceIntegrals& out) {
    const Surface& surface = m.face_surface(tri.face);
    const detail::FaceSurface s(surface, tol);
    const bool normal_along_uv =
        orient_by_loops ? tri.domain.normal_along_uv : m.face(tri.face).same_sense;
    const double sense = normal_along_uv ? 1.0 : -1.0;
    const double scale = refine.length_scale > 0.0 ? refine.length_scale : 1.0;
    // A whole band is not triangulated (quadrature_triangulation): a domain with triangles
    // is integrated on them, whatever its shape.
    if (tri.band) {
        const WholeRectangle band{*tri.band};
        Sums sums;
        band_rule(s, band, ref, sense, sums);
        // Exact but for round-off, and what the loop strays from the band's sides at the
        // face's mean area element.
        const double error = kRoundOffFraction * std::abs(sums.area) + band.strip(sums.area);
        out.area_error = error;
        out.flux_error = error * scale;
        out.triangles = 1;
        out.triangulated = false;
        out.slivers = 0;
        out.crossed_chords = 0;
        out.misplaced_area = 0.0;
        return sums;
    }
    std::vector<BoundaryCurve> curves;
    std::vector<double> curve_scale;  // −1 where the domain lies left of the chord
    std::vector<Piece> pieces;
    const KnotLines lines = knot_lines(surface, s.periods(), tol);
    const auto uv_area = [&](std::size_t k) {
        const auto& t = tri.triangles[k];
        const Vector2 e = tri.uv[t[1]] - tri.uv[t[0]], f = tri.uv[t[2]] - tri.uv[t[0]];
        return 0.5 * std::abs(e.x() * f.y() - e.y() * f.x());
    };
    double misplaced = 0.0;  // area the polygon's faults can put on the wrong side
    const std::optional<WholeRectangle> whole =
        tri.by_boundary ? std::nullopt : whole_rectangle(m, tri.domain, s, surface, tol);
    const std::optional<NearRectangle> near =
        whole || tri.by_boundary ? std::nullopt
                                 : near_rectangle(m, tri.domain, s, surface, lines, tol);
    // A plane face integrated along its boundary (green_rule): the loops' straight pieces
    // exactly, into green_straight, and each curved one as pieces of its own with the loop's
    // u_ref; everything counted with the loops' sense in (u, v), which makes it the domain's.
    Sums green_straight;
    std::vector<double> green_ref;  // by boundary curve
    const double green_sense = tri.domain.normal_along_uv ? 1.0 : -1.0;
    const auto add_cells = [&](const Point2& lo, const Point2& hi) {
        const std::vector<double> us = cell_lines(lines.at[0], lo.x(), hi.x(), tol);
        const std::vector<double> vs = cell_lines(lines.at[1], lo.y(), hi.y(), tol);
        for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
            for (std::size_t i = 0; i + 1 < us.size(); ++i) {
                Piece p;
                p.cell = true;
                p.triangle = {Point2(us[i], vs[j]), Point2(us[i + 1], vs[j + 1]), Point2::Zero()};
                pieces.push_back(p);
            }
        }
    };
    if (tri.by_boundary) {
        const Tolerance exact = tol.with_parametric(kBoundaryInversionParametric);
        for (const DomainLoop& l : tri.domain.loops) {
            const std::size_t n = l.points.size();
            // Near the loop's middle, so that G stays of the size of the loop's own terms.
            double u_ref = 0.0;
            for (const BoundaryPoint& p : l.points) {
                u_ref += p.uv.x();
            }
            u_ref /= static_cast<double>(std::max<std::size_t>(n, 1));
            const auto segment = [&](const Point2& a, const Point2& b) {
                green_segment(s, a, b, rules.exact_quadratic, u_ref, ref, sense, green_straight);
            };
            // Each piece's exact boundary and ends: a gap's or pole's chord is the boundary
            // there (no curve).
            std::vector<std::optional<BoundaryCurve>> exact_of(n);
            std::vector<std::pair<Point2, Point2>> ends(n);
            for (std::size_t i = 0; i < n; ++i) {
                ends[i] = {l.points[i].uv, l.points[(i + 1) % n].uv};
                if (l.source[i] != UvSource::gap && l.source[i] != UvSource::pole) {
                    const BoundaryCurve& bc = exact_of[i].emplace(boundary_curve(m, l, i, s, tol));
                    Vector2 unused;
                    bc.eval(0.0, &ends[i].first, &unused);
                    bc.eval(1.0, &ends[i].second, &unused);
                }
            }
            for (std::size_t i = 0; i < n; ++i) {
                // From where the last piece ends to where this one starts: nothing, or a
                // vertex's gap.
                const Point2& last = ends[(i + n - 1) % n].second;
                const auto& [e0, e1] = ends[i];
                if (!same_uv(last, e0, exact)) {
                    segment(last, e0);
                }
                if (!exact_of[i]) {
                    segment(e0, e1);
                    continue;
                }
                const BoundaryCurve& bc = *exact_of[i];
                if (straight_piece(m, l, i, bc, surface, tol)) {
                    segment(e0, e1);
                    continue;
                }
                // Split where the curve (or p-curve) is only piecewise smooth: its knots.
                std::vector<double> cuts;
                for (const double tau : curve_knot_fractions(bc, tol)) {
                    if (tau > kKinkMargin && tau < 1.0 - kKinkMargin) {
                        cuts.push_back(tau);
                    }
                }
                std::sort(cuts.begin(), cuts.end());
                Piece piece;
                piece.triangle.fill(Point2::Zero());  // unused
                piece.sliver = static_cast<int>(curves.size());
                piece.green = true;
                curves.push_back(bc);
                curve_scale.push_back(green_sense);
                green_ref.push_back(u_ref);
                add_cut(piece, cuts, pieces);
            }
        }
    } else if (whole) {
        add_cells(whole->lo, whole->hi);
    } else if (near) {
        add_cells(near->lo, near->hi);
        const DomainLoop& l = tri.domain.loops.front();
        const std::size_t n = l.points.size();
        // The loop runs round the rectangle as the face's normal says (near_rectangle).
        const double side_scale = tri.domain.normal_along_uv ? -1.0 : 1.0;
        const Tolerance exact = tol.with_parametric(kBoundaryInversionParametric);
        // A piece one run of a half-edge's pieces along one side can take in: curved, its
        // ends beside that side alone (no corner), no knot line along the side within reach
        // of it (the base keeps to the side, so only the image's crossings are cut).
        const auto side_of = [&](std::size_t i) {
            const std::size_t j = (i + 1) % n;
            const int k = near->sides[i];
            if (near->skipped[i] || k != near->sides[j] || (k & (k - 1)) != 0 ||
                (l.source[i] != UvSource::projected && l.source[i] != UvSource::pcurve) ||
                straight_image(m, l.points[i], l.source[i], surface)) {
                return -1;
            }
            const int side = std::countr_zero(static_cast<unsigned>(k));  // its one bit
            return near->along_free[static_cast<std::size_t>(side)] ? side : -1;
        };
        for (std::size_t i = 0; i < n; ++i) {
            if (near->skipped[i]) {
                continue;
            }
            const int side = side_of(i);
            if (side >= 0) {
                // The run: the pieces of this half-edge that follow along the same side.
                std::size_t last = i;
                while (last + 1 < n && side_of(last + 1) == side &&
                       l.points[last + 1].half_edge == l.points[i].half_edge &&
                       l.source[last + 1] == l.source[i] &&
                       same_uv(l.offset[last + 1], l.offset[i], tol)) {
                    ++last;
                }
                BoundaryCurve bc = boundary_curve(m, l, i, s, tol);
                const BoundaryCurve end = boundary_curve(m, l, last, s, tol);
                const double span = end.t1 - bc.t0;
                if (bc.curve && along_iso_line(*bc.curve, bc.t0, end.t1, surface, tol)) {
                    last = i;  // straight: below, piece by piece
                } else if (std::abs(span) > 0.0) {
                    bc.t1 = end.t1;
                    bc.b = end.b;
                    bc.c0 = near->base[i];
                    bc.c1 = near->base[(last + 1) % n];
                    bc.base_axis = side / 2;
                    bc.base_value = side % 2 == 0 ? near->lo[side / 2] : near->hi[side / 2];
                    for (std::size_t k = i; k <= last; ++k) {
                        bc.guide.emplace_back((l.points[k].t - bc.t0) / span, l.points[k].uv);
                    }
                    bc.guide.emplace_back(1.0, bc.b);
                    add_sliver(bc, side_scale, lines, curves, curve_scale, pieces,
                               side_run_cuts(bc, lines, tol));
                    i = last;
                    continue;
                }
            }
            const std::size_t j = (i + 1) % n;
            BoundaryCurve bc = boundary_curve(m, l, i, s, tol);
            bc.c0 = near->base[i];
            bc.c1 = near->base[j];
            const bool straight =
                l.source[i] == UvSource::pole || straight_piece(m, l, i, bc, surface, tol);
            if (straight) {
                Point2 e0 = l.points[i].uv, e1 = l.points[j].uv;
                if (l.source[i] != UvSource::pole) {
                    Vector2 unused;
                    bc.eval(0.0, &e0, &unused);
                    bc.eval(1.0, &e1, &unused);
                }
                if (same_uv(e0, bc.c0, exact) && same_uv(e1, bc.c1, exact)) {
                    continue;  // on the side itself
                }
                bc.straight = true;
                bc.s0 = e0;
                bc.s1 = e1;
            }
            // Where the image reaches or leaves a border of the patch (an edge beside it, its
            // feet clamped there) it kinks: with the base on that border the sliver is nothing
            // on one side of the kink, and neither rule need see the rest.
            std::vector<double> kinks;
            if (const auto kink = bc.border_change(0.0, 1.0);
                kink && *kink > kKinkMargin && *kink < 1.0 - kKinkMargin) {
                kinks.push_back(*kink);
            }
            add_sliver(bc, side_scale, lines, curves, curve_scale, pieces, std::move(kinks));
        }
    } else {
        {
            // At least a piece per triangle and per boundary chord.
            std::size_t chords = 0;
            for (const DomainLoop& l : tri.domain.loops) {
                chords += l.points.size();
            }
            pieces.reserve(tri.triangles.size() + chords);
            std::vector<std::array<Point2, 3>> cut;
            for (const auto& t : tri.triangles) {
                cut.clear();
                cut_along_knots(tri.uv[t[0]], tri.uv[t[1]], tri.uv[t[2]], lines, tol, cut);
                for (const auto& c : cut) {
                    Piece p;
                    p.triangle = c;
                    pieces.push_back(p);
                }
            }
        }
        // Which side of each boundary chord the domain lies on: directed edges of the domain's
        // counter-clockwise triangles.
        // (from, to, triangle) for every directed edge.
        std::vector<std::array<std::uint32_t, 3>> directed;
        directed.reserve(3 * tri.triangles.size());
        for (std::size_t k = 0; k < tri.triangles.size(); ++k) {
            const auto& t = tri.triangles[k];
            const auto ki = static_cast<std::uint32_t>(k);
            directed.push_back({t[0], t[1], ki});
            directed.push_back({t[1], t[2], ki});
            directed.push_back({t[2], t[0], ki});
        }
        std::sort(directed.begin(), directed.end());
        // The triangle with directed edge a -> b, if any.
        auto triangle_of = [&](std::uint32_t a, std::uint32_t b) -> std::optional<std::size_t> {
            const std::array<std::uint32_t, 3> key{a, b, 0};
            const auto it = std::lower_bound(directed.begin(), directed.end(), key);
            if (it == directed.end() || (*it)[0] != a || (*it)[1] != b) {
                return std::nullopt;
            }
            return (*it)[2];
        };
        // The boundary polygon must bound the domain as the loops say: no two chords cross, and
        // every chord has the triangulated domain on the side its loop puts the face (the left
        // when the loops run counter-clockwise in (u, v); a loop of seams only runs either way
        // round for the same face and is not held to it). A hole whose chords all lie beyond an
        // arc's chord breaks the second rule only.
        const int domain_side = tri.domain.normal_along_uv ? 1 : -1;
        // The surface's area element |Su x Sv|.
        const auto jacobian = [&](const Point2& p) {
            const SurfaceDerivatives d = s.first_derivatives(p);
            return d.du.cross(d.dv).norm();
        };
        {
            std::vector<std::vector<Point2>> polygons;
            for (const DomainLoop& l : tri.domain.loops) {
                std::vector<Point2>& p = polygons.emplace_back();
                for (const BoundaryPoint& q : l.points) {
                    p.push_back(q.uv);
                }
            }
            const ChordCrossings crossings = crossing_chords(polygons, jacobian, tol);
            out.crossed_chords = crossings.chords;
            misplaced = crossings.area;
        }
        std::uint32_t base = 0;
        for (const DomainLoop& l : tri.domain.loops) {
            const auto n = static_cast<std::uint32_t>(l.points.size());
            const bool either_way = seam_only_loop(m, l.loop);
            for (std::uint32_t i = 0; i < n; ++i) {
                const BoundaryPoint& p = l.points[i];
                const BoundaryPoint& q = l.points[(i + 1) % n];
                if (l.source[i] == UvSource::pole || l.source[i] == UvSource::gap) {
                    continue;
                }
                const std::uint32_t a = tri.boundary_alias[base + i];
                const std::uint32_t b = tri.boundary_alias[base + (i + 1) % n];
                // The domain's triangle on the chord's left (side 1) or right (side -1).
                int side = 1;
                std::optional<std::size_t> beside = triangle_of(a, b);
                if (!beside) {
                    side = -1;
                    beside = triangle_of(b, a);
                }
                if (!beside) {
                    // No triangle has the chord as an edge: it is split, by a crossing chord (the
                    // crossing test above judges that) or by another loop's vertex on it (two
                    // loops touching, a hole tangent to the outer boundary). Its sliver is still
                    // the face's: the side is the loops' own.
                    if (either_way || same_uv(p.uv, q.uv, tol)) {
                        continue;
                    }
                    side = domain_side;
                }
                // A seam's two uses lie on one line in (u, v) a round-off apart (a slit), so
                // which side of them the domain's triangles fall on says nothing.
                if (beside && !either_way && side != domain_side && !same_uv(p.uv, q.uv, tol) &&
                    !is_seam(m, m.half_edge(p.half_edge).edge)) {
                    ++out.crossed_chords;
                    const auto& t = tri.triangles[*beside];
                    misplaced += uv_area(*beside) *
                                 jacobian((tri.uv[t[0]] + tri.uv[t[1]] + tri.uv[t[2]]) / 3.0);
                }
                BoundaryCurve bc = boundary_curve(m, l, i, s, tol);
                if (straight_image(m, p, l.source[i], surface)) {
                    // A straight image needs no sliver unless its ends are off the chord's: a
                    // piece that starts (or ends) a tolerance away from the vertex where the
                    // loop's previous piece ended.
                    Point2 e0, e1;
                    Vector2 unused;
                    bc.eval(0.0, &e0, &unused);
                    bc.eval(1.0, &e1, &unused);
                    if (same_uv(e0, bc.a, tol) && same_uv(e1, bc.b, tol)) {
                        continue;
                    }
                } else if (bc.curve && along_iso_line(*bc.curve, bc.t0, bc.t1, surface, tol)) {
                    // The image is the straight segment between its ends' images: what lies
                    // between it and the chord (ends off the chord's by a vertex's gap) is a
                    // quadrilateral, integrated with no further projection; none at all where
                    // the ends are the chord's to the accuracy the boundary is found with.
                    Point2 e0, e1;
                    Vector2 unused;
                    bc.eval(0.0, &e0, &unused);
                    bc.eval(1.0, &e1, &unused);
                    const Tolerance exact = tol.with_parametric(kBoundaryInversionParametric);
                    if (same_uv(e0, bc.a, exact) && same_uv(e1, bc.b, exact)) {
                        continue;
                    }
                    bc.straight = true;
                    bc.s0 = e0;
                    bc.s1 = e1;
                }
                // The sliver lies on the side the loops put the face, whatever triangle the chord
                // has beside it: a hole touching the rim can leave a thin triangle on the wrong
                // side of one of its chords (too thin to matter itself), and the sliver taken by
                // that triangle's side would count the wrong way. Only a loop of seams, which
                // runs either way round, takes the triangle's word.
                add_sliver(bc, -static_cast<double>(either_way ? side : domain_side), lines, curves,
                           curve_scale, pieces);
            }
            base += n;
        }
    }

    const bool affine = affine_parametrisation(surface);
    // The piece's sums by the rule of n points per direction.
    // (kinked, when given: whether a sliver's image kinks at a patch border between nodes.)
    const auto rule = [&](const Piece& p, int n, bool* kinked = nullptr) {
        Sums sums;
        if (p.cell) {
            rectangle_rule(s, p.triangle[0], p.triangle[1], rules.g(n), ref, sense, sums);
        } else if (p.sliver < 0) {
            const auto& [a, b, c] = p.triangle;
            triangle_rule(s, a, b, c, rules.g(n), ref, sense, sums);
        } else if (p.green) {
            const auto k = static_cast<std::size_t>(p.sliver);
            Sums raw;
            green_rule(s, curves[k], p.tau0, p.tau1, rules.g(n), rules.exact_quadratic,
                       green_ref[k], ref, sense, raw);
            sums.add(raw, curve_scale[k]);
        } else {
            const auto k = static_cast<std::size_t>(p.sliver);
            Sums raw;
            const bool kink =
                sliver_rule(s, curves[k], p.tau0, p.tau1, rules.g(n),
                            affine ? rules.exact_quadratic : rules.across(n), ref, sense,
                            lines.at[0].empty() && lines.at[1].empty() ? nullptr : &lines, raw);
            if (kinked) {
                *kinked = kink;
            }
            sums.add(raw, curve_scale[k]);
        }
        return sums;
    };
    // Its estimates from the highest rule's sums and the lower ones' (low: none yet).
    const auto estimate = [&](Piece& p, const Estimated* low) {
        // (A Green piece's terms cancel round the loop, its value may be far larger than the
        // face's: the round-off is claimed once for the face instead.)
        const double magnitude = p.green ? 0.0 : std::abs(p.hi.area);
        const Estimated& mid = p.mid;
        const Estimated none;
        const Estimated& l = low ? *low : none;
        const bool rated = low != nullptr;
        p.rated = rated;
        p.area_error = rule_error(std::abs(p.hi.area - mid.area), std::abs(mid.area - l.area),
                                  rated, magnitude);
        p.flux_error = rule_error(std::abs(p.hi.flux - mid.flux), std::abs(mid.flux - l.flux),
                                  rated, magnitude * scale);
        p.second_error =
            rule_error((p.hi.second - mid.second).norm(), (mid.second - l.second).norm(), rated,
                       magnitude * scale * scale);
    };
    // Only a triangle's estimate is rated: a sliver's boundary image can kink (an edge
    // clamped at its patch's border, a knot of the surface under it) where the rules'
    // differences shrink without converging, so its estimate stays the plain difference;
    // so does a knot cell's, which starts as a whole span (a rational patch's cell of
    // as1-oc-214 had its three rules shrink geometrically and still err six times the
    // rated estimate in its flux).
    const auto can_rate = [&](const Piece& p) {
        return p.sliver < 0 && !p.cell && p.order - 2 * kErrorRuleDrop >= 1;
    };
    // The piece by the rule of `order` points and the one two points lower, with the plain
    // estimate; a piece raised from order − kErrorRuleDrop keeps its rules as the lower ones
    // (and, a triangle, is rated at no cost).
    const auto evaluate = [&](Piece& p, int order) {
        if (p.sliver < 0 && !p.cell && affine) {
            const auto& [a, b, c] = p.triangle;
            p.hi = Sums{};
            triangle_rule(s, a, b, c, rules.exact_quadratic, ref, sense, p.hi);
            p.order = order;
            p.rated = true;
            p.area_error = 0.0;
            p.flux_error = 0.0;
            p.second_error = 0.0;
            return;
        }
        const int mid = std::max(1, order - kErrorRuleDrop);
        const bool raised = p.order > 0 && p.order == mid;
        const Estimated previous_mid = p.mid;
        p.mid = Estimated(raised ? p.hi : rule(p, mid));
        bool kinked = false;
        p.hi = rule(p, order, &kinked);
        p.order = order;
        estimate(p, raised && can_rate(p) ? &previous_mid : nullptr);
        // A sliver beside a side whose image leaves and rejoins the patch border between
        // the samples that set its cuts: across the kinks the rules can agree and both be
        // wrong, so the piece is held to be as uncertain as it is large (and is split).
        if (kinked && curves[static_cast<std::size_t>(p.sliver)].base_axis >= 0) {
            p.area_error = std::max(p.area_error, std::abs(p.hi.area));
            p.flux_error = std::max(p.flux_error, std::abs(p.hi.flux));
            p.second_error = std::max(p.second_error, p.hi.second.norm());
        }
    };
    // The rate from a third rule, four points below the highest: only for pieces the
    // refinement would otherwise raise or split.
    const auto rate = [&](Piece& p) {
        const Estimated low(rule(p, p.order - 2 * kErrorRuleDrop));
        estimate(p, &low);
    };
    // With refinement, a triangle, and any piece of a plane or elementary surface, starts two
    // points lower and is raised to the full order only where its estimate asks for it: there
    // the integrands are low-frequency trigonometric and polynomial (a plane's slivers: its
    // boundary images are affine images of its edges, sampled knot span by knot span), and a
    // triangle (cut along the knot lines) sees a smooth integrand, so the lower rule is
    // already exact to round-off on most pieces; the raise re-uses both of its rules and
    // rates a triangle's estimate at no cost. Elsewhere (B-splines, revolutions, offsets) a
    // sliver whose boundary image kinks can look converged at the lower order while it is
    // not (on nist_ctc_02's ap242-e2 export a B-spline face came out 7e-9 off, 100 times its
    // bound), and a knot cell's estimate is never rated, so those start at the full order.
    const bool refining = refine.relative_accuracy > 0.0 && refine.max_splits > 0;
    const int full_order = rules.highest;
    const bool elementary = std::holds_alternative<Plane>(surface) ||
                            std::holds_alternative<CylindricalSurface>(surface) ||
                            std::holds_alternative<ConicalSurface>(surface) ||
                            std::holds_alternative<SphericalSurface>(surface) ||
                            std::holds_alternative<ToroidalSurface>(surface);
    const int start_order = refining && elementary && full_order - 3 * kErrorRuleDrop >= 1
                                ? full_order - kErrorRuleDrop
                                : full_order;
    const int triangle_start =
        refining && full_order - 3 * kErrorRuleDrop >= 1 ? full_order - kErrorRuleDrop : full_order;
    for (Piece& p : pieces) {
        evaluate(p, p.sliver < 0 && !p.cell ? triangle_start : start_order);
    }

    // Local refinement: raise the order of the piece whose estimate is largest (flux in area
    // units), or split it once it is at the full order, until the face's summed estimate
    // meets the target or the budget of splits runs out.
    const auto weight = [&](const Piece& p) {
        return std::max({p.area_error, p.flux_error / scale, p.second_error / (scale * scale)});
    };
    double area = 0.0, area_error = 0.0, flux_error = 0.0, second_error = 0.0;
    for (const Piece& p : pieces) {
        area += p.hi.area;
        area_error += p.area_error;
        flux_error += p.flux_error;
        second_error += p.second_error;
    }
    const auto unmet = [&] {
        const double target = refine.relative_accuracy * std::abs(area);
        return area_error > target || flux_error > target * scale ||
               second_error > target * scale * scale;
    };
    if (refining && unmet()) {
        // Largest weight first; ties by index, so the order is the same on every run.
        std::vector<std::pair<double, std::size_t>> heap;
        heap.reserve(pieces.size());
        const auto before = [](const auto& x, const auto& y) {
            return x.first < y.first || (!(y.first < x.first) && x.second > y.second);
        };
        for (std::size_t i = 0; i < pieces.size(); ++i) {
            heap.emplace_back(weight(pieces[i]), i);
        }
        std::make_heap(heap.begin(), heap.end(), before);
        for (int split = 0; split < refine.max_splits && !heap.empty() && unmet();) {
            std::pop_heap(heap.begin(), heap.end(), before);
            const std::size_t k = heap.back().second;
            heap.pop_back();
            // A piece not yet rated gets its rate from a third rule, one below the full order
            // is raised to it; either way it is estimated afresh and queued again.
            const bool to_rate = !pieces[k].rated && can_rate(pieces[k]);
            if (to_rate || pieces[k].order < full_order) {
                Piece& p = pieces[k];
                area -= p.hi.area;
                area_error -= p.area_error;
                flux_error -= p.flux_error;
                second_error -= p.second_error;
                if (to_rate) {
                    rate(p);
                } else {
                    evaluate(p, full_order);
                }
                area += p.hi.area;
                area_error += p.area_error;
                flux_error += p.flux_error;
                second_error += p.second_error;
                heap.emplace_back(weight(p), k);
                std::push_heap(heap.begin(), heap.end(), before);
                continue;
            }
            ++split;
            const Piece parent = pieces[k];
            std::vector<Piece> children;
            if (parent.cell) {
                const Point2& lo = parent.triangle[0];
                const Point2& hi = parent.triangle[1];
                const Point2 mid = 0.5 * (lo + hi);
                for (const auto& [a, b] :
                     {std::pair{lo, mid},
                      std::pair{Point2(mid.x(), lo.y()), Point2(hi.x(), mid.y())},
                      std::pair{Point2(lo.x(), mid.y()), Point2(mid.x(), hi.y())},
                      std::pair{mid, hi}}) {
                    Piece child;
                    child.cell = true;
                    child.triangle = {a, b, Point2::Zero()};
                    children.push_back(child);
                }
            } else if (parent.sliver < 0) {
                const auto& [a, b, c] = parent.triangle;
                const Point2 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
                for (const std::array<Point2, 3>& t :
                     {std::array<Point2, 3>{a, ab, ca}, std::array<Point2, 3>{ab, b, bc},
                      std::array<Point2, 3>{ca, bc, c}, std::array<Point2, 3>{ab, bc, ca}}) {
                    Piece child;
                    child.triangle = t;
                    children.push_back(child);
                }
            } else {
                // Split at a kink where the image meets a border, else in the middle.
                const double span = parent.tau1 - parent.tau0;
                double mid = 0.5 * (parent.tau0 + parent.tau1);
                const auto kink = curves[static_cast<std::size_t>(parent.sliver)].border_change(
                    parent.tau0, parent.tau1);
                if (kink && *kink > parent.tau0 + kKinkMargin * span &&
                    *kink < parent.tau1 - kKinkMargin * span) {
                    mid = *kink;
                }
                Piece first = parent, second = parent;
                first.tau1 = mid;
                second.tau0 = mid;
                children = {first, second};
            }
            area -= parent.hi.area;
            area_error -= parent.area_error;
            flux_error -= parent.flux_error;
            second_error -= parent.second_error;
            for (std::size_t c = 0; c < children.size(); ++c) {
                Piece& child = children[c];
                child.order = 0;
                child.rated = false;
                evaluate(child, parent.order);
                area += child.hi.area;
                area_error += child.area_error;
                flux_error += child.flux_error;
                second_error += child.second_error;
                const std::size_t at = c == 0 ? k : pieces.size();
                if (c == 0) {
                    pieces[k] = child;
                } else {
                    pieces.push_back(child);
                }
                heap.emplace_back(weight(pieces[at]), at);
                std::push_heap(heap.begin(), heap.end(), before);
            }
        }
    }
    Sums sums;
    out.area_error = 0.0;
    out.flux_error = 0.0;
    out.triangles = 0;
    out.slivers = 0;
    for (const Piece& p : pieces) {
        sums.add(p.hi, 1.0);
        out.area_error += p.area_error;
        out.flux_error += p.flux_error;
        out.triangles += p.sliver < 0 ? 1 : 0;
        out.slivers += p.sliver < 0 ? 0 : 1;
    }
    if (tri.by_boundary) {
        // Its loops bound it exactly as they run (quadrature_triangulation checked that the
        // polygon of their samples neither crosses itself nor nests against their senses).
        // Straight pieces are exact (as a polygon's triangles would be): only curved ones
        // need the round-off of their terms claimed.
        sums.add(green_straight, green_sense);
        if (!curves.empty()) {
            const double round_off = kRoundOffFraction * std::abs(sums.area);
            out.area_error += round_off;
            out.flux_error += round_off * scale;
        }
        out.triangulated = false;
        out.crossed_chords = 0;
        out.misplaced_area = 0.0;
        return sums;
    }
    // Faults of the polygon too small to notice at the quadrature's accuracy do not count.
    if (!(misplaced > kHarmlessCrossingFraction * std::abs(sums.area))) {
        out.crossed_chords = 0;
    }
    out.misplaced_area = out.crossed_chords > 0 ? misplaced : 0.0;
    // Whatever the chords did, the triangles must cover what the loops enclose: in (u, v)
    // their area is the loops' signed areas summed (a loop that touches another a round-off
    // away can leave the triangulation's inside-outside reading wrong without any chord
    // crossing measurably).
    // Both sums carry round-off of the size of their terms, not of their result: a sliver
    // face far from the (u, v) origin has a tiny area from large cross products.
    double enclosed = 0.0, covered = 0.0, magnitude = 0.0;
    for (const DomainLoop& l : tri.domain.loops) {
        enclosed += l.signed_area;
        const std::size_t n = l.points.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Point2& a = l.points[i].uv;
            const Point2& b = l.points[(i + 1) % n].uv;
            magnitude += std::abs(a.x() * b.y()) + std::abs(b.x() * a.y());
        }
    }
    if (whole) {
        // The cells cover the rectangle the loop runs round; what the loop strays from its
        // sides, at the face's mean area element, is within the estimate.
        const double strip = whole->strip(sums.area);
        out.area_error += strip;
        out.flux_error += strip * scale;
        return sums;
    }
    if (near) {
        return sums;  // the slivers make up exactly what the cells leave
    }
    for (std::size_t k = 0; k < tri.triangles.size(); ++k) {
        covered += uv_area(k);
    }
    const double round_off = kShoelaceRoundOff * std::numeric_limits<double>::epsilon() * magnitude;
    if (std::abs(covered - std::abs(enclosed)) > kHarmlessCrossingFraction * covered + round_off) {
        ++out.crossed_chords;
        // In space, about that (u, v) area times the face's mean area element.
        const double missing = std::abs(covered - std::abs(enclosed));
        out.uncovered_area = covered > 0.0 ? missing * std::abs(sums.area) / covered
                                           : std::numeric_limits<double>::infinity();
    }
    return sums;
}

}  // namespace

Point3 detail::reference_point(const ModelSampling& sampling, std::span<const FaceId> faces,
                               const Model& m) {
    Eigen::AlignedBox3d box;
    for (const FaceId f : faces) {
        for (const EdgeId e : face_edges(m, f)) {
            for (const NodeId n : sampling.edges[e.index()].nodes) {
                box.extend(sampling.nodes[n]);
            }
        }
    }
    return box.isEmpty() ? Point3::Zero() : Point3(box.center());
}

FaceIntegrals integrate_face(const Model& m, const FaceTriangulation& tri,
                             const ModelSampling& /*sampling*/, const Point3& ref,
                             const Tolerance& tol, int gauss_points, bool orient_by_loops,
                             const QuadratureRefinement& refine) {
    FaceIntegrals out;
    out.face = tri.face;
    if (!tri.ok()) {
        out.problem = tri.problem;
        return out;
    }
    out.remark = tri.domain.remark;
    out.area_uncertainty = tri.domain.area_uncertainty;
    Rules rules;
    rules.highest = std::max(1, gauss_points);
    rules.by_points.resize(static_cast<std::size_t>(rules.highest) + 1);
    for (int k = 1; k <= rules.highest; ++k) {
        rules.by_points[static_cast<std::size_t>(k)] = gauss_legendre(k);
    }
    rules.exact_quadratic = gauss_legendre(2);
    const Sums hi = integrate(m, tri, ref, tol, rules, orient_by_loops, refine, out);
    out.normal_along_uv = tri.domain.normal_along_uv;
    out.area = hi.area;
    out.first_moment = hi.moment;
    out.flux = hi.flux;
    out.second_flux = hi.second;
    out.vector_area = hi.normal;
    out.first_flux = hi.first_flux;
    return out;
}

ModelSampling detail::mass_sampling(const Model& m, std::span<const FaceId> faces,
                                    const Tolerance& tol, const MassOptions& options) {
    TessellationOptions topt = options.tessellation;
    if (!(topt.chordal_deviation > 0.0)) {
        topt.chordal_deviation = options.relative_chordal_deviation *
                                 (options.model_size > 0.0 ? options.model_size : model_size(m));
    }
    std::vector<EdgeId> edges;
    for (const FaceId f : faces) {
        for (const EdgeId e : face_edges(m, f)) {
            edges.push_back(e);
        }
    }
    return sample_edges(m, tol, topt, edges);
}

MassProperties face_mass_properties(const Model& m, std::span<const FaceId> faces,
                                    const Tolerance& tol, const MassOptions& options) {
    return face_mass_table(m, faces, tol, options).total;
}

namespace {

// The face's boundary polygon's length in space (short of the boundary's own by the chords'
// sagittas).
double boundary_length(const FaceTriangulation& tri, const ModelSampling& sampling) {
    double length = 0.0;
    for (const DomainLoop& l : tri.domain.loops) {
        for (std::size_t i = 0; i < l.points.size(); ++i) {
            const NodeId a = l.points[i].node, b = l.points[(i + 1) % l.points.size()].node;
            if (a < sampling.nodes.size() && b < sampling.nodes.size()) {
                length += (sampling.nodes[a] - sampling.nodes[b]).norm();
            }
        }
    }
    return length;
}

}  // namespace

FaceIntegrals detail::measure_face(const Model& m, FaceId f, const FaceTriangulation& tri,
                                   const ModelSampling& sampling, const Point3& ref,
                                   const Tolerance& tol, const MassOptions& options, double size) {
    const QuadratureRefinement refine{options.relative_accuracy, size,
                                      options.max_quadrature_splits};
    FaceIntegrals fi = integrate_face(m, tri, sampling, ref, tol, options.gauss_points,
                                      options.orient_by_loops, refine);
    // The face alone, its edges sampled finer than last time.
    TessellationOptions fine = options.tessellation;
    fine.chordal_deviation = sampling.chordal_deviation;
    const auto resample = [&] {
        fine.angle_tolerance *= kAdaptiveAngleFactor;
        fine.chordal_deviation *= kAdaptiveDeviationFactor;
        const std::vector<EdgeId> own = face_edges(m, f);
        const ModelSampling local = sample_edges(m, tol, fine, own);
        if (local.nodes.size() > kMaxResampledNodes) {
            FaceIntegrals none;
            none.face = f;
            none.problem = "too many boundary samples";
            return none;
        }
        const FaceTriangulation finer = detail::quadrature_triangulation(m, f, local, tol);
        return integrate_face(m, finer, local, ref, tol, options.gauss_points,
                              options.orient_by_loops, refine);
    };
    // Crossed chords first: until they are gone the values are not the face's at all. A
    // crossing that finer samples leave as it was is the file's own (a loop written across
    // itself, chamfers a round-off long folded back over their corner): sampling more
    // changes nothing.
    // What the crossings can misplace within what the file leaves undefined anyway (its
    // linear tolerance along the face's boundary) lets the values stand, that much less sure.
    // Only a crossed face needs it: not measured on the way of every other face.
    const double band =
        fi.ok() && fi.crossed_chords > 0 ? tol.linear() * boundary_length(tri, sampling) : 0.0;
    int levels = 0;
    const double first_misplaced = fi.misplaced_area;
    while (levels < kBoundaryResamplingLevels && fi.ok() && fi.crossed_chords > 0) {
        FaceIntegrals next = resample();
        ++levels;
        if (!next.ok()) {
            break;
        }
        // Finer samples do no more once what the crossings can misplace stays as it was
        // (the file's own crossing), or is within the band: a face whose boundary meets
        // itself tangentially crosses at every sampling, a sliver that only shrinks, and
        // each level costs four times the last. (A triangulation that does not cover the
        // loops can come right at the next level: that alone is no reason to stop.)
        // A region left uncovered just as large as before is the crossing's too.
        const bool uncovered_stays =
            next.uncovered_area == 0.0 ||
            (fi.uncovered_area > 0.0 &&
             next.uncovered_area >= kPersistentCrossing * fi.uncovered_area &&
             fi.uncovered_area >= kPersistentCrossing * next.uncovered_area);
        const bool stays =
            next.crossed_chords > 0 &&
            ((uncovered_stays && next.misplaced_area >= kPersistentCrossing * fi.misplaced_area) ||
             next.misplaced_area + next.uncovered_area <= band);
        // (No extrapolating a crossing's shrinking from the first levels to give up early:
        // real ones shrink slowly over the first finer samplings and then vanish, as in
        // KiCad's Diode_Bridge_DIGITRON_KBPC_T and Fuseholder_Cylinder-5x20mm models.)
        fi = std::move(next);
        if (stays) {
            break;
        }
    }
    const double doubt = fi.misplaced_area + fi.uncovered_area;
    if (fi.ok() && fi.crossed_chords > 0 && doubt <= band) {
        fi.area_error += doubt;
        fi.flux_error += doubt * size;
        fi.crossed_chords = 0;
    }
    if (fi.ok() && fi.crossed_chords > 0) {
        const bool files_own = levels > 0 && fi.misplaced_area > 0.0 &&
                               fi.misplaced_area >= kPersistentCrossing * first_misplaced;
        std::string why = files_own ? "its loops as the file writes them cross (as much after " +
                                          std::to_string(levels) + " finer samplings)"
                                    : "its boundary's (u, v) image still crosses itself after " +
                                          std::to_string(levels) + " finer samplings";
        if (std::isfinite(doubt)) {
            char area[32];
            std::snprintf(area, sizeof area, "%.3g", doubt);
            why += std::string(": an area of ") + area + " could lie on either side";
        }
        // The file's own crossing is as defined as the face will ever be: its values stand
        // with the doubt as their uncertainty, so long as the doubt leaves a value at all.
        // A crossing of our imaging that finer samples still shrink is not the face's.
        if (files_own && std::isfinite(doubt) && doubt < std::abs(fi.area)) {
            fi.area_uncertainty += doubt;
            fi.crossed_chords = 0;
            fi.remark += (fi.remark.empty() ? "" : "; ") + why;
        } else {
            fi.problem = why;
        }
    }
    // A face whose two rules still disagree after the local refinement is
    // re-triangulated finer until they agree to the target or the levels run out.
    for (int level = 0; level < options.max_adaptive_levels && fi.ok() &&
                        (fi.area_error > options.relative_accuracy * std::abs(fi.area) ||
                         fi.flux_error > options.relative_accuracy * std::abs(fi.area) * size);
         ++level) {
        FaceIntegrals next = resample();
        if (!next.ok() || next.crossed_chords > 0) {
            break;
        }
        next.area_uncertainty = fi.area_uncertainty;
        next.remark = fi.remark;
        fi = std::move(next);
    }
    // An area in doubt moves the flux by at most that area times the lever arm.
    fi.flux_uncertainty = fi.area_uncertainty * size;
    return fi;
}

FaceIntegrals detail::about(const FaceIntegrals& fi, const Point3& from, const Point3& to) {
    // r − to = (r − from) + d: every moment is a polynomial in d.
    const Vector3 d = from - to;
    FaceIntegrals out = fi;
    out.first_moment = fi.first_moment + fi.area * d;
    out.flux = fi.flux + d.dot(fi.vector_area);
    out.second_flux = fi.second_flux + 2.0 * d.cwiseProduct(fi.first_flux) +
                      d.cwiseProduct(d).cwiseProduct(fi.vector_area);
    out.first_flux = fi.first_flux + d.cwiseProduct(fi.vector_area);
    return out;
}

MassProperties detail::total_of(std::span<const FaceIntegrals> faces, const Point3& ref) {
    MassProperties out;
    Vector3 moment = Vector3::Zero(), second = Vector3::Zero();
    double flux = 0.0;
    for (const FaceIntegrals& fi : faces) {
        if (!fi.ok()) {
            out.failed_faces.emplace_back(fi.face, fi.problem);
            continue;
        }
        ++out.faces;
        out.triangles += fi.triangles;
        out.area += fi.area;
        moment += fi.first_moment;
        flux += fi.flux;
        second += fi.second_flux;
        out.area_error += fi.area_error;
        out.volume_error += fi.flux_error / 3.0;
        out.area_uncertainty += fi.area_uncertainty;
        out.volume_uncertainty += fi.flux_uncertainty / 3.0;
        out.vector_area += fi.vector_area;
        if (!fi.remark.empty()) {
            out.remarks.emplace_back(fi.face, fi.remark);
        }
    }
    out.volume = flux / 3.0;
    out.area_centroid = out.area > 0.0 ? Point3(ref + moment / out.area) : ref;
    out.centroid = std::abs(out.volume) > 0.0 ? Point3(ref + second / (2.0 * out.volume)) : ref;
    return out;
}

namespace {

// A face's domain with its boundary points as the only vertices, and no triangles.
FaceTriangulation untriangulated(FaceId f, FaceDomain domain) {
    FaceTriangulation out;
    out.face = f;
    for (const DomainLoop& l : domain.loops) {
        for (const BoundaryPoint& p : l.points) {
            out.uv.push_back(p.uv);
            out.nodes.push_back(p.node);
        }
    }
    out.boundary_alias.resize(out.uv.size());
    std::iota(out.boundary_alias.begin(), out.boundary_alias.end(), std::uint32_t{0});
    out.domain = std::move(domain);
    return out;
}

// Whether a plane face's loops bound its domain as they run, so that Green's theorem round
// them is the domain's integral: one loop runs the domain's way round (its outer one), every
// other the opposite way (its holes), and the polygon of their samples crosses nowhere (where
// it does, the triangulation and its checks decide what the file means: a loop written
// across itself, a hole turned round).
bool bounds_as_written(const FaceDomain& domain, const Tolerance& tol) {
    const double sense = domain.normal_along_uv ? 1.0 : -1.0;
    int outer = 0;
    std::vector<std::vector<Point2>> polygons;
    for (const DomainLoop& l : domain.loops) {
        if (l.points.size() < 2 || !l.closed) {
            return false;
        }
        for (const UvSource src : l.source) {
            if (src == UvSource::pole) {
                return false;
            }
        }
        const double along = sense * l.signed_area;
        if (!(std::abs(along) > 0.0)) {
            return false;  // no area to tell its sense by
        }
        outer += along > 0.0 ? 1 : 0;
        std::vector<Point2>& p = polygons.emplace_back();
        for (const BoundaryPoint& q : l.points) {
            p.push_back(q.uv);
        }
    }
    if (outer != 1) {
        return false;
    }
    // On a plane the area element is one number: any will do to weigh a crossing.
    return crossing_chords(polygons, [](const Point2&) { return 1.0; }, tol).chords == 0;
}

}  // namespace

FaceTriangulation detail::quadrature_triangulation(const Model& m, FaceId f,
                                                   const ModelSampling& sampling,
                                                   const Tolerance& tol) {
    FaceDomain domain = face_domain(m, f, sampling, tol);
    const Surface& surface = m.face_surface(f);
    // (Only a cylinder or cone can be a whole band: no other surface's FaceSurface is built.)
    if (domain.ok() && (std::holds_alternative<CylindricalSurface>(surface) ||
                        std::holds_alternative<ConicalSurface>(surface))) {
        const detail::FaceSurface s(surface, tol);
        if (const std::optional<WholeRectangle> band = whole_band(m, domain, s, surface, tol)) {
            FaceTriangulation out = untriangulated(f, std::move(domain));
            out.band = *band;
            return out;
        }
    }
    // A plane face is integrated along its boundary (green_rule), untriangulated, wherever
    // its loops bound it as they run.
    if (domain.ok() && std::holds_alternative<Plane>(surface) && bounds_as_written(domain, tol)) {
        FaceTriangulation out = untriangulated(f, std::move(domain));
        out.by_boundary = true;
        return out;
    }
    return triangulate_domain(m, f, std::move(domain), sampling, tol);
}

MassTable face_mass_table(const Model& m, std::span<const FaceId> faces, const Tolerance& tol,
                          const MassOptions& options) {
    MassTable table;
    table.faces.reserve(faces.size());
    const ModelSampling sampling = detail::mass_sampling(m, faces, tol, options);
    const Point3 ref = detail::reference_point(sampling, faces, m);
    const double size = options.model_size > 0.0 ? options.model_size : model_size(m);
    for (const FaceId f : faces) {
        const FaceTriangulation tri = detail::quadrature_triangulation(m, f, sampling, tol);
        table.faces.push_back(detail::measure_face(m, f, tri, sampling, ref, tol, options, size));
    }
    table.total = detail::total_of(table.faces, ref);
    return table;
}

MassProperties shell_mass_properties(const Model& m, ShellId shell, const Tolerance& tol,
                                     const MassOptions& options) {
    const std::vector<FaceId> faces = shell_faces(m, shell);
    return face_mass_properties(m, faces, tol, options);
}

MassProperties solid_mass_properties(const Model& m, SolidId solid, const Tolerance& tol,
                                     const MassOptions& options) {
    return solid_mass_table(m, solid, tol, options).total;
}

MassTable solid_mass_table(const Model& m, SolidId solid, const Tolerance& tol,
                           const MassOptions& options) {
    std::vector<FaceId> faces;
    for (const ShellId sh : solid_shells(m, solid)) {
        for (const FaceId f : shell_faces(m, sh)) {
            faces.push_back(f);
        }
    }
    return face_mass_table(m, faces, tol, options);
}

std::optional<double> face_area(const Model& m, FaceId face, const Tolerance& tol,
                                const MassOptions& options) {
    const FaceId one[] = {face};
    const MassProperties mp = face_mass_properties(m, one, tol, options);
    if (!mp.ok()) {
        return std::nullopt;
    }
    return mp.area;
}

std::vector<std::optional<double>> face_areas(const Model& m, std::span<const FaceId> faces,
                                              const Tolerance& tol, const MassOptions& options) {
    const ModelSampling sampling = detail::mass_sampling(m, faces, tol, options);
    const Point3 ref = detail::reference_point(sampling, faces, m);
    std::vector<std::optional<double>> out;
    out.reserve(faces.size());
    for (const FaceId f : faces) {
        const FaceTriangulation tri = detail::quadrature_triangulation(m, f, sampling, tol);
        const FaceIntegrals fi = integrate_face(m, tri, sampling, ref, tol, options.gauss_points);
        out.push_back(fi.ok() ? std::optional<double>(fi.area) : std::nullopt);
    }
    return out;
}

std::optional<double> shell_volume(const Model& m, ShellId shell, const Tolerance& tol) {
    MassOptions opt;
    opt.orient_by_loops = false;
    const MassProperties mp = shell_mass_properties(m, shell, tol, opt);
    if (!mp.ok() || mp.faces == 0) {
        return std::nullopt;
    }
    return mp.volume;
}

}  // namespace brepscope::analysis::measures
