#pragma once

// The rules a face's quadrature pieces are integrated by: triangles, rectangles, slivers
// between a chord and the exact boundary, and a plane's boundary pieces by Green's
// theorem; and the pieces themselves (Piece), cut where their integrand kinks.

#include <array>
#include <vector>

#include "boundary_curve.hpp"
#include "brepscope/kernel/gauss_legendre.hpp"
#include "knot_lines.hpp"
#include "quadrature_sums.hpp"

namespace brepscope::analysis::measures::detail {

// Collapsed (Duffy) product rule on the triangle a, b, c (counter-clockwise).
void triangle_rule(const detail::FaceSurface& s, const Point2& a, const Point2& b, const Point2& c,
                   const GaussLegendre& g, const Point3& ref, double sense, Sums& out);

// ∫∫ g over the map x(tau, lambda) = c(tau) + lambda (γ(tau) − c(tau)) with its signed
// Jacobian, for tau in [tau0, tau1]: the region between the chord and the exact boundary.
// Where the segment from c(tau) to γ(tau) crosses a knot line (lines, if any), the λ rule
// runs on each side of it: the integrand kinks there.
// Returns whether the image's nodes disagree on which patch borders they lie on (the image
// kinks between them).
// Thin: at a node where the segment from c(tau) to γ(tau) reaches at most `thin_reach` in
// each direction, the λ rule is `thin` instead (when given): see kThinSliverFraction.
bool sliver_rule(const detail::FaceSurface& s, const BoundaryCurve& bc, double tau0, double tau1,
                 const GaussLegendre& gt, const GaussLegendre& gl, const Point3& ref, double sense,
                 const KnotLines* lines, Sums& out, const GaussLegendre* thin = nullptr,
                 const Vector2& thin_reach = Vector2::Zero());

// How thin a sliver must be, at a node along it, for two points across to integrate it:
// this fraction of the surface's finest knot span in each direction (of one unit of
// parameter where it has no knots, or its knots are wider apart). Across, the integrand is
// smooth (its knot lines are cut out) and varies on the scale of those spans; the two-point
// rule's error is of the order of the fourth derivative, (1e-4)^3 / 4320 of the integrand
// there with the Jacobian linear in λ: below round-off, so both the highest rule and the
// one that estimates its error take it, and the estimate is the one along the boundary.
// The side slivers of a B-spline face beside its rectangle are thinner by far.
constexpr double kThinSliverFraction = 1e-4;

// thin_reach for a face: kThinSliverFraction of its finest knot spans (KnotLines).
Vector2 thin_sliver_reach(const KnotLines& lines);

// A face by Green's theorem: ∬_D g du dv = ∮ G dv round the loops (each running with the
// domain on its left, as a valid face's do), where G(u, v) = ∫ g(s, v) ds from u_ref to u
// and u_ref is any constant of the loop (its terms over a closed loop cancel); or, along v
// (inner axis 1), ∬_D g du dv = −∮ H du with H(u, v) = ∫ g(u, t) dt from v_ref to v. On a
// plane every integrand g of Sums is a polynomial of degree at most 2 in (u, v), and on a
// cylinder or cone (v along the axis, the radius affine in v and of one sign) of degree at
// most 3 in v, so the inner integral is exact with 2 points (along u on a plane, along v on
// the others). On a plane the outer one is exact too along a straight piece (G is cubic
// there); elsewhere, and along curved pieces, the outer integral takes rules of its own. No
// triangle nor sliver is needed: the boundary is integrated exactly where it runs.
void green_inner(PointBatch& batch, const Point2& uv, double ref_coord, double w,
                 const GaussLegendre& inner, int axis);

// ∫ G dv (or −∫ H du, inner axis 1) along bc's image for tau in [tau0, tau1] by the rule gt.
void green_rule(const detail::FaceSurface& s, const BoundaryCurve& bc, double tau0, double tau1,
                const GaussLegendre& gt, const GaussLegendre& inner, double ref_coord,
                const Point3& ref, double sense, Sums& out, int axis);

// The same along the straight segment a -> b by the outer rule `rule` (on a plane the 2-point
// one, exactly) and the 2-point inner one.
void green_segment(const detail::FaceSurface& s, const Point2& a, const Point2& b,
                   const GaussLegendre& rule, const GaussLegendre& inner, double ref_coord,
                   const Point3& ref, double sense, Sums& out, int axis);

// Tensor-product rule on the (u, v) rectangle [lo, hi].
void rectangle_rule(const detail::FaceSurface& s, const Point2& lo, const Point2& hi,
                    const GaussLegendre& g, const Point3& ref, double sense, Sums& out);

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
    /// By points per direction, 1 to the highest order of any piece (cell_highest): the kept
    /// rules, and beyond them (a face asked for more) `beyond`, from kMaxKeptGaussPoints + 1.
    std::vector<GaussLegendre> beyond;
    const GaussLegendre& g(int n) const {
        return n <= kMaxKeptGaussPoints
                   ? gauss_legendre_rule(n)
                   : beyond[static_cast<std::size_t>(n - kMaxKeptGaussPoints - 1)];
    }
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
    /// A knot cell's: two points more. On a cell the surface is one polynomial (or rational)
    /// piece, its integrands analytic, and a higher rule converges far sooner than the four
    /// quarters a split makes (each as costly as the cell).
    int cell_highest() const { return highest + kCellExtraPoints; }
    static constexpr int kCellExtraPoints = 2;
};

inline bool affine_parametrisation(const Surface& s) {
    return std::holds_alternative<Plane>(s);
}

// `piece` (a stretch tau in [0, 1] of a boundary curve) as the parts between consecutive
// `cuts` (sorted), each longer than kKinkMargin.
void add_cut(Piece piece, const std::vector<double>& cuts, std::vector<Piece>& pieces);

// The sliver between bc's base and its exact boundary as pieces of the quadrature, counted
// with `scale` (+1 or -1: which side of the base the face lies on). Where the base and the
// exact boundary cross a knot line the sliver is only piecewise smooth in tau too: it starts
// as pieces split at both crossings (between them the λ rule is split at the line, see
// sliver_rule).
void add_sliver(const BoundaryCurve& bc, double scale, const KnotLines& lines,
                std::vector<BoundaryCurve>& curves, std::vector<double>& curve_scale,
                std::vector<Piece>& pieces, std::vector<double> cuts = {});

}  // namespace brepscope::analysis::measures::detail
