#include "rectangle_domains.hpp"

#include <algorithm>
#include <cmath>

#include "brepscope/kernel/gauss_legendre.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "chord_crossings.hpp"

namespace brepscope::analysis::measures::detail {

using namespace topology;

namespace {

// Interior points of each boundary piece at which a whole-rectangle domain is checked to
// run along a side.
constexpr int kSideChecks = 5;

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

}  // namespace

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
    if (cone && across_apex(*cone, lo.y(), hi.y(), tol)) {
        return std::nullopt;
    }
    return loop_round_rectangle(m, domain, s, tol, lo, hi);
}

bool across_apex(const ConicalSurface& cone, double lo, double hi, const Tolerance& tol) {
    const double rho_lo = cone.radius() + lo * std::tan(cone.semi_angle());
    const double rho_hi = cone.radius() + hi * std::tan(cone.semi_angle());
    return rho_lo * rho_hi < 0.0 && !tol.is_zero(rho_lo) && !tol.is_zero(rho_hi);
}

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

std::vector<std::pair<Point2, Point2>> knot_cells(const KnotLines& lines, const Point2& lo,
                                                  const Point2& hi, const Tolerance& tol) {
    const std::vector<double> us = cell_lines(lines.at[0], lo.x(), hi.x(), tol);
    const std::vector<double> vs = cell_lines(lines.at[1], lo.y(), hi.y(), tol);
    std::vector<std::pair<Point2, Point2>> out;
    out.reserve((us.size() - 1) * (vs.size() - 1));
    for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
        for (std::size_t i = 0; i + 1 < us.size(); ++i) {
            out.emplace_back(Point2(us[i], vs[j]), Point2(us[i + 1], vs[j + 1]));
        }
    }
    return out;
}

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

}  // namespace brepscope::analysis::measures::detail
