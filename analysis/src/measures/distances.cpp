#include "brepscope/analysis/measures/distances.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::analysis::measures {

using namespace topology;

namespace {

// Alternating projections between the two curves stop when a step moves both points by
// less than tol.linear, or after this many steps (their convergence is linear, fast unless
// the curves are nearly parallel, where any pair is nearly as close).
constexpr int kMaxAlternations = 200;
// Edge pairs refined on the exact curves: those whose polylines come within the best
// polyline distance plus both polylines' sag; at most this many (closest first).
constexpr std::size_t kMaxRefinedPairs = 16;
// Leaf size of the segment hierarchy.
constexpr std::size_t kLeafSegments = 4;

// One sampled boundary element: an edge's polyline, or a single point (vertex).
struct Element {
    EdgeId edge;                         // invalid: a point
    const EdgePolyline* line = nullptr;  // an edge's polyline, else `own`
    EdgePolyline own;                    // a vertex's one point
    const EdgePolyline& polyline() const { return line ? *line : own; }
    const std::vector<Point3>& pts() const { return polyline().points; }
    const std::vector<double>& params() const { return polyline().params; }
    double sag() const { return polyline().sag; }
};

Element vertex_element(const Point3& p) {
    Element el;
    el.own.points.push_back(p);
    el.own.params.push_back(0.0);
    return el;
}

struct Segment {
    std::uint32_t element;
    std::uint32_t index;  // first point
    Eigen::AlignedBox3d box;
};

EdgePolyline sample(const Model& m, EdgeId e) {
    EdgePolyline el;
    const Edge& ed = m.edge(e);
    const Curve& c = m.curve(ed.curve);
    const int n = std::holds_alternative<Line>(c) ? 1 : kDistanceSegmentsPerCurvedEdge;
    for (int i = 0; i <= n; ++i) {
        const double t = ed.range.lo + ed.range.length() * i / n;
        el.params.push_back(t);
        el.points.push_back(point(c, t));
    }
    for (int i = 0; i < n; ++i) {
        const double tm = 0.5 * (el.params[static_cast<std::size_t>(i)] +
                                 el.params[static_cast<std::size_t>(i + 1)]);
        const Point3 mid = 0.5 * (el.points[static_cast<std::size_t>(i)] +
                                  el.points[static_cast<std::size_t>(i + 1)]);
        // Twice the midpoint sag bounds the sag of a smooth short arc.
        el.sag = std::max(el.sag, 2.0 * (point(c, tm) - mid).norm());
    }
    return el;
}

Element edge_element(EdgeId e, const EdgePolylines& polylines) {
    Element el;
    el.edge = e;
    el.line = &polylines(e);
    return el;
}

std::vector<Element> loop_elements(const Model& m, LoopId l, const EdgePolylines& polylines) {
    std::vector<Element> out;
    const Loop& lp = m.loop(l);
    if (!lp.first.valid()) {
        if (m.contains(lp.vertex)) {
            out.push_back(vertex_element(m.vertex(lp.vertex).point));
        }
        return out;
    }
    std::vector<EdgeId> seen;
    for (const HalfEdgeId h : loop_half_edges(m, l)) {
        const EdgeId e = m.half_edge(h).edge;
        if (is_seam(m, e) || std::find(seen.begin(), seen.end(), e) != seen.end()) {
            continue;
        }
        seen.push_back(e);
        if (is_degenerate(m, e) || !m.contains(m.edge(e).curve)) {
            out.push_back(vertex_element(m.vertex(m.start_vertex(h)).point));
            continue;
        }
        out.push_back(edge_element(e, polylines));
    }
    return out;
}

std::vector<Segment> segments(const std::vector<Element>& els) {
    std::vector<Segment> out;
    for (std::size_t e = 0; e < els.size(); ++e) {
        const auto& pts = els[e].pts();
        if (pts.size() == 1) {
            Segment s{static_cast<std::uint32_t>(e), 0, {}};
            s.box.extend(pts[0]);
            out.push_back(s);
            continue;
        }
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
            Segment s{static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(i), {}};
            s.box.extend(pts[i]);
            s.box.extend(pts[i + 1]);
            out.push_back(s);
        }
    }
    return out;
}

