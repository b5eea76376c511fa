// The B-spline rules: data as a file states it (degree, knots, weights) and curves and
// surfaces that degenerate inside their domain.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "brepscope/kernel/knot_vector.hpp"
#include "checker.hpp"

namespace brepscope::topology::detail {

// A B-spline is degenerate at t when its speed times its whole parameter span is within
// the linear tolerance: the curve would not move by a tolerance if it kept that speed over
// its entire domain. Same for surfaces with |Su × Sv| times the domain's area against
// tol.linear².
void Checker::nurbs() {
    std::map<CurveId, std::vector<EntityRef>> curve_users;
    for (const EdgeId e : m_.edges()) {
        if (!bad_edge_[e.index()] && m_.contains(m_.edge(e).curve)) {
            curve_users[m_.edge(e).curve].push_back(ref(e));
        }
    }
    for (auto& [c, users] : curve_users) {
        const auto* b = std::get_if<BSplineCurve>(&m_.curve(c));
        if (b == nullptr) {
            continue;
        }
        const auto data = check_bspline_curve_data(b->degree(), b->knots(), b->poles().size(),
                                                   b->weights(), ref(c));
        for (Diagnostic d : data) {
            d.related = users;
            out_.push_back(std::move(d));
        }
        if (!data.empty()) {
            continue;
        }
        const Interval r = b->range();
        const auto k = knots::distinct(b->knots(), tol_);
        double slowest = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i + 1 < k.values.size(); ++i) {
            const double a = k.values[i], z = k.values[i + 1];
            if (a < r.lo || z > r.hi) {
                continue;
            }
            for (const double t : {a, 0.5 * (a + z), z}) {
                slowest = std::min(slowest, b->derivatives(t).d1.norm());
            }
        }
        if (slowest * r.length() <= tol_.linear()) {
            emit(DiagnosticKind::degenerate_nurbs, ref(c), std::move(users), slowest * r.length(),
                 "B-spline curve has a zero derivative");
        }
    }
    std::map<SurfaceId, std::vector<EntityRef>> surface_users;
    for (const FaceId f : m_.faces()) {
        if (!bad_face_[f.index()]) {
            surface_users[m_.face(f).surface].push_back(ref(f));
        }
    }
    for (auto& [s, users] : surface_users) {
        const auto* b = std::get_if<BSplineSurface>(&m_.surface(s));
        if (b == nullptr) {
            continue;
        }
        const auto data = check_bspline_surface_data(
            b->u_degree(), b->v_degree(), b->u_knots(), b->v_knots(),
            static_cast<std::size_t>(b->u_count()), static_cast<std::size_t>(b->v_count()),
            b->weights(), ref(s));
        for (Diagnostic d : data) {
            d.related = users;
            out_.push_back(std::move(d));
        }
        if (!data.empty()) {
            continue;
        }
        // Interior points only: collapsed boundary rows (poles) are legitimate.
        const SurfaceDomain dom = b->domain();
        const auto ku = knots::distinct(b->u_knots(), tol_);
        const auto kv = knots::distinct(b->v_knots(), tol_);
        double smallest = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i + 1 < ku.values.size(); ++i) {
            for (std::size_t j = 0; j + 1 < kv.values.size(); ++j) {
                const double u = 0.5 * (ku.values[i] + ku.values[i + 1]);
                const double v = 0.5 * (kv.values[j] + kv.values[j + 1]);
                if (!dom.u.contains(u) || !dom.v.contains(v)) {
                    continue;
                }
                const SurfaceDerivatives d = b->derivatives(u, v);
                smallest = std::min(smallest, d.du.cross(d.dv).norm());
            }
        }
        const double scaled = smallest * dom.u.length() * dom.v.length();
        if (scaled <= tol_.linear() * tol_.linear()) {
            emit(DiagnosticKind::degenerate_nurbs, ref(s), std::move(users), scaled,
                 "B-spline surface is degenerate inside its domain (Su × Sv = 0)");
        }
    }
}

}  // namespace brepscope::topology::detail

