// Sweep detection, procedures 1 and 2: vertex types and surface schemes, the (i, j) sides of
// structured faces, and the chains of faces linked through opposite sides.

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/geometry_match.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "sweep_internal.hpp"

namespace brepscope::analysis::sweep {

using namespace topology;

namespace {

// Vertex types are sums of quarter turns: a loop that closes turns by 4 (outer) or −4
// (inner) quarter turns (procedure 1's submappable test).
constexpr int kOuterTurns = 4;
constexpr int kInnerTurns = -4;
constexpr int kSides = 4;
constexpr std::size_t kRectangleCorners = 4;

bool skipped_edge(const Model& m, EdgeId e) {
    return is_seam(m, e) || is_degenerate(m, e) || !m.contains(m.edge(e).curve);
}

// Unit direction of travel of a half-edge at the middle of its range.
Vector3 mid_travel(const Model& m, HalfEdgeId h) {
    const double t0 = m.start_parameter(h), t1 = m.end_parameter(h);
    const Curve& c = m.curve(m.edge(m.half_edge(h).edge).curve);
    const Vector3 d = derivatives(c, 0.5 * (t0 + t1)).d1;
    const Vector3 v = t1 >= t0 ? d : Vector3(-d);
    const double n = v.norm();
    return n > 0.0 ? Vector3(v / n) : Vector3::Zero();
}

// The pieces of a loop between its skipped half-edges, joined end to start into closed
// loops. Returns false when some piece cannot be closed.
bool split_at_seams(const Model& m, const std::vector<HalfEdgeId>& hs,
                    std::vector<std::vector<HalfEdgeId>>& out) {
    const std::size_t n = hs.size();
    std::size_t first_skipped = n;
    for (std::size_t i = 0; i < n; ++i) {
        if (skipped_edge(m, m.half_edge(hs[i]).edge)) {
            first_skipped = i;
            break;
        }
    }
    std::vector<std::vector<HalfEdgeId>> runs;
    std::vector<HalfEdgeId> run;
    for (std::size_t k = 1; k <= n; ++k) {
        const HalfEdgeId h = hs[(first_skipped + k) % n];
        if (skipped_edge(m, m.half_edge(h).edge)) {
            if (!run.empty()) {
                runs.push_back(std::move(run));
                run.clear();
            }
        } else {
            run.push_back(h);
        }
    }
    if (!run.empty()) {
        runs.push_back(std::move(run));
    }
    std::vector<bool> used(runs.size(), false);
    for (std::size_t i = 0; i < runs.size(); ++i) {
        if (used[i]) {
            continue;
        }
        used[i] = true;
        std::vector<HalfEdgeId> cur = runs[i];
        while (m.end_vertex(cur.back()) != m.start_vertex(cur.front())) {
            const VertexId end = m.end_vertex(cur.back());
            std::size_t j = 0;
            while (j < runs.size() && (used[j] || m.start_vertex(runs[j].front()) != end)) {
                ++j;
            }
            if (j == runs.size()) {
                return false;
            }
            used[j] = true;
            cur.insert(cur.end(), runs[j].begin(), runs[j].end());
        }
        out.push_back(std::move(cur));
    }
    return true;
}

int loop_sum(const LogicalLoop& l) {
    return std::accumulate(l.types.begin(), l.types.end(), 0);
}

int wrap(int label) {
    return ((label % kSides) + kSides) % kSides;
}

// Labels of a loop from its vertex types, starting with `first` on its first half-edge.
std::vector<int> turn_labels(const LogicalLoop& l, int first) {
    std::vector<int> out(l.half_edges.size());
    int c = first;
    for (std::size_t k = 0; k < out.size(); ++k) {
        out[k] = wrap(c);
        c += l.types[k];
    }
    return out;
}

void set_labels(FaceSides& fs, const LogicalLoop& l, const std::vector<int>& labels) {
    for (std::size_t k = 0; k < labels.size(); ++k) {
        fs.labels.emplace_back(l.half_edges[k], labels[k]);
    }
}

void sort_labels(FaceSides& fs) {
    std::sort(fs.labels.begin(), fs.labels.end());
}

// Labels of a submappable face: the outer loop by its turns; each inner loop by its turns
// with the offset that best aligns its edges' directions with the outer sides' directions.
void label_submappable(const Model& m, FaceSides& fs) {
    const LogicalLoop* outer = nullptr;
    for (const LogicalLoop& l : fs.loops) {
        if (l.outer) {
            outer = &l;
        }
    }
    const std::vector<int> outer_labels = turn_labels(*outer, 0);
    set_labels(fs, *outer, outer_labels);
    std::array<Vector3, kSides> dir;
    dir.fill(Vector3::Zero());
    for (std::size_t k = 0; k < outer_labels.size(); ++k) {
        dir[static_cast<std::size_t>(outer_labels[k])] += mid_travel(m, outer->half_edges[k]);
    }
    for (const LogicalLoop& l : fs.loops) {
        if (&l == outer) {
            continue;
        }
        const std::vector<int> rel = turn_labels(l, 0);
        int best = 0;
        double best_score = 0.0;
        for (int o = 0; o < kSides; ++o) {
            double score = 0.0;
            for (std::size_t k = 0; k < rel.size(); ++k) {
                score += mid_travel(m, l.half_edges[k])
                             .dot(dir[static_cast<std::size_t>(wrap(rel[k] + o))]);
            }
            if (o == 0 || score > best_score) {
                best = o;
                best_score = score;
            }
        }
        set_labels(fs, l, turn_labels(l, best));
    }
    sort_labels(fs);
}

}  // namespace

int FaceSides::label(HalfEdgeId h) const {
    const auto it = std::lower_bound(labels.begin(), labels.end(), std::make_pair(h, kNoSide));
    return it != labels.end() && it->first == h ? it->second : kNoSide;
}

int cartesian_type(double degrees) {
    // Nearest of 90, 180, 270, 360 (the midpoints between them).
    if (degrees < 135.0) {
        return 1;
    }
    if (degrees < 225.0) {
        return 0;
    }
    if (degrees < 315.0) {
        return -1;
    }
    return -2;
}

FaceSides face_sides(const Model& m, FaceId f, const Tolerance& tol,
                     const measures::FaceSides& outward) {
    FaceSides fs;
    bool point_loop = false;
    const std::vector<LoopId> face_loop_ids = face_loops(m, f);
    // Every boundary but one is a hole (vertex loops too), whatever the file declared.
    fs.holes = face_loop_ids.empty() ? 0 : face_loop_ids.size() - 1;
    for (const LoopId lp : face_loop_ids) {
        const bool outer = m.loop(lp).outer;
        const std::vector<HalfEdgeId> hs = loop_half_edges(m, lp);
        if (hs.empty()) {
            point_loop = true;
            continue;
        }
        const bool any_skipped = std::any_of(hs.begin(), hs.end(), [&](HalfEdgeId h) {
            return skipped_edge(m, m.half_edge(h).edge);
        });
        if (!any_skipped) {
            fs.loops.push_back({hs, {}, {}, outer, false});
            continue;
        }
        std::vector<std::vector<HalfEdgeId>> pieces;
        if (!split_at_seams(m, hs, pieces)) {
            fs.measured = false;
        }
        for (auto& p : pieces) {
            fs.loops.push_back({std::move(p), {}, {}, outer, true});
        }
    }
    for (LogicalLoop& l : fs.loops) {
        const std::size_t n = l.half_edges.size();
        for (std::size_t k = 0; k < n; ++k) {
            const HalfEdgeId in = l.half_edges[k], out = l.half_edges[(k + 1) % n];
            const auto a = m.half_edge(in).next == out
                               ? measures::vertex_angle(m, in, tol, outward)
                               : measures::vertex_angle(m, in, out, tol, outward);
            if (!a) {
                fs.measured = false;
            }
            l.angles.push_back(a.value_or(180.0));
            l.types.push_back(a ? cartesian_type(*a) : 0);
        }
    }
    if (!fs.measured || point_loop || fs.loops.empty()) {
        return fs;
    }
    // A periodic band between two corner-free loops maps round its period, whether the file
    // gave it a seam (one loop over the seam, split into two here) or not (two loops, as
    // ACIS writes it): docs/complexity.md#band-faces.
    const Surface& s = m.face_surface(f);
    const bool corner_free = std::all_of(fs.loops.begin(), fs.loops.end(), [](const auto& l) {
        return std::all_of(l.types.begin(), l.types.end(), [](int t) { return t == 0; });
    });
    // (Closed counts as periodic here: a B-spline whose first and last pole rows meet, as
    // writers give revolved bands and the maximal view joins split ones.)
    const bool closed =
        is_u_periodic(s) || is_v_periodic(s) || closes_in_u(s, tol) || closes_in_v(s, tol);
    if (closed && fs.loops.size() == 2 && corner_free) {
        fs.scheme = FaceScheme::band;
        set_labels(fs, fs.loops[0], std::vector<int>(fs.loops[0].half_edges.size(), 0));
        set_labels(fs, fs.loops[1], std::vector<int>(fs.loops[1].half_edges.size(), 2));
        sort_labels(fs);
        return fs;
    }
    if (std::any_of(fs.loops.begin(), fs.loops.end(), [](const auto& l) { return l.seam_split; })) {
        return fs;
    }
    // Outer loops turn by 4 quarter turns and inner ones by −4 (they run clockwise), so the
    // sums tell the outer loop from the holes even where a file declared no outer bound.
    const auto outers = std::count_if(fs.loops.begin(), fs.loops.end(),
                                      [](const auto& l) { return loop_sum(l) == kOuterTurns; });
    const auto inners = std::count_if(fs.loops.begin(), fs.loops.end(),
                                      [](const auto& l) { return loop_sum(l) == kInnerTurns; });
    if (outers == 1 && static_cast<std::size_t>(outers + inners) == fs.loops.size()) {
        for (LogicalLoop& l : fs.loops) {
            l.outer = loop_sum(l) == kOuterTurns;
        }
        fs.scheme = FaceScheme::submappable;
        label_submappable(m, fs);
    }
    return fs;
}

bool force_rectangle(const Model&, FaceSides& fs) {
    // The outer boundary: the one declared outer when exactly one is, else the loop that
    // turns most (an outer loop turns counter-clockwise, holes clockwise).
    const auto declared = std::count_if(fs.loops.begin(), fs.loops.end(),
                                        [](const LogicalLoop& l) { return l.outer; });
    const auto outer = declared == 1 ? std::find_if(fs.loops.begin(), fs.loops.end(),
                                                    [](const LogicalLoop& l) { return l.outer; })
                                     : std::max_element(fs.loops.begin(), fs.loops.end(),
                                                        [](const auto& a, const auto& b) {
                                                            return loop_sum(a) < loop_sum(b);
                                                        });
    if (outer == fs.loops.end() || outer->half_edges.size() < kRectangleCorners) {
        return false;
    }
    // Corner picking: the four vertices whose angles are nearest 90 degrees (ties: loop
    // order), kept in loop order.
    const std::size_t n = outer->half_edges.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::abs(outer->angles[a] - 90.0) < std::abs(outer->angles[b] - 90.0);
    });
    std::vector<std::size_t> corners(
        order.begin(), order.begin() + static_cast<std::ptrdiff_t>(kRectangleCorners));
    std::sort(corners.begin(), corners.end());
    // The vertex at the end of half-edge corners[c] starts side c.
    fs.labels.clear();
    std::vector<int> labels(n, 0);
    for (std::size_t c = 0; c < kRectangleCorners; ++c) {
        const std::size_t from = corners[c], to = corners[(c + 1) % kRectangleCorners];
        for (std::size_t k = (from + 1) % n;; k = (k + 1) % n) {
            labels[k] = static_cast<int>(c);
            if (k == to) {
                break;
            }
        }
    }
    set_labels(fs, *outer, labels);
    sort_labels(fs);
    fs.scheme = FaceScheme::rectangle;
    return true;
}