// Closest points of segments p0p1 and q0q1 (clamped parameters).
double segment_distance(const Point3& p0, const Point3& p1, const Point3& q0, const Point3& q1,
                        double* s_out, double* t_out) {
    const Vector3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0.0, t = 0.0;
    if (!(a > 0.0) && !(e > 0.0)) {
        s = t = 0.0;
    } else if (!(a > 0.0)) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (!(e > 0.0)) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2);
            const double denom = a * e - b * b;
            s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1.0) {
                t = 1.0;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    *s_out = s;
    *t_out = t;
    return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

// A bounding-volume hierarchy over segments (median split on the longest axis).
struct Bvh {
    struct Node {
        Eigen::AlignedBox3d box;
        std::uint32_t first = 0, count = 0;  // leaf range in `order`
        std::uint32_t left = 0, right = 0;   // children (count == 0)
    };
    std::vector<Node> nodes;
    std::vector<std::uint32_t> order;

    explicit Bvh(const std::vector<Segment>& s) {
        order.resize(s.size());
        std::iota(order.begin(), order.end(), 0U);
        std::vector<Vector3> centres;  // of the segments' boxes
        centres.reserve(s.size());
        for (const Segment& g : s) {
            centres.push_back(g.box.center());
        }
        if (!s.empty()) {
            nodes.reserve(2 * (s.size() / kLeafSegments) + 1);
            build(s, centres, 0, static_cast<std::uint32_t>(s.size()));
        }
    }
    std::uint32_t build(const std::vector<Segment>& segs, const std::vector<Vector3>& centres,
                        std::uint32_t first, std::uint32_t count) {
        const auto id = static_cast<std::uint32_t>(nodes.size());
        nodes.emplace_back();
        Eigen::AlignedBox3d box;
        for (std::uint32_t i = first; i < first + count; ++i) {
            box.extend(segs[order[i]].box);
        }
        nodes[id].box = box;
        if (count <= kLeafSegments) {
            nodes[id].first = first;
            nodes[id].count = count;
            return id;
        }
        int axis = 0;
        box.diagonal().maxCoeff(&axis);
        const std::uint32_t mid = first + count / 2;
        std::nth_element(order.begin() + first, order.begin() + mid, order.begin() + first + count,
                         [&](std::uint32_t a, std::uint32_t b) {
                             const double ca = centres[a][axis];
                             const double cb = centres[b][axis];
                             return ca < cb || (!(cb < ca) && a < b);
                         });
        const std::uint32_t l = build(segs, centres, first, mid - first);
        const std::uint32_t r = build(segs, centres, mid, first + count - mid);
        nodes[id].left = l;
        nodes[id].right = r;
        return id;
    }
};

double box_distance(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
    const Vector3 gap = (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0);
    return gap.norm();
}

struct Candidate {
    double distance;
    std::uint32_t ea, eb;
    double sa, sb;  // parameters along the curves (from the polyline)
};

void refine(const Model& m, const Element& a, const Element& b, Candidate c, const Tolerance& tol,
            ClosestPair* best) {
    ClosestPair cp;
    cp.edge_a = a.edge;
    cp.edge_b = b.edge;
    cp.t_a = c.sa;
    cp.t_b = c.sb;
    auto at = [&](const Element& el, double t) {
        return el.edge.valid() ? point(m.curve(m.edge(el.edge).curve), t) : el.pts()[0];
    };
    cp.a = at(a, cp.t_a);
    cp.b = at(b, cp.t_b);
    for (int it = 0; it < kMaxAlternations; ++it) {
        Point3 nb = cp.b, na = cp.a;
        double tb = cp.t_b, ta = cp.t_a;
        if (b.edge.valid()) {
            const CurveProjection pr =
                project(m.curve(m.edge(b.edge).curve), cp.a, tol, m.edge(b.edge).range);
            nb = pr.point;
            tb = pr.parameter;
        }
        if (a.edge.valid()) {
            const CurveProjection pr =
                project(m.curve(m.edge(a.edge).curve), nb, tol, m.edge(a.edge).range);
            na = pr.point;
            ta = pr.parameter;
        }
        const bool done = tol.same_point(na, cp.a) && tol.same_point(nb, cp.b);
        cp.a = na;
        cp.b = nb;
        cp.t_a = ta;
        cp.t_b = tb;
        if (done || (!a.edge.valid() && !b.edge.valid())) {
            break;
        }
    }
    cp.distance = (cp.a - cp.b).norm();
    if (best->distance < 0.0 || cp.distance < best->distance) {
        *best = cp;
    }
}

}  // namespace

