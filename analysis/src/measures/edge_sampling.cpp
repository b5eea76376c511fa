#include "brepscope/analysis/measures/face_domain.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "brepscope/kernel/topology/queries.hpp"
#include "internal.hpp"

namespace brepscope::analysis::measures {

using namespace topology;

namespace {

// Samples per edge checked when deciding whether a p-curve agrees with its 3D edge.
constexpr int kPCurveCheckSamples = 5;
// Curves other than lines and circles are bisected adaptively from this many segments (per
// knot span of a B-spline): a smooth curve's deviation is then well estimated at midpoints.
constexpr int kInitialCurveSegments = 4;
// Segments of an arc at least: a shallow arc drawn as one chord would lie on a line edge
// between the same two vertices (a face cut off by a chord), leaving the face no (u, v) area.
constexpr int kMinArcSegments = 2;
// Bisection depth limit: 2^20 segments per initial segment is far beyond any useful density.
constexpr int kMaxBisectionDepth = 20;
// Samples per edge for the model-size box.
constexpr int kSizeSamplesPerEdge = 16;

double turn_angle(const Vector3& a, const Vector3& b) {
    return angle_between(a, b);
}

void bisect(const Curve& c, double a, double b, const Point3& pa, const Point3& pb, double dev,
            double angle, int depth, std::vector<double>& out) {
    const double m = 0.5 * (a + b);
    const Point3 pm = point(c, m);
    const Point3 mid_chord = 0.5 * (pa + pb);
    const CurveDerivatives da = derivatives(c, a), db = derivatives(c, b);
    const bool too_far = (pm - mid_chord).norm() > dev;
    const bool too_turned = turn_angle(da.d1, db.d1) > angle;
    if (depth < kMaxBisectionDepth && (too_far || too_turned)) {
        bisect(c, a, m, pa, pm, dev, angle, depth + 1, out);
        bisect(c, m, b, pm, pb, dev, angle, depth + 1, out);
        return;
    }
    out.push_back(b);
}

std::vector<double> curve_params(const Curve& c, const Interval& r, double dev, double angle) {
    std::vector<double> out{r.lo};
    if (std::holds_alternative<Line>(c)) {
        out.push_back(r.hi);
        return out;
    }
    if (const auto* ci = std::get_if<Circle>(&c)) {
        const double rad = ci->radius();
        const double sag_step = dev < rad ? 2.0 * std::acos(1.0 - dev / rad) : std::numbers::pi;
        const double step = std::min({sag_step, angle, std::numbers::pi / 2});
        const int n = std::max(kMinArcSegments, static_cast<int>(std::ceil(r.length() / step)));
        for (int i = 1; i <= n; ++i) {
            out.push_back(i == n ? r.hi : r.lo + r.length() * i / n);
        }
        return out;
    }
    std::vector<double> breaks{r.lo};
    if (const auto* bs = std::get_if<BSplineCurve>(&c)) {
        for (const double k : bs->knots()) {
            if (k > breaks.back() && k < r.hi) {
                breaks.push_back(k);
            }
        }
    }
    breaks.push_back(r.hi);
    for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
        for (int i = 0; i < kInitialCurveSegments; ++i) {
            const double a = breaks[s] + (breaks[s + 1] - breaks[s]) * i / kInitialCurveSegments;
            const double b =
                i + 1 == kInitialCurveSegments
                    ? breaks[s + 1]
                    : breaks[s] + (breaks[s + 1] - breaks[s]) * (i + 1) / kInitialCurveSegments;
            bisect(c, a, b, point(c, a), point(c, b), dev, angle, 0, out);
        }
    }
    return out;
}

}  // namespace