namespace {

struct UnionFind {
    std::vector<std::size_t> parent;
    explicit UnionFind(std::size_t n) : parent(n) {
        std::iota(parent.begin(), parent.end(), std::size_t{0});
    }
    std::size_t find(std::size_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    }
    void unite(std::size_t a, std::size_t b) {
        a = find(a);
        b = find(b);
        if (a != b) {
            parent[std::max(a, b)] = std::min(a, b);  // the smallest node is the root
        }
    }
};

bool structured(FaceScheme s) {
    return s != FaceScheme::unstructured;
}

// A chain of one or two faces on one cylinder, material outside it: a simple hole (Mh).
bool cylinder_hole(const Model& m, const std::vector<FaceId>& faces,
                   const measures::FaceSides& outward, const Tolerance& tol) {
    if (faces.empty() || faces.size() > 2) {
        return false;
    }
    for (const FaceId f : faces) {
        if (!std::holds_alternative<CylindricalSurface>(m.face_surface(f)) ||
            outward.along_surface_normal(m, f)) {
            return false;
        }
    }
    return faces.size() == 1 ||
           same_underlying_surface(m.face_surface(faces[0]), m.face_surface(faces[1]), tol);
}

}  // namespace

Chains find_chains(const Model& m, const std::vector<FaceId>& faces,
                   const std::vector<FaceSides>& sides, const measures::FaceSides& outward,
                   const Tolerance& tol) {
    const std::size_t nodes = 2 * faces.size();
    UnionFind uf(nodes);
    std::vector<bool> complete(nodes, true), present(nodes, false);
    const auto index_of = [&](FaceId g) -> std::optional<std::size_t> {
        const auto it = std::lower_bound(faces.begin(), faces.end(), g);
        if (it == faces.end() || *it != g) {
            return std::nullopt;
        }
        return static_cast<std::size_t>(it - faces.begin());
    };
    for (std::size_t k = 0; k < faces.size(); ++k) {
        if (!structured(sides[k].scheme)) {
            continue;
        }
        for (int axis = 0; axis < 2; ++axis) {
            const std::size_t node = 2 * k + static_cast<std::size_t>(axis);
            present[node] = true;
            std::size_t crossings = 0;
            for (const auto& [h, label] : sides[k].labels) {
                if (!chain_label(label, axis)) {
                    continue;
                }
                ++crossings;
                const auto p = partner(m, h);
                const auto kg = p ? index_of(face_of(m, *p)) : std::nullopt;
                const int lg = kg ? sides[*kg].label(*p) : kNoSide;
                if (lg == kNoSide) {
                    complete[node] = false;
                    continue;
                }
                uf.unite(node, 2 * *kg + static_cast<std::size_t>(axis_entered_by(lg)));
            }
            // A band crossed round its period wraps onto itself through its seam.
            if (crossings == 0 && !(sides[k].scheme == FaceScheme::band && axis == 0)) {
                complete[node] = false;
            }
        }
    }
    Chains out;
    out.chain_of.assign(faces.size(), {-1, -1});
    std::vector<int> chain_of_root(nodes, -1);
    for (std::size_t node = 0; node < nodes; ++node) {
        if (!present[node]) {
            continue;
        }
        const std::size_t root = uf.find(node);
        if (chain_of_root[root] < 0) {
            chain_of_root[root] = static_cast<int>(out.chains.size());
            SweepChain c;
            c.complete = true;
            out.chains.push_back(c);
        }
        const int ci = chain_of_root[root];
        SweepChain& c = out.chains[static_cast<std::size_t>(ci)];
        const std::size_t k = node / 2;
        const bool along_j = node % 2 == 1;
        if (!c.faces.empty() && c.faces.back() == faces[k]) {
            c.self_intersecting = true;  // the face's other axis is in this chain too
        } else {
            c.faces.push_back(faces[k]);
            c.along_j.push_back(along_j);
        }
        c.complete = c.complete && complete[node];
        out.chain_of[k][node % 2] = ci;
    }
    for (SweepChain& c : out.chains) {
        c.cylinder_hole = cylinder_hole(m, c.faces, outward, tol);
    }
    return out;
}

}  // namespace brepscope::analysis::sweep