struct EdgePolylines::SegmentIndex {
    std::vector<Element> elements;
    std::vector<Segment> segs;
    Bvh tree;
    // By segment: its place in a depth-first walk of the tree that takes the right child
    // first, the order a search from one segment would meet them in (ties are kept by it).
    std::vector<std::uint32_t> rank;
    explicit SegmentIndex(std::vector<Element> els)
        : elements(std::move(els)), segs(segments(elements)), tree(segs), rank(segs.size()) {
        std::uint32_t next = 0;
        std::vector<std::uint32_t> stack;
        if (!tree.nodes.empty()) {
            stack.push_back(0U);
        }
        while (!stack.empty()) {
            const Bvh::Node& nd = tree.nodes[stack.back()];
            stack.pop_back();
            if (nd.count == 0) {
                stack.push_back(nd.left);
                stack.push_back(nd.right);
                continue;
            }
            for (std::uint32_t i = nd.first; i < nd.first + nd.count; ++i) {
                rank[tree.order[i]] = next++;
            }
        }
    }
};

namespace {

std::optional<ClosestPair> closest(const Model& m, const EdgePolylines::SegmentIndex& a,
                                   const EdgePolylines::SegmentIndex& b, const Tolerance& tol) {
    const std::vector<Element>& ea = a.elements;
    const std::vector<Element>& eb = b.elements;
    if (ea.empty() || eb.empty()) {
        return std::nullopt;
    }
    const std::vector<Segment>& sa = a.segs;
    const std::vector<Segment>& sb = b.segs;
    // Best polyline distance per element pair, and the pair of segments it is from.
    struct Best {
        Candidate c{-1.0, 0, 0, 0, 0};
        std::uint32_t first = 0, second = 0;  // sa index, b.rank
    };
    std::vector<Best> per_pair(ea.size() * eb.size());
    double best = std::numeric_limits<double>::infinity();
    double max_sag = 0.0;
    for (const Element& e : ea) {
        max_sag = std::max(max_sag, e.sag());
    }
    for (const Element& e : eb) {
        max_sag = std::max(max_sag, e.sag());
    }
    // Candidates are every element pair's best within 2 sags of the best; with one pair
    // there is only its best, and nothing farther than the best so far can be it.
    const double slack = ea.size() == 1 && eb.size() == 1 ? 0.0 : 2.0 * max_sag;
    const auto ends = [](const Element& el, std::uint32_t index) {
        const std::vector<Point3>& pts = el.pts();
        return std::pair<const Point3&, const Point3&>(
            pts[index], pts.size() > 1 ? pts[index + 1] : pts[index]);
    };
    // Both hierarchies walked together, the nearer pair of nodes first, a pair of nodes
    // farther apart than the best so far (and the slack) pruned. Every pair of segments
    // within the final best and the slack is reached, so each element pair's best is found;
    // among equally near pairs of segments the one kept is the first in segment order of
    // `a` and then in b's depth-first order (SegmentIndex::rank), whatever the walk's order.
    using NodePair = std::pair<std::uint32_t, std::uint32_t>;
    std::vector<NodePair> stack{{0U, 0U}};
    while (!stack.empty()) {
        const auto [ia, ib] = stack.back();
        stack.pop_back();
        const Bvh::Node& na = a.tree.nodes[ia];
        const Bvh::Node& nb = b.tree.nodes[ib];
        if (box_distance(na.box, nb.box) > best + slack) {
            continue;
        }
        if (na.count > 0 && nb.count > 0) {
            for (std::uint32_t i = na.first; i < na.first + na.count; ++i) {
                const std::uint32_t k = a.tree.order[i];
                const Segment& s = sa[k];
                const Element& el_a = ea[s.element];
                const auto [p0, p1] = ends(el_a, s.index);
                for (std::uint32_t j = nb.first; j < nb.first + nb.count; ++j) {
                    const std::uint32_t l = b.tree.order[j];
                    const Segment& t = sb[l];
                    if (box_distance(s.box, t.box) > best + slack) {
                        continue;
                    }
                    const Element& el_b = eb[t.element];
                    const auto [q0, q1] = ends(el_b, t.index);
                    double u = 0.0, w = 0.0;
                    const double d = segment_distance(p0, p1, q0, q1, &u, &w);
                    best = std::min(best, d);
                    Best& c = per_pair[s.element * eb.size() + t.element];
                    const std::uint32_t rank = b.rank[l];
                    if (c.c.distance < 0.0 || d < c.c.distance ||
                        (!(c.c.distance < d) &&
                         std::pair{k, rank} < std::pair{c.first, c.second})) {
                        auto param = [](const Element& el, std::uint32_t idx, double f) {
                            const std::vector<double>& ps = el.params();
                            if (ps.size() == 1) {
                                return ps[0];
                            }
                            return ps[idx] + f * (ps[idx + 1] - ps[idx]);
                        };
                        c.c = {d, s.element, t.element, param(el_a, s.index, u),
                               param(el_b, t.index, w)};
                        c.first = k;
                        c.second = rank;
                    }
                }
            }
            continue;
        }
        // Split the larger node (a leaf is not split), the farther child pair pushed first.
        const bool split_a = nb.count > 0 || (na.count == 0 && na.box.diagonal().squaredNorm() >=
                                                                   nb.box.diagonal().squaredNorm());
        NodePair near_pair, far_pair;
        if (split_a) {
            const double dl = box_distance(a.tree.nodes[na.left].box, nb.box);
            const double dr = box_distance(a.tree.nodes[na.right].box, nb.box);
            near_pair = {dl <= dr ? na.left : na.right, ib};
            far_pair = {dl <= dr ? na.right : na.left, ib};
        } else {
            const double dl = box_distance(na.box, b.tree.nodes[nb.left].box);
            const double dr = box_distance(na.box, b.tree.nodes[nb.right].box);
            near_pair = {ia, dl <= dr ? nb.left : nb.right};
            far_pair = {ia, dl <= dr ? nb.right : nb.left};
        }
        stack.push_back(far_pair);
        stack.push_back(near_pair);
    }
    std::vector<Candidate> cands;
    for (const Best& pb : per_pair) {
        const Candidate& c = pb.c;
        if (c.distance >= 0.0 && c.distance <= best + 2.0 * max_sag) {
            cands.push_back(c);
        }
    }
    std::sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) {
        return x.distance < y.distance ||
               (!(y.distance < x.distance) && std::tie(x.ea, x.eb) < std::tie(y.ea, y.eb));
    });
    if (cands.size() > kMaxRefinedPairs) {
        cands.resize(kMaxRefinedPairs);
    }
    ClosestPair out;
    out.distance = -1.0;
    for (const Candidate& c : cands) {
        refine(m, ea[c.ea], eb[c.eb], c, tol, &out);
    }
    if (out.distance < 0.0) {
        return std::nullopt;
    }
    return out;
}

}  // namespace

