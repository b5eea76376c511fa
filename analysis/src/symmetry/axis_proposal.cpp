#include "axis_proposal.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "brepscope/kernel/surface.hpp"

#include "axis_frame.hpp"
#include "rotation_match.hpp"

namespace brepscope::analysis {

namespace {

struct Vote {
    Axis axis;  // canonical, world
    double area = 0.0;
};

struct Cluster {
    Axis axis;  // the first (largest) vote's line
    double area = 0.0;
    std::size_t faces = 0;
    std::size_t ties = 0;  // others in its run of tied supports
};

std::optional<Point3> sphere_centre(const Surface& s) {
    if (const auto* sp = std::get_if<SphericalSurface>(&s))
        return sp->center();
    if (const auto* off = std::get_if<OffsetSurface>(&s))
        return sphere_centre(basis(*off));
    return std::nullopt;
}

// The axis of the circle through three points, when they are not collinear.
std::optional<Axis> circle_axis(const Point3& a, const Point3& b, const Point3& c,
                                const Tolerance& tol) {
    const Vector3 ab = b - a, ac = c - a;
    const Vector3 n = ab.cross(ac);
    const double nn = n.squaredNorm();
    if (!(std::sqrt(nn) > tol.linear() * std::max(ab.norm(), ac.norm())))
        return std::nullopt;
    const Point3 centre =
        a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2.0 * nn);
    return Axis{centre, n.normalized()};
}

// A B-spline surface written for a surface of revolution (a cylinder or a torus as NURBS
// pieces) votes like the analytic one: the circle through three points of an iso-line in
// the middle of its domain, in either direction, is a candidate, kept when the surface
// revolves about it (is_axisymmetric, the classes' own test).
std::optional<Axis> bspline_revolution_axis(const BSplineSurface& b, const Tolerance& tol) {
    const SurfaceDomain d = b.domain();
    const Surface s = b;
    for (const int dir : {0, 1}) {
        const Interval along = dir == 0 ? d.u : d.v;
        const double across = dir == 0 ? d.v.lo + 0.5 * d.v.length() : d.u.lo + 0.5 * d.u.length();
        Point3 p[3];
        for (int k = 0; k < 3; ++k) {
            const double t = along.lo + along.length() * (0.1 + 0.4 * k);
            p[k] = dir == 0 ? point(s, t, across) : point(s, across, t);
        }
        const std::optional<Axis> axis = circle_axis(p[0], p[1], p[2], tol);
        if (axis && is_axisymmetric(s, *axis, tol))
            return axis;
    }
    return std::nullopt;
}

// a before b, coordinate after coordinate, where they differ by more than `within`
// (coordinates that agree to it, as copies of one feature's do after rounding, tie).
bool lexicographic_less(const Vector3& a, const Vector3& b, double within) {
    for (int k = 0; k < 3; ++k) {
        if (std::abs(a[k] - b[k]) > within)
            return a[k] < b[k];
    }
    return false;
}

// Support areas that agree to this fraction tie: the copies of a pattern's feature have
// one area to the quadrature's accuracy (about 1e-10 of each face), so rounding must not
// order them; they go by direction, then origin.
constexpr double kTiedSupport = 1e-9;

}  // namespace

std::vector<AxisCandidate> propose_axes(std::span<const AxisVoter> voters, const Tolerance& tol) {
    std::vector<Vote> votes;
    std::vector<std::pair<Point3, double>> spheres;
    double total = 0.0;
    for (const AxisVoter& v : voters) {
        total += v.area;
        const Surface& s = v.model->face_surface(v.face);
        if (const auto c = sphere_centre(s)) {
            spheres.emplace_back(v.placement * *c, v.area);
            continue;
        }
        std::optional<Axis> a = rotation_axis(s);
        if (const auto* b = std::get_if<BSplineSurface>(&s); !a && b)
            a = bspline_revolution_axis(*b, tol);
        if (a)
            votes.push_back({canonical_axis(a->transformed(v.placement)), v.area});
    }
    // Directions first: few distinct ones in practice (parallel holes, radial struts).
    std::vector<std::vector<std::size_t>> by_direction;
    std::vector<Vector3> directions;
    for (std::size_t i = 0; i < votes.size(); ++i) {
        std::size_t k = 0;
        while (k < directions.size() && !tol.parallel(directions[k], votes[i].axis.direction))
            ++k;
        if (k == directions.size()) {
            directions.push_back(votes[i].axis.direction);
            by_direction.emplace_back();
        }
        by_direction[k].push_back(i);
    }
    // Then lines within a direction: the canonical origins lie in the plane through the
    // world origin normal to the direction; sort them along one in-plane coordinate and
    // only compare those within the linear tolerance of each other.
    std::vector<Cluster> clusters;
    for (std::size_t k = 0; k < directions.size(); ++k) {
        const AxisFrame plane = AxisFrame::about({Point3::Zero(), directions[k]});
        std::vector<std::pair<double, std::size_t>> order;
        for (const std::size_t i : by_direction[k])
            order.emplace_back(votes[i].axis.origin.dot(plane.x), i);
        std::stable_sort(order.begin(), order.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<bool> used(order.size(), false);
        for (std::size_t a = 0; a < order.size(); ++a) {
            if (used[a])
                continue;
            const Vote& first = votes[order[a].second];
            Cluster c{first.axis, 0.0, 0};
            for (std::size_t b = a;
                 b < order.size() && order[b].first - order[a].first <= tol.linear(); ++b) {
                const Vote& v = votes[order[b].second];
                if (!used[b] && tol.same_point(v.axis.origin, first.axis.origin)) {
                    used[b] = true;
                    c.area += v.area;
                    ++c.faces;
                }
            }
            clusters.push_back(c);
        }
    }
    for (Cluster& c : clusters) {
        for (const auto& [centre, area] : spheres) {
            if (tol.is_zero(c.axis.distance(centre))) {
                c.area += area;
                ++c.faces;
            }
        }
    }
    std::stable_sort(clusters.begin(), clusters.end(),
                     [](const Cluster& a, const Cluster& b) { return a.area > b.area; });
    for (std::size_t i = 0; i < clusters.size();) {
        std::size_t j = i + 1;
        while (j < clusters.size() &&
               clusters[j].area >= clusters[i].area - kTiedSupport * std::abs(clusters[i].area))
            ++j;
        std::stable_sort(clusters.begin() + static_cast<std::ptrdiff_t>(i),
                         clusters.begin() + static_cast<std::ptrdiff_t>(j),
                         [&](const Cluster& a, const Cluster& b) {
                             if (!tol.parallel(a.axis.direction, b.axis.direction))
                                 return lexicographic_less(a.axis.direction, b.axis.direction,
                                                           tol.angular());
                             return lexicographic_less(a.axis.origin, b.axis.origin, tol.linear());
                         });
        for (std::size_t k = i; k < j; ++k)
            clusters[k].ties = j - i - 1;
        i = j;
    }
    std::vector<AxisCandidate> out;
    for (std::size_t i = 0; i < clusters.size() && i < kMaxAxisCandidates; ++i) {
        out.push_back({clusters[i].axis, clusters[i].area,
                       total > 0.0 ? clusters[i].area / total : 0.0, clusters[i].faces,
                       clusters[i].ties});
    }
    return out;
}

}  // namespace brepscope::analysis
