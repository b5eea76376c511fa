#include "blend_groups.hpp"

#include <map>
#include <utility>

#include <algorithm>
#include <numeric>

#include "brepscope/analysis/measures/distances.hpp"

#include "negative_support.hpp"
#include "small_features.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

Vector3 tangent_at(const Model& m, EdgeId e, double t) {
    return derivatives(m.curve(m.edge(e).curve), t).d1;
}

// The angle between two lines (not directed), in [0, 90] degrees.
double line_angle_degrees(const Vector3& a, const Vector3& b) {
    const double ang = angle_between(a, b) * kRadToDeg;
    return std::min(ang, 180.0 - ang);
}

std::size_t model_edge_count(const Model& m, FaceId f) {
    std::size_t n = 0;
    for (const EdgeId e : face_edges(m, f))
        n += detail::model_edge(m, e) ? 1 : 0;
    return n;
}

// The other face across a manifold edge, or invalid.
FaceId other_face(const Model& m, EdgeId e, FaceId f) {
    for (const FaceId g : edge_faces(m, e)) {
        if (g != f)
            return g;
    }
    return {};
}

// Edge distances asked for once per pair of edges, either way round: a face's edges are
// each other's candidates, once as the parallel edge and once as the opposite.
class EdgeDistances {
  public:
    EdgeDistances(const Model& m, const Tolerance& tol) : m_(&m), tol_(&tol), polylines_(m) {}
    std::optional<measures::ClosestPair> operator()(EdgeId a, EdgeId b) {
        const bool swapped = b < a;
        const std::pair<EdgeId, EdgeId> key = swapped ? std::pair{b, a} : std::pair{a, b};
        auto it = known_.find(key);
        if (it == known_.end()) {
            it = known_
                     .emplace(key, measures::edge_distance(*m_, key.first, key.second, *tol_,
                                                           polylines_))
                     .first;
        }
        std::optional<measures::ClosestPair> out = it->second;
        if (out && swapped) {
            std::swap(out->a, out->b);
            std::swap(out->edge_a, out->edge_b);
            std::swap(out->t_a, out->t_b);
        }
        return out;
    }

  private:
    const Model* m_;
    const Tolerance* tol_;
    measures::EdgePolylines polylines_;
    std::map<std::pair<EdgeId, EdgeId>, std::optional<measures::ClosestPair>> known_;
};

struct Candidate {
    EdgeId edge;
    measures::ClosestPair pair;
    double line_angle = 0.0;
};

// Rules 1-3 with `parallel` as the parallel edge; the blend record when they hold.
std::optional<BlendFace> try_parallel_edge(const Model& m, FaceId f,
                                           const std::vector<FaceBoundary>& boundaries,
                                           std::size_t piece, std::size_t index,
                                           detail::DihedralCache& dihedral,
                                           const measures::FaceSides& sides,
                                           EdgeDistances& distances, const Tolerance& tol) {
    const FaceBoundary& own = boundaries[piece];
    const EdgeId parallel = own.edges[index];
    const std::size_t n = own.half_edges.size();
    // sharp[j]: the vertex after own.half_edges[j] has an angle below the search threshold.
    // The vertex closing a seam-split run has no measurable angle (the seam sits there).
    std::vector<bool> sharp(n, false);
    for (std::size_t j = 0; j < n; ++j) {
        if (!own.whole_loop && j + 1 == n)
            continue;
        const auto a = measures::vertex_angle(m, own.half_edges[j], tol, sides);
        sharp[j] = a && *a < kOppositeSearchVertexAngleDegrees;
    }
    std::vector<EdgeId> walk;
    for (std::size_t k = 1; k < n; ++k) {
        const std::size_t i = (index + k) % n;
        const EdgeId e = own.edges[i];
        if (e == parallel || !detail::model_edge(m, e))
            continue;
        bool before = false, after = false;
        for (std::size_t j = index; j != i; j = (j + 1) % n)
            before = before || sharp[j];
        for (std::size_t j = i; j != index; j = (j + 1) % n)
            after = after || sharp[j];
        if (before && after)
            walk.push_back(e);
    }
    for (std::size_t b = 0; b < boundaries.size(); ++b) {
        if (b == piece)
            continue;
        for (const EdgeId e : boundaries[b].edges) {
            if (e != parallel && detail::model_edge(m, e))
                walk.push_back(e);
        }
    }
    std::optional<Candidate> best;
    for (const EdgeId e : walk) {
        const auto pair = distances(parallel, e);
        if (!pair)
            continue;
        Candidate c{
            e, *pair,
            line_angle_degrees(tangent_at(m, parallel, pair->t_a), tangent_at(m, e, pair->t_b))};
        if (!best) {
            best = c;
            continue;
        }
        const bool tie = detail::near_degrees(c.line_angle, best->line_angle, tol);
        if ((!tie && c.line_angle < best->line_angle) ||
            (tie && c.pair.distance < best->pair.distance &&
             !tol.same_length(c.pair.distance, best->pair.distance)))
            best = c;
    }
    if (!best)
        return std::nullopt;
    const auto opposite_dihedral = dihedral(best->edge);
    if (!opposite_dihedral || !detail::cartesian_degrees(*opposite_dihedral, tol))
        return std::nullopt;
    const auto na = detail::face_normal_at(m, f, best->pair.a, tol, sides);
    const auto nb = detail::face_normal_at(m, f, best->pair.b, tol, sides);
    if (!na || !nb)
        return std::nullopt;
    const double normal_angle = angle_between(*na, *nb) * kRadToDeg;
    if (!detail::near_degrees(normal_angle, 90.0, tol) &&
        !detail::near_degrees(normal_angle, 180.0, tol))
        return std::nullopt;
    BlendFace bf;
    bf.face = f;
    bf.parallel = parallel;
    bf.opposite = best->edge;
    bf.opposite_dihedral = *opposite_dihedral;
    bf.normal_angle = normal_angle;
    return bf;
}