EdgePolylines::EdgePolylines(const Model& model) : model_(&model) {}

EdgePolylines::~EdgePolylines() = default;

const EdgePolylines::SegmentIndex& EdgePolylines::edge_index(EdgeId e) const {
    std::unique_ptr<SegmentIndex>& at = edge_indices_[e];
    if (!at) {
        at = std::make_unique<SegmentIndex>(std::vector<Element>{edge_element(e, *this)});
    }
    return *at;
}

const EdgePolylines::SegmentIndex& EdgePolylines::loop_index(LoopId l) const {
    std::unique_ptr<SegmentIndex>& at = loop_indices_[l];
    if (!at) {
        at = std::make_unique<SegmentIndex>(loop_elements(*model_, l, *this));
    }
    return *at;
}

const EdgePolyline& EdgePolylines::operator()(EdgeId e) const {
    auto it = cache_.find(e);
    if (it == cache_.end()) {
        it = cache_.emplace(e, sample(*model_, e)).first;
    }
    return it->second;
}

std::optional<ClosestPair> edge_distance(const Model& m, EdgeId a, EdgeId b, const Tolerance& tol) {
    return edge_distance(m, a, b, tol, EdgePolylines(m));
}

std::optional<ClosestPair> edge_distance(const Model& m, EdgeId a, EdgeId b, const Tolerance& tol,
                                         const EdgePolylines& polylines) {
    if (!m.contains(a) || !m.contains(b) || !m.contains(m.edge(a).curve) ||
        !m.contains(m.edge(b).curve) || m.edge(a).degenerate || m.edge(b).degenerate) {
        return std::nullopt;
    }
    return closest(m, polylines.edge_index(a), polylines.edge_index(b), tol);
}

std::optional<ClosestPair> loop_distance(const Model& m, LoopId a, LoopId b, const Tolerance& tol) {
    return loop_distance(m, a, b, tol, EdgePolylines(m));
}

std::optional<ClosestPair> loop_distance(const Model& m, LoopId a, LoopId b, const Tolerance& tol,
                                         const EdgePolylines& polylines) {
    if (!m.contains(a) || !m.contains(b)) {
        return std::nullopt;
    }
    return closest(m, polylines.loop_index(a), polylines.loop_index(b), tol);
}

}  // namespace brepscope::analysis::measures
