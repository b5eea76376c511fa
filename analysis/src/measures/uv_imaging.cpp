#include "uv_imaging.hpp"

#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "internal.hpp"

namespace brepscope::analysis::measures::detail {

using namespace topology;

namespace {

constexpr double kNearFootTightening = 1e-3;

// Knot spans from which a boundary sample is projected from its neighbour's foot.
constexpr double kNearFootSpans = 256;

double polygon_area(const std::vector<LoopPiece>& pieces) {
    std::vector<Point2> poly;
    for (const LoopPiece& pc : pieces) {
        for (const BoundaryPoint& p : pc.pts) {
            poly.push_back(p.uv);
        }
    }
    return topology::signed_area(poly);
}

}  // namespace

std::optional<Singularity> singular_at(const Point3& p, const Singularities& sing,
                                       const Tolerance& tol) {
    for (const Singularity& s : sing) {
        if (tol.same_point(p, s.point)) {
            return s;
        }
    }
    return std::nullopt;
}

Vector2 align(const detail::Periods& per, const Point2& from, const Point2& to,
              const std::optional<Singularity>& pole) {
    Vector2 off = detail::period_shift(per, from, to);
    if (pole) {
        if (pole->iso == Singularity::Iso::v_constant) {
            off.x() = 0.0;
        } else {
            off.y() = 0.0;
        }
    }
    return off;
}

bool projects_from_neighbour(const Surface& s) {
    const auto* b = std::get_if<BSplineSurface>(&s);
    return b &&
           static_cast<double>(b->u_count() - b->u_degree()) * (b->v_count() - b->v_degree()) >=
               kNearFootSpans;
}

Point2 project_uv(const Surface& s, const Point3& p, const Singularities& sing,
                  const Tolerance& tol, int* free_coord, double* distance,
                  std::optional<Point2>* seed, const BSplineProjector* global) {
    // Newton there is run to a thousandth of the tolerance: from a start that close it stops
    // sooner than the global search's refinement does, and a foot a tolerance off moves a
    // loose-tolerance file's areas by ~1e-8.
    const SurfaceProjection pr =
        seed && seed->has_value()
            ? project_near(s, p, (**seed).x(), (**seed).y(),
                           tol.with_linear(kNearFootTightening * tol.linear()),
                           kPCurveConsistencyFactor * tol.linear())
            : (global ? global->project(p, tol) : project(s, p, tol));
    if (seed)
        *seed = Point2(pr.u, pr.v);
    *distance = pr.distance;
    if (pr.distance > kMaxBoundaryGapFactor * tol.linear()) {
        // Off the surface along its normal: a boundary beside its patch (an edge past a
        // B-spline's border, whose foot is on that border) is not a boundary off it.
        const SurfaceDerivatives d = first_derivatives(s, pr.u, pr.v);
        const Vector3 n = d.du.cross(d.dv);
        if (n.norm() > 0.0)
            *distance = std::abs((p - pr.point).dot(n.normalized()));
    }
    Point2 uv(pr.u, pr.v);
    *free_coord = -1;
    if (const auto sg = singular_at(pr.point, sing, tol)) {
        *free_coord = sg->iso == Singularity::Iso::v_constant ? 0 : 1;
    }
    return uv;
}

void choose_pole_jumps(const detail::Periods& per, std::vector<LoopPiece>& pieces,
                       const std::vector<std::size_t>& junctions, const std::vector<int>& coords,
                       bool returns, const std::optional<Singularity>& closure_pole,
                       double expected_sign, const Tolerance& tol) {
    const std::size_t k = junctions.size();
    std::size_t combos = 1;
    for (std::size_t i = 0; i < k; ++i) {
        combos *= 3;
    }
    const std::vector<LoopPiece> base = pieces;
    auto apply = [&](std::size_t combo) {
        pieces = base;
        Vector2 shift = Vector2::Zero();
        std::size_t j = 0;
        for (std::size_t p = 0; p < pieces.size(); ++p) {
            if (j < k && junctions[j] == p) {
                const int digit = static_cast<int>(combo % 3);
                combo /= 3;
                const double step = digit == 0 ? 0.0 : (digit == 1 ? 1.0 : -1.0);
                const int c = coords[j];
                shift[c] += step * per.along(c);
                ++j;
            }
            pieces[p].offset += shift;
            for (BoundaryPoint& q : pieces[p].pts) {
                q.uv += shift;
            }
        }
    };
    auto closes = [&]() {
        if (!returns) {
            return true;
        }
        const Point2 a = pieces.back().pts.back().uv, b = pieces.front().pts.front().uv;
        if (closure_pole) {
            const int free = closure_pole->iso == Singularity::Iso::v_constant ? 0 : 1;
            return tol.same_parameter(a[1 - free], b[1 - free]);
        }
        return same_uv(a, b, tol);
    };
    // A polygon whose area is below this fraction of its (u, v) box diagonal squared has
    // collapsed (round-off gives it a tiny area of either sign).
    constexpr double kCollapsedAreaFraction = 1e-9;
    auto box_scale = [&]() {
        Eigen::AlignedBox2d b;
        for (const LoopPiece& pc : pieces) {
            for (const BoundaryPoint& q : pc.pts) {
                b.extend(q.uv);
            }
        }
        return b.isEmpty() ? 0.0 : b.diagonal().squaredNorm();
    };
    std::optional<std::size_t> best;
    int best_jumps = 0;
    double best_area = 0.0;
    for (std::size_t combo = 0; combo < combos; ++combo) {
        apply(combo);
        if (!closes()) {
            continue;
        }
        const double area = polygon_area(pieces) * expected_sign;
        if (!(area > kCollapsedAreaFraction * box_scale())) {
            continue;
        }
        int jumps = 0;
        for (std::size_t c = combo; c > 0; c /= 3) {
            jumps += c % 3 != 0 ? 1 : 0;
        }
        // The file's own jumps (combination 0) win when valid; otherwise the fewest jumps,
        // then the larger area.
        if (!best || jumps < best_jumps || (jumps == best_jumps && area > best_area)) {
            best = combo;
            best_jumps = jumps;
            best_area = area;
        }
    }
    apply(best.value_or(0));
}

}  // namespace brepscope::analysis::measures::detail