std::optional<BlendFace> general_rules(const Model& m, FaceId f, detail::DihedralCache& dihedral,
                                       const measures::FaceSides& sides, EdgeDistances& distances,
                                       const Tolerance& tol) {
    // A plane's normal is the same at every edge: rule 3 (a Cartesian angle of 90 or 180
    // between the normals at the two edges) never holds, so the search is skipped.
    if (std::holds_alternative<Plane>(m.face_surface(f)))
        return std::nullopt;
    const std::vector<FaceBoundary> boundaries = face_boundaries(m, f);
    for (std::size_t b = 0; b < boundaries.size(); ++b) {
        for (std::size_t i = 0; i < boundaries[b].edges.size(); ++i) {
            const EdgeId e = boundaries[b].edges[i];
            if (!detail::model_edge(m, e))
                continue;
            const auto d = dihedral(e);
            if (!d || !detail::near_degrees(*d, 180.0, tol))
                continue;
            if (auto bf =
                    try_parallel_edge(m, f, boundaries, b, i, dihedral, sides, distances, tol))
                return bf;
        }
    }
    return std::nullopt;
}

}  // namespace

std::vector<BlendFace> detect_blend_faces(const Model& m, std::span<const FaceId> faces,
                                          const Tolerance& tol) {
    return detect_blend_faces(m, faces, tol, measures::FaceSides(m, tol));
}

std::vector<BlendFace> detect_blend_faces(const Model& m, std::span<const FaceId> faces,
                                          const Tolerance& tol, const measures::FaceSides& sides) {
    detail::DihedralCache dihedral(m, tol, sides);
    // The candidate opposite edges of one face are the parallel edges' of the next.
    EdgeDistances distances(m, tol);
    std::vector<BlendFace> out;
    std::vector<bool> is_blend(m.face_capacity(), false);
    std::vector<FaceId> three_curve;
    for (const FaceId f : faces) {
        if (model_edge_count(m, f) == 3) {
            bool all_parallel = true;
            for (const EdgeId e : face_edges(m, f)) {
                if (!detail::model_edge(m, e))
                    continue;
                const auto d = dihedral(e);
                all_parallel = all_parallel && d && detail::near_degrees(*d, 180.0, tol);
            }
            if (all_parallel)
                three_curve.push_back(f);
            continue;
        }
        if (auto bf = general_rules(m, f, dihedral, sides, distances, tol)) {
            is_blend[f.index()] = true;
            out.push_back(*bf);
        }
    }
    // Three-curve faces join once every neighbour across their edges is a blend face.
    for (bool changed = true; changed;) {
        changed = false;
        for (const FaceId f : three_curve) {
            if (is_blend[f.index()])
                continue;
            bool all = true;
            for (const EdgeId e : face_edges(m, f)) {
                if (!detail::model_edge(m, e))
                    continue;
                const FaceId g = other_face(m, e, f);
                all = all && g.valid() && is_blend[g.index()];
            }
            if (all) {
                is_blend[f.index()] = true;
                BlendFace bf;
                bf.face = f;
                bf.three_curve = true;
                out.push_back(bf);
                changed = true;
            }
        }
    }
    std::sort(out.begin(), out.end(),
              [](const BlendFace& a, const BlendFace& b) { return a.face < b.face; });
    return out;
}

std::vector<std::vector<FaceId>> group_blend_faces(const Model& m,
                                                   std::span<const BlendFace> blends) {
    std::vector<std::size_t> parent(m.face_capacity());
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    auto find = [&](std::size_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    };
    std::vector<bool> is_blend(m.face_capacity(), false);
    for (const BlendFace& b : blends)
        is_blend[b.face.index()] = true;
    for (const BlendFace& b : blends) {
        for (const EdgeId e : face_edges(m, b.face)) {
            if (!detail::model_edge(m, e))
                continue;
            for (const FaceId g : edge_faces(m, e)) {
                if (g != b.face && is_blend[g.index()]) {
                    // The smaller root survives, so each group is named by its first face.
                    const std::size_t ra = find(b.face.index()), rb = find(g.index());
                    parent[std::max(ra, rb)] = std::min(ra, rb);
                }
            }
        }
    }
    std::vector<std::vector<FaceId>> groups;
    std::vector<std::size_t> group_of(m.face_capacity(), SIZE_MAX);
    std::vector<FaceId> sorted;
    for (const BlendFace& b : blends)
        sorted.push_back(b.face);
    std::sort(sorted.begin(), sorted.end());
    for (const FaceId f : sorted) {
        const std::size_t r = find(f.index());
        if (group_of[r] == SIZE_MAX) {
            group_of[r] = groups.size();
            groups.emplace_back();
        }
        groups[group_of[r]].push_back(f);
    }
    return groups;
}

}  // namespace brepscope::analysis