double model_size(const Model& m) {
    Eigen::AlignedBox3d box;
    for (const VertexId v : m.vertices()) {
        box.extend(m.vertex(v).point);
    }
    for (const EdgeId e : m.edges()) {
        const Edge& ed = m.edge(e);
        if (ed.degenerate || !m.contains(ed.curve) || !ed.range.is_bounded()) {
            continue;
        }
        const Curve& c = m.curve(ed.curve);
        for (int i = 0; i <= kSizeSamplesPerEdge; ++i) {
            box.extend(point(c, ed.range.lo + ed.range.length() * i / kSizeSamplesPerEdge));
        }
    }
    return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

ModelSampling sample_edges(const Model& m, const Tolerance& tol, const TessellationOptions& opt,
                           std::optional<std::span<const EdgeId>> which) {
    ModelSampling out;
    out.chordal_deviation = opt.chordal_deviation;
    if (!(out.chordal_deviation > 0.0)) {
        out.chordal_deviation = kDefaultRelativeChordalDeviation * model_size(m);
    }
    if (!(out.chordal_deviation > 0.0)) {
        out.chordal_deviation = std::max(tol.linear(), kDefaultRelativeChordalDeviation);
    }
    out.angle_tolerance = opt.angle_tolerance;
    out.refinement_passes = opt.max_refinement_passes;
    out.pole_run_ends_only = opt.pole_run_ends_only;
    out.vertex_nodes.assign(m.vertex_capacity(), kNoNode);
    out.edges.resize(m.edge_capacity());
    for (const VertexId v : m.vertices()) {
        out.vertex_nodes[v.index()] = static_cast<NodeId>(out.nodes.size());
        out.nodes.push_back(m.vertex(v).point);
    }
    std::vector<EdgeId> all;
    if (!which) {
        for (const EdgeId e : m.edges()) {
            all.push_back(e);
        }
    } else {
        all.assign(which->begin(), which->end());
        std::sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());
    }
    const int sub = std::max(1, opt.edge_subdivision);
    for (const EdgeId e : all) {
        if (!m.contains(e)) {
            continue;
        }
        const Edge& ed = m.edge(e);
        EdgeSamples& es = out.edges[e.index()];
        const VertexId at_lo = ed.same_sense ? ed.start : ed.end;
        const VertexId at_hi = ed.same_sense ? ed.end : ed.start;
        std::vector<double> base;
        const bool degenerate = ed.degenerate || !m.contains(ed.curve);
        if (degenerate) {
            for (int i = 0; i <= kDegenerateEdgeSegments; ++i) {
                base.push_back(ed.range.lo + ed.range.length() * i / kDegenerateEdgeSegments);
            }
        } else {
            base = curve_params(m.curve(ed.curve), ed.range, out.chordal_deviation,
                                out.angle_tolerance);
        }
        es.params.push_back(base.front());
        for (std::size_t i = 0; i + 1 < base.size(); ++i) {
            for (int k = 1; k <= sub; ++k) {
                es.params.push_back(k == sub ? base[i + 1]
                                             : base[i] + (base[i + 1] - base[i]) * k / sub);
            }
        }
        const std::size_t n = es.params.size();
        es.nodes.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            if (i == 0 && m.contains(at_lo)) {
                es.nodes[i] = out.vertex_nodes[at_lo.index()];
            } else if (i + 1 == n && m.contains(at_hi)) {
                es.nodes[i] = out.vertex_nodes[at_hi.index()];
            } else if (degenerate && m.contains(at_lo)) {
                es.nodes[i] = out.vertex_nodes[at_lo.index()];
            } else {
                es.nodes[i] = static_cast<NodeId>(out.nodes.size());
                out.nodes.push_back(degenerate ? Point3::Zero()
                                               : point(m.curve(ed.curve), es.params[i]));
            }
        }
    }
    std::vector<FaceId> faces;
    for (const EdgeId e : all) {
        if (m.contains(e)) {
            const std::vector<FaceId> ef = edge_faces(m, e);
            faces.insert(faces.end(), ef.begin(), ef.end());
        }
    }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    for (const FaceId f : faces) {
        if (!m.contains(m.face(f).surface)) {
            continue;
        }
        for (const Singularity& sg : singularities(m.face_surface(f), tol)) {
            out.pole_nodes.push_back({f, sg.point, static_cast<NodeId>(out.nodes.size())});
            out.nodes.push_back(sg.point);
        }
    }
    return out;
}

}  // namespace brepscope::analysis::measures