namespace brepscope::topology {

namespace {

// Knot values whose magnitude over the shortest span exceeds 1 / (16 eps): neighbouring
// doubles there lie more than a 16th of that span apart. Beyond 1e50 (or spans below
// 1e-50) derivatives of a part of ordinary size square to under- or overflow.
constexpr double kMaxKnotToSpan = 1.0 / (16.0 * std::numeric_limits<double>::epsilon());
constexpr double kMaxKnotMagnitude = 1e50;
constexpr double kMinKnotSpan = 1e-50;

void knot_checks(std::vector<Diagnostic>& out, int degree, std::span<const double> knots,
                 std::size_t poles, EntityRef entity, const char* dir) {
    auto emit = [&](std::string msg) {
        Diagnostic d;
        d.kind = DiagnosticKind::invalid_nurbs;
        d.entity = entity;
        d.message = std::string(dir) + msg;
        out.push_back(std::move(d));
    };
    if (degree < 1 || degree > kMaxBSplineDegree) {
        emit("degree " + std::to_string(degree) + " out of range");
        return;
    }
    if (knots.size() != poles + static_cast<std::size_t>(degree) + 1) {
        emit("knot count " + std::to_string(knots.size()) + " != poles " + std::to_string(poles) +
             " + degree " + std::to_string(degree) + " + 1");
    }
    for (std::size_t i = 1; i < knots.size(); ++i) {
        if (knots[i] < knots[i - 1]) {
            emit("knots decrease at index " + std::to_string(i));
            break;
        }
    }
    if (poles < static_cast<std::size_t>(degree) + 1) {
        emit("too few poles (" + std::to_string(poles) + ") for degree " + std::to_string(degree));
    }
    // Parameters must be told apart within the shortest span, and derivatives (lengths over
    // the parameter's scale) squared and multiplied without leaving the range of doubles.
    double shortest = std::numeric_limits<double>::infinity(), largest = 0.0;
    for (std::size_t i = 0; i < knots.size(); ++i) {
        largest = std::max(largest, std::abs(knots[i]));
        if (i > 0 && knots[i] > knots[i - 1]) {
            shortest = std::min(shortest, knots[i] - knots[i - 1]);
        }
    }
    if (!std::isfinite(largest) || largest > kMaxKnotMagnitude ||
        (std::isfinite(shortest) &&
         (shortest < kMinKnotSpan || largest > kMaxKnotToSpan * shortest))) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "knots up to %.3g with a shortest span of %.3g: parameters of that scale "
                      "cannot be resolved in doubles",
                      largest, shortest);
        emit(buf);
    }
}

void weight_checks(std::vector<Diagnostic>& out, std::span<const double> weights, std::size_t poles,
                   EntityRef entity) {
    if (weights.empty()) {
        return;
    }
    auto emit = [&](std::string msg) {
        Diagnostic d;
        d.kind = DiagnosticKind::invalid_nurbs;
        d.entity = entity;
        d.message = std::move(msg);
        out.push_back(std::move(d));
    };
    if (weights.size() != poles) {
        emit("weight count " + std::to_string(weights.size()) + " != pole count " +
             std::to_string(poles));
    }
    for (std::size_t i = 0; i < weights.size(); ++i) {
        if (!(weights[i] > 0.0)) {
            emit("non-positive weight at index " + std::to_string(i));
            return;
        }
    }
    // Weighted poles must not overflow, nor the lightest weight vanish beside the heaviest:
    // the same bounds as for knots.
    const auto [lo, hi] = std::minmax_element(weights.begin(), weights.end());
    if (!(*hi <= kMaxKnotMagnitude) || !(*hi <= kMaxKnotToSpan * *lo)) {
        char buf[128];
        std::snprintf(buf, sizeof buf,
                      "weights from %.3g to %.3g: weighted poles cannot be resolved in doubles",
                      *lo, *hi);
        emit(buf);
    }
}

}  // namespace

std::vector<Diagnostic> check_bspline_curve_data(int degree, std::span<const double> knots,
                                                 std::size_t pole_count,
                                                 std::span<const double> weights,
                                                 EntityRef entity) {
    std::vector<Diagnostic> out;
    knot_checks(out, degree, knots, pole_count, entity, "");
    weight_checks(out, weights, pole_count, entity);
    return out;
}

std::vector<Diagnostic> check_bspline_surface_data(
    int u_degree, int v_degree, std::span<const double> u_knots, std::span<const double> v_knots,
    std::size_t u_count, std::size_t v_count, std::span<const double> weights, EntityRef entity) {
    std::vector<Diagnostic> out;
    knot_checks(out, u_degree, u_knots, u_count, entity, "u: ");
    knot_checks(out, v_degree, v_knots, v_count, entity, "v: ");
    weight_checks(out, weights, u_count * v_count, entity);
    return out;
}

}  // namespace brepscope::topology
