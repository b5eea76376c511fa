#include "brepscope/analysis/measures/tessellation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <set>

#include "brepscope/kernel/topology/queries.hpp"
#include "cdt.hpp"
#include "internal.hpp"
#include "measure_face.hpp"
#include "periods.hpp"

namespace brepscope::analysis::measures {

using namespace topology;

namespace {

// Interior points per face are capped: a face needing more than this is meshed as far as
// the cap allows (a pathological surface must not exhaust memory).
constexpr std::size_t kMaxInteriorPoints = 200000;
// (u, v) is scaled by the mean speeds |Su|, |Sv| before the Delaunay triangulation, so that
// its triangles are well shaped in 3D; speeds below this fraction of the larger one (near a
// pole) are not taken as representative.
constexpr double kMinSpeedFraction = 1e-3;

struct Scale {
    double su = 1.0, sv = 1.0;
};

Scale uv_scale(const detail::FaceSurface& s, const FaceDomain& d) {
    double su = 0.0, sv = 0.0;
    int n = 0;
    for (const DomainLoop& l : d.loops) {
        for (const BoundaryPoint& p : l.points) {
            const SurfaceDerivatives der = s.derivatives(p.uv);
            su += der.du.norm();
            sv += der.dv.norm();
            ++n;
        }
    }
    Scale sc;
    if (n == 0) {
        return sc;
    }
    su /= n;
    sv /= n;
    const double big = std::max(su, sv);
    if (!(big > 0.0)) {
        return sc;
    }
    sc.su = std::max(su, kMinSpeedFraction * big);
    sc.sv = std::max(sv, kMinSpeedFraction * big);
    return sc;
}

// Sine of the turn below which a boundary point where the loop turns back on itself is a
// spike: far below any real corner, at the level of (u, v) round-off.
constexpr double kSpikeSine = 1e-9;

// Cuts the spikes off a loop's ring of face vertices: a point where the boundary turns back
// along itself (the segments at it collinear and opposite, or one of zero length in (u, v)),
// as where a curve that overshoots a B-spline patch is projected onto its clamped edge. No
// triangle of positive area has such a corner, so a constrained triangulation cannot keep
// both its segments; each spike becomes one flat triangle (prev, tip, next), oriented like
// the domain's triangles, which keeps the two boundary edges at the tip in the mesh (and
// the mesh watertight) and adds no area.
void cut_spikes(const std::vector<Point2>& uv, const Scale& sc, bool domain_left,
                std::vector<std::uint32_t>& ring,
                std::vector<std::array<std::uint32_t, 3>>& spikes) {
    auto at = [&](std::uint32_t v) { return Point2(uv[v].x() * sc.su, uv[v].y() * sc.sv); };
    bool changed = true;
    while (changed && ring.size() > 3) {
        changed = false;
        for (std::size_t i = 0; i < ring.size() && ring.size() > 3;) {
            const std::size_t n = ring.size();
            const std::uint32_t prev = ring[(i + n - 1) % n], tip = ring[i],
                                next = ring[(i + 1) % n];
            const Vector2 a = at(tip) - at(prev), b = at(next) - at(tip);
            const double la = a.norm(), lb = b.norm();
            bool spike = !(la > 0.0) || !(lb > 0.0);
            if (!spike) {
                const double cross = a.x() * b.y() - a.y() * b.x();
                spike = a.dot(b) < 0.0 && std::abs(cross) <= kSpikeSine * la * lb;
            }
            if (!spike) {
                ++i;
                continue;
            }
            spikes.push_back(domain_left ? std::array<std::uint32_t, 3>{prev, tip, next}
                                         : std::array<std::uint32_t, 3>{next, tip, prev});
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
            changed = true;
            if (i > 0) {
                --i;
            }
        }
    }
}

std::atomic<std::uint64_t> triangulations{0};

}  // namespace

std::uint64_t triangulations_performed() {
    return triangulations.load(std::memory_order_relaxed);
}

FaceTriangulation triangulate_face(const Model& m, FaceId f, const ModelSampling& sampling,
                                   const Tolerance& tol) {
    return detail::triangulate_domain(m, f, face_domain(m, f, sampling, tol), sampling, tol);
}

FaceTriangulation detail::triangulate_domain(const Model& m, FaceId f, FaceDomain domain,
                                             const ModelSampling& sampling, const Tolerance& tol) {
    triangulations.fetch_add(1, std::memory_order_relaxed);
    FaceTriangulation out;
    out.face = f;
    out.domain = std::move(domain);
    if (!out.domain.ok()) {
        out.problem = out.domain.problem;
        return out;
    }
    const Surface& surface = m.face_surface(f);
    const detail::FaceSurface s(surface, tol);
    const Scale sc = uv_scale(s, out.domain);
    // Boundary points of every loop (face vertex indices), then the spikes cut off them.
    std::vector<std::array<std::uint32_t, 3>> spikes;
    std::vector<std::vector<std::uint32_t>> kept_loops;
    for (const DomainLoop& l : out.domain.loops) {
        std::vector<std::uint32_t> ring;
        const std::size_t n = l.points.size();
        for (std::size_t i = 0; i < n; ++i) {
            const NodeId node = l.points[i].node;
            // Inside a run of boundary points at one node (the (u, v) image of a pole) only
            // the run's ends are triangulated: triangles from an interior point to several
            // copies of the pole would fold over each other in 3D.
            const bool inside_run = sampling.pole_run_ends_only && n > 3 &&
                                    l.points[(i + n - 1) % n].node == node &&
                                    l.points[(i + 1) % n].node == node;
            if (!inside_run) {
                ring.push_back(static_cast<std::uint32_t>(out.uv.size()));
            }
            out.uv.push_back(l.points[i].uv);
            out.nodes.push_back(node);
        }
        cut_spikes(out.uv, sc, out.domain.normal_along_uv, ring, spikes);
        kept_loops.push_back(std::move(ring));
    }
    const std::size_t n_boundary = out.uv.size();
    // The constrained triangulation sees the kept boundary points only (a spike's tip lies
    // on the chord that replaces it, which would split that constraint).
    std::vector<Point2> scaled;
    std::vector<std::uint32_t> to_face;  // by triangulation vertex: the face vertex
    std::vector<std::pair<std::uint32_t, std::uint32_t>> segs;
    for (const std::vector<std::uint32_t>& ring : kept_loops) {
        const auto base = static_cast<std::uint32_t>(scaled.size());
        const auto n = static_cast<std::uint32_t>(ring.size());
        for (const std::uint32_t v : ring) {
            to_face.push_back(v);
            scaled.emplace_back(out.uv[v].x() * sc.su, out.uv[v].y() * sc.sv);
        }
        for (std::uint32_t i = 0; i < n; ++i) {
            segs.emplace_back(base + i, base + (i + 1) % n);
        }
    }
    const std::size_t n_input = scaled.size();
    detail::DomainTriangulation dt(scaled, segs);
    // By boundary point: the face vertex it became (itself, unless CGAL merged it with an
    // earlier one at the same place).
    out.boundary_alias.resize(n_boundary);
    for (std::uint32_t v = 0; v < n_boundary; ++v) {
        out.boundary_alias[v] = v;
    }
    for (std::size_t k = 0; k < n_input; ++k) {
        out.boundary_alias[to_face[k]] = to_face[dt.alias()[k]];
    }
    std::set<std::pair<std::uint32_t, std::uint32_t>> boundary;
    for (const auto& [a, b] : segs) {
        const std::uint32_t x = to_face[dt.alias()[a]], y = to_face[dt.alias()[b]];
        boundary.emplace(std::min(x, y), std::max(x, y));
    }
    auto sync = [&] {
        for (std::size_t i = to_face.size(); i < dt.points().size(); ++i) {
            const Point2& q = dt.points()[i];
            to_face.push_back(static_cast<std::uint32_t>(out.uv.size()));
            out.uv.emplace_back(q.x() / sc.su, q.y() / sc.sv);
            out.nodes.push_back(kInteriorVertex);
        }
    };
    sync();
    auto face_triangles = [&] {
        std::vector<std::array<std::uint32_t, 3>> tris = spikes;
        for (const auto& t : dt.domain_triangles()) {
            tris.push_back({to_face[t[0]], to_face[t[1]], to_face[t[2]]});
        }
        return tris;
    };
    auto position = [&](std::uint32_t i) -> Point3 {
        if (i < n_boundary && out.nodes[i] != kInteriorVertex) {
            return sampling.nodes[out.nodes[i]];
        }
        return s.point(out.uv[i]);
    };
    // Boundary vertices at a singular point of the surface (a pole, an apex): the normal
    // there is a limit and the angle criterion does not apply to triangles touching them.
    std::vector<bool> pole_node(n_boundary, false);
    {
        const Singularities sing = singularities(surface, tol);
        for (std::size_t i = 0; i < n_boundary; ++i) {
            for (const Singularity& sg : sing) {
                if (out.nodes[i] != kInteriorVertex &&
                    tol.same_point(sampling.nodes[out.nodes[i]], sg.point)) {
                    pole_node[i] = true;
                }
            }
        }
    }
    const double dev = sampling.chordal_deviation;
    const double cos_angle = std::cos(sampling.angle_tolerance);
    std::size_t inserted = 0;
    std::vector<std::optional<Vector3>> normal_cache;
    int passes = 0;
    for (;;) {
        out.triangles = face_triangles();
        if (passes >= sampling.refinement_passes || inserted >= kMaxInteriorPoints) {
            break;
        }
        ++passes;
        normal_cache.assign(out.uv.size(), std::nullopt);
        std::vector<bool> have_normal(out.uv.size(), false);
        auto normal_at = [&](std::uint32_t i) -> const std::optional<Vector3>& {
            if (!have_normal[i]) {
                have_normal[i] = true;
                normal_cache[i] = s.normal(out.uv[i], tol);
            }
            return normal_cache[i];
        };
        std::vector<Point2> to_insert;
        for (std::size_t ti = spikes.size(); ti < out.triangles.size(); ++ti) {
            const auto& t = out.triangles[ti];
            const Point3 p0 = position(t[0]), p1 = position(t[1]), p2 = position(t[2]);
            // A triangle smaller than the deviation cannot be improved by splitting it (near
            // an apex the normals turn over any distance).
            const double size = std::max({(p1 - p0).norm(), (p2 - p1).norm(), (p0 - p2).norm()});
            if (size <= dev) {
                continue;
            }
            bool bad = false;
            // Interior edges: the surface under the edge midpoint vs the chord.
            for (int k = 0; k < 3 && !bad; ++k) {
                const std::uint32_t a = t[static_cast<std::size_t>(k)];
                const std::uint32_t b = t[static_cast<std::size_t>((k + 1) % 3)];
                if (boundary.count({std::min(a, b), std::max(a, b)}) != 0) {
                    continue;
                }
                const Point2 mid = 0.5 * (out.uv[a] + out.uv[b]);
                const Point3 chord = 0.5 * (position(a) + position(b));
                bad = (s.point(mid) - chord).norm() > dev;
            }
            const Point2 c = (out.uv[t[0]] + out.uv[t[1]] + out.uv[t[2]]) / 3.0;
            if (!bad) {
                bad = (s.point(c) - (p0 + p1 + p2) / 3.0).norm() > dev;
            }
            const bool at_pole = (t[0] < n_boundary && pole_node[t[0]]) ||
                                 (t[1] < n_boundary && pole_node[t[1]]) ||
                                 (t[2] < n_boundary && pole_node[t[2]]);
            if (!bad && !at_pole) {
                const auto& n0 = normal_at(t[0]);
                const auto& n1 = normal_at(t[1]);
                const auto& n2 = normal_at(t[2]);
                if (n0 && n1 && n2) {
                    bad = n0->dot(*n1) < cos_angle || n1->dot(*n2) < cos_angle ||
                          n2->dot(*n0) < cos_angle;
                }
            }
            if (bad) {
                to_insert.emplace_back(c.x() * sc.su, c.y() * sc.sv);
            }
        }
        if (to_insert.empty()) {
            break;
        }
        for (const Point2& q : to_insert) {
            dt.insert(q);
            ++inserted;
        }
        sync();
    }
    if (out.triangles.empty()) {
        out.problem = "the (u, v) domain has no area";
    }
    return out;
}

namespace {

Mesh assemble(const Model& m, std::span<const FaceId> faces, const ModelSampling& sampling,
              const Tolerance& tol) {
    Mesh mesh;
    mesh.positions = sampling.nodes;
    for (const FaceId f : faces) {
        const FaceTriangulation ft = triangulate_face(m, f, sampling, tol);
        if (!ft.ok()) {
            mesh.failed_faces.emplace_back(f, ft.problem);
            continue;
        }
        const detail::FaceSurface s(m.face_surface(f), tol);
        std::vector<std::uint32_t> global(ft.uv.size());
        for (std::size_t i = 0; i < ft.uv.size(); ++i) {
            if (ft.nodes[i] == kInteriorVertex) {
                global[i] = static_cast<std::uint32_t>(mesh.positions.size());
                mesh.positions.push_back(s.point(ft.uv[i]));
            } else {
                global[i] = ft.nodes[i];
            }
        }
        const bool flip = !ft.domain.normal_along_uv;
        for (const auto& t : ft.triangles) {
            std::array<std::uint32_t, 3> g = {global[t[0]], global[t[1]], global[t[2]]};
            if (g[0] == g[1] || g[1] == g[2] || g[2] == g[0]) {
                continue;  // collapsed onto a pole
            }
            if (flip) {
                std::swap(g[1], g[2]);
            }
            mesh.triangles.push_back(g);
            mesh.triangle_faces.push_back(f);
        }
    }
    // Drop nodes no triangle uses (edges of faces not asked for), renumbering in order.
    std::vector<std::uint32_t> remap(mesh.positions.size(), kNoNode);
    for (const auto& t : mesh.triangles) {
        for (const std::uint32_t v : t) {
            remap[v] = 0;
        }
    }
    std::vector<Point3> kept;
    for (std::size_t i = 0; i < remap.size(); ++i) {
        if (remap[i] == 0) {
            remap[i] = static_cast<std::uint32_t>(kept.size());
            kept.push_back(mesh.positions[i]);
        }
    }
    for (auto& t : mesh.triangles) {
        for (std::uint32_t& v : t) {
            v = remap[v];
        }
    }
    mesh.positions = std::move(kept);
    return mesh;
}

}  // namespace

Mesh tessellate_faces(const Model& m, std::span<const FaceId> faces, const Tolerance& tol,
                      const TessellationOptions& options) {
    TessellationOptions opt = options;
    if (!(opt.chordal_deviation > 0.0)) {
        opt.chordal_deviation = kDefaultRelativeChordalDeviation * model_size(m);
    }
    std::vector<EdgeId> edges;
    for (const FaceId f : faces) {
        for (const EdgeId e : face_edges(m, f)) {
            edges.push_back(e);
        }
    }
    const ModelSampling sampling = sample_edges(m, tol, opt, edges);
    return assemble(m, faces, sampling, tol);
}

Mesh tessellate(const Model& m, const ModelSampling& sampling, const Tolerance& tol) {
    std::vector<FaceId> faces;
    for (const FaceId f : m.faces()) {
        faces.push_back(f);
    }
    return assemble(m, faces, sampling, tol);
}

Mesh tessellate(const Model& m, const Tolerance& tol, const TessellationOptions& options) {
    return tessellate(m, sample_edges(m, tol, options), tol);
}

Mesh place_mesh(const Model& m, const Mesh& definitions,
                std::span<const ShellPlacement> placements) {
    std::vector<std::vector<std::uint32_t>> by_face(m.face_capacity());
    for (std::uint32_t t = 0; t < definitions.triangles.size(); ++t)
        by_face[definitions.triangle_faces[t].index()].push_back(t);
    Mesh out;
    // remap[v] is v's index in `out` when stamp[v] names the current placement.
    std::vector<std::uint32_t> remap(definitions.positions.size(), 0);
    std::vector<std::size_t> stamp(definitions.positions.size(), 0);
    std::set<ShellId> placed;
    for (std::size_t k = 0; k < placements.size(); ++k) {
        const Transform& tr = placements[k].placement;
        const bool mirrored = tr.linear().determinant() < 0.0;
        placed.insert(placements[k].shell);
        for (const FaceId f : shell_faces(m, placements[k].shell)) {
            for (const std::uint32_t t : by_face[f.index()]) {
                std::array<std::uint32_t, 3> tri{};
                for (std::size_t c = 0; c < 3; ++c) {
                    const std::uint32_t v = definitions.triangles[t][c];
                    if (stamp[v] != k + 1) {
                        stamp[v] = k + 1;
                        remap[v] = static_cast<std::uint32_t>(out.positions.size());
                        out.positions.push_back(tr * definitions.positions[v]);
                    }
                    tri[c] = remap[v];
                }
                if (mirrored)
                    std::swap(tri[1], tri[2]);
                out.triangles.push_back(tri);
                out.triangle_faces.push_back(f);
            }
        }
    }
    for (const auto& failed : definitions.failed_faces)
        if (placed.count(m.face(failed.first).shell))
            out.failed_faces.push_back(failed);
    return out;
}

MeshEdgeUse mesh_edge_use(const Mesh& mesh) {
    // Directed edge counts keyed by (min, max) with the direction in the value.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<int, int>> uses;
    MeshEdgeUse out;
    for (const auto& t : mesh.triangles) {
        if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
            ++out.degenerate_triangles;
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[static_cast<std::size_t>(k)];
            const std::uint32_t b = t[static_cast<std::size_t>((k + 1) % 3)];
            auto& u = uses[{std::min(a, b), std::max(a, b)}];
            (a < b ? u.first : u.second)++;
        }
    }
    out.edges = uses.size();
    for (const auto& [key, u] : uses) {
        const int total = u.first + u.second;
        if (total == 1) {
            ++out.used_once;
        } else if (total == 2) {
            ++out.used_twice;
            if (u.first != 1) {
                ++out.same_direction;
            }
        } else {
            ++out.used_more;
        }
    }
    return out;
}

}  // namespace brepscope::analysis::measures
