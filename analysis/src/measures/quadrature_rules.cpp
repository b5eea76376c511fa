#include "quadrature_rules.hpp"

#include <algorithm>
#include <cmath>

namespace brepscope::analysis::measures::detail {

using namespace topology;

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

bool sliver_rule(const detail::FaceSurface& s, const BoundaryCurve& bc, double tau0, double tau1,
                 const GaussLegendre& gt, const GaussLegendre& gl, const Point3& ref, double sense,
                 const KnotLines* lines, Sums& out, const GaussLegendre* thin,
                 const Vector2& thin_reach) {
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
        const GaussLegendre& across =
            thin && std::abs(dl.x()) <= thin_reach.x() && std::abs(dl.y()) <= thin_reach.y() ? *thin
                                                                                             : gl;
        cuts.clear();
        if (lines) {
            line_crossings(*lines, 0, c.x(), gamma.x(), 0.0, cuts);
            line_crossings(*lines, 1, c.y(), gamma.y(), 0.0, cuts);
            std::sort(cuts.begin(), cuts.end());
        }
        for (std::size_t part = 0; part <= cuts.size(); ++part) {
            const double l0 = part == 0 ? 0.0 : cuts[part - 1];
            const double l1 = part == cuts.size() ? 1.0 : cuts[part];
            for (std::size_t j = 0; j < across.x.size(); ++j) {
                const double lambda = l0 + (l1 - l0) * across.x[j];
                const Vector2 dtau = (1.0 - lambda) * dc + lambda * dgamma;
                const double det = dtau.x() * dl.y() - dtau.y() * dl.x();
                const Point2 p = c + lambda * dl;
                batch.add(p, span * gt.w[i] * (l1 - l0) * across.w[j] * det);
            }
        }
    }
    return any_border != all_borders;
}

Vector2 thin_sliver_reach(const KnotLines& lines) {
    Vector2 reach;
    for (int d = 0; d < 2; ++d) {
        double finest = 1.0;
        const std::vector<double>& at = lines.at[d];
        for (std::size_t k = 1; k < at.size(); ++k) {
            if (at[k] > at[k - 1]) {
                finest = std::min(finest, at[k] - at[k - 1]);
            }
        }
        reach[d] = kThinSliverFraction * finest;
    }
    return reach;
}

namespace {

// The outer rule's weight along the boundary: dv for an inner integral along u, −du for one
// along v.
double green_outer(const Vector2& d, int axis) {
    return axis == 0 ? d.y() : -d.x();
}

}  // namespace

void green_inner(PointBatch& batch, const Point2& uv, double ref_coord, double w,
                 const GaussLegendre& inner, int axis) {
    const double d = uv[axis] - ref_coord;
    for (std::size_t k = 0; k < inner.x.size(); ++k) {
        Point2 p = uv;
        p[axis] = ref_coord + d * inner.x[k];
        batch.add(p, w * d * inner.w[k]);
    }
}

void green_rule(const detail::FaceSurface& s, const BoundaryCurve& bc, double tau0, double tau1,
                const GaussLegendre& gt, const GaussLegendre& inner, double ref_coord,
                const Point3& ref, double sense, Sums& out, int axis) {
    const double span = tau1 - tau0;
    PointBatch batch(s, ref, sense, out);
    ImageWalk walk;
    for (std::size_t i = 0; i < gt.x.size(); ++i) {
        const double tau = tau0 + span * gt.x[i];
        Point2 gamma;
        Vector2 dgamma;
        walk.next(bc, tau, &gamma, &dgamma, nullptr);
        green_inner(batch, gamma, ref_coord, span * gt.w[i] * green_outer(dgamma, axis), inner,
                    axis);
    }
}

void green_segment(const detail::FaceSurface& s, const Point2& a, const Point2& b,
                   const GaussLegendre& rule, const GaussLegendre& inner, double ref_coord,
                   const Point3& ref, double sense, Sums& out, int axis) {
    const Vector2 d = b - a;
    PointBatch batch(s, ref, sense, out);
    for (std::size_t i = 0; i < rule.x.size(); ++i) {
        green_inner(batch, a + rule.x[i] * d, ref_coord, rule.w[i] * green_outer(d, axis), inner,
                    axis);
    }
}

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

void add_sliver(const BoundaryCurve& bc, double scale, const KnotLines& lines,
                std::vector<BoundaryCurve>& curves, std::vector<double>& curve_scale,
                std::vector<Piece>& pieces, std::vector<double> cuts) {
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

}  // namespace brepscope::analysis::measures::detail
