#pragma once

// A face's exact boundary between two of its sampled points, in (u, v): evaluated from the
// p-curve, or by inverting the edge curve onto the surface (BoundaryCurve), walked node by
// node (ImageWalk), and where it crosses a knot line or reaches a coordinate.

#include <optional>
#include <utility>
#include <vector>

#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"
#include "brepscope/kernel/topology/pcurve.hpp"
#include "periods.hpp"

namespace brepscope::analysis::measures::detail {

using topology::Model;
using topology::PCurve;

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

// A boundary curve's image node after node along tau: each node's image starts Newton from
// the last one's, moved along its tangent (nearer than the chord, so the inversion takes
// fewer steps).
struct ImageWalk {
    bool have_last = false;
    double last_tau = 0.0;
    Point2 last_gamma = Point2::Zero();
    Vector2 last_dgamma = Vector2::Zero();

    void next(const BoundaryCurve& bc, double tau, Point2* gamma, Vector2* dgamma, int* borders) {
        const Point2 predicted = last_gamma + (tau - last_tau) * last_dgamma;
        bc.eval(tau, gamma, dgamma, borders, have_last ? &predicted : nullptr);
        have_last = true;
        last_tau = tau;
        last_gamma = *gamma;
        last_dgamma = *dgamma;
    }
};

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
                    const Tolerance& model_tol);

// Whether the image of the boundary piece from p (of source src) on s is known to be straight:
// a pole or gap segment, a p-curve line, a line on a plane.
bool straight_image(const Model& m, const BoundaryPoint& p, UvSource src, const Surface& s);

// Where between `from` and `to` the image's coordinate `axis` reaches x, by regula falsi
// (Illinois; the boundary is smooth there, so a few evaluations find it to the kink margin);
// nullopt when the two do not bracket it.
std::optional<double> image_reaches(const BoundaryCurve& bc, int axis, double x, double from,
                                    double to, const double* off_at_from = nullptr);

// Where the exact boundary crosses the knot line that its chord crosses at tau (coordinate
// axis): between tau and the end on the other side of the line from the boundary's point
// there, by regula falsi (Illinois; the boundary is smooth there, so a few evaluations find
// the crossing to the kink margin). An end (0 or 1) when the boundary does not cross there.
double boundary_crossing(const BoundaryCurve& bc, int axis, double tau);

// The exact boundary from point i of loop l to the next.
BoundaryCurve boundary_curve(const Model& m, const DomainLoop& l, std::size_t i,
                             const detail::FaceSurface& s, const Tolerance& tol);

// Whether piece i of loop l, whose exact boundary is bc, has a straight (u, v) image known
// without evaluating it: a p-curve line, a line on a plane, a curve along an iso-line of a
// surface of revolution.
bool straight_piece(const Model& m, const DomainLoop& l, std::size_t i, const BoundaryCurve& bc,
                    const Surface& surface, const Tolerance& tol);

// The knots of a boundary curve's edge curve or p-curve, as fractions of the curve's tau.
std::vector<double> curve_knot_fractions(const BoundaryCurve& bc, const Tolerance& tol);

}  // namespace brepscope::analysis::measures::detail
