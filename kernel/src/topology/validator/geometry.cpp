// The geometric rules of edges and vertices: vertices at their curves' ends, edge curves
// on their faces' surfaces, p-curves along their edges, degenerate and short edges.

#include <algorithm>
#include <map>
#include <optional>
#include <vector>

#include "brepscope/kernel/arc_length.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "checker.hpp"

namespace brepscope::topology::detail {

// Faces (distinct, sorted) that use an edge through structurally sound half-edges.
std::vector<FaceId> Checker::faces_of_edge(EdgeId e) const {
    std::vector<FaceId> fs;
    for (const HalfEdgeId h : uses_[e.index()]) {
        const LoopId l = m_.half_edge(h).loop;
        if (loop_ok(l) && face_ok(m_.loop(l).face)) {
            fs.push_back(m_.loop(l).face);
        }
    }
    std::sort(fs.begin(), fs.end());
    fs.erase(std::unique(fs.begin(), fs.end()), fs.end());
    return fs;
}

std::vector<double> Checker::samples(const Interval& r) const {
    std::vector<double> t;
    const int n = std::max(opt_.samples_per_edge, 2);
    for (int i = 0; i < n; ++i) {
        t.push_back(r.lo + r.length() * i / (n - 1));
    }
    return t;
}

void Checker::vertices_on_curves() {
    struct Off {
        double worst = 0.0;
        std::vector<EntityRef> edges;
    };
    std::map<VertexId, Off> off;
    for (const EdgeId e : m_.edges()) {
        if (bad_edge_[e.index()]) {
            continue;
        }
        const Edge& ed = m_.edge(e);
        if (ed.degenerate || !m_.contains(ed.curve)) {
            continue;
        }
        const Curve& c = m_.curve(ed.curve);
        const double t_start = ed.same_sense ? ed.range.lo : ed.range.hi;
        const double t_end = ed.same_sense ? ed.range.hi : ed.range.lo;
        for (const auto& [v, t] : {std::pair{ed.start, t_start}, std::pair{ed.end, t_end}}) {
            const double d = (point(c, t) - m_.vertex(v).point).norm();
            if (d > vtol(v)) {
                Off& o = off[v];
                o.worst = std::max(o.worst, d);
                if (o.edges.empty() || o.edges.back() != ref(e)) {
                    o.edges.push_back(ref(e));
                }
            }
        }
    }
    for (auto& [v, o] : off) {
        emit(DiagnosticKind::vertex_off_curve, ref(v), std::move(o.edges), o.worst,
             "vertex is not at the ends of its edges' curves");
    }
}

void Checker::edges_on_surfaces() {
    for (const EdgeId e : m_.edges()) {
        if (bad_edge_[e.index()]) {
            continue;
        }
        const Edge& ed = m_.edge(e);
        if (ed.degenerate || !m_.contains(ed.curve)) {
            continue;
        }
        const Curve& c = m_.curve(ed.curve);
        double worst = 0.0;
        std::vector<EntityRef> faces;
        for (const FaceId f : faces_of_edge(e)) {
            const Surface& s = m_.face_surface(f);
            double dev = 0.0;
            try {
                // Each sample's foot from the last one's: a foot within the edge's
                // tolerance shows the sample on the surface (the closest point is no
                // farther), and any other is the global search's, so what is reported
                // is the same as with the global search at every sample.
                std::optional<SurfaceProjection> last;
                for (const double t : samples(ed.range)) {
                    const Point3 p = point(c, t);
                    last = last ? project_near(s, p, last->u, last->v, tol_, etol(ed))
                                : project(s, p, tol_);
                    dev = std::max(dev, last->distance);
                }
            } catch (const std::exception&) {
                continue;  // the surface cannot be projected onto: nothing to measure
            }
            if (dev > etol(ed)) {
                worst = std::max(worst, dev);
                faces.push_back(ref(f));
                off_surface_.emplace_back(e, f);
            }
        }
        if (!faces.empty()) {
            emit(DiagnosticKind::edge_off_surface, ref(e), std::move(faces), worst,
                 "edge curve leaves the surface of an adjacent face");
        }
    }
}

void Checker::pcurves() {
    for (const HalfEdgeId h : m_.half_edges()) {
        if (bad_he_[h.index()]) {
            continue;
        }
        const HalfEdge& he = m_.half_edge(h);
        if (!m_.contains(he.pcurve) || bad_edge_[he.edge.index()] || !loop_ok(he.loop)) {
            continue;
        }
        const FaceId f = m_.loop(he.loop).face;
        if (!face_ok(f) || std::find(off_surface_.begin(), off_surface_.end(),
                                     std::pair{he.edge, f}) != off_surface_.end()) {
            continue;
        }
        const Edge& ed = m_.edge(he.edge);
        const Surface& s = m_.face_surface(f);
        const PCurve& pc = m_.pcurve(he.pcurve);
        double dev = 0.0;
        if (ed.degenerate || !m_.contains(ed.curve)) {
            const Point3& p = m_.vertex(ed.start).point;
            for (const double t : samples(ed.range)) {
                const Point2 uv = point(pc, t);
                dev = std::max(dev, (point(s, uv.x(), uv.y()) - p).norm());
            }
        } else {
            dev = pcurve_deviation(s, pc, m_.curve(ed.curve), ed.range,
                                   std::max(opt_.samples_per_edge, 2));
        }
        if (dev > etol(ed)) {
            emit(DiagnosticKind::pcurve_off_curve, ref(h), {ref(he.edge), ref(f)}, dev,
                 "p-curve on the face's surface does not follow the edge's curve");
        }
    }
}

void Checker::degenerate_and_short_edges() {
    for (const EdgeId e : m_.edges()) {
        if (bad_edge_[e.index()]) {
            continue;
        }
        const Edge& ed = m_.edge(e);
        if (ed.degenerate) {
            std::vector<EntityRef> faces;
            for (const FaceId f : faces_of_edge(e)) {
                bool at_pole = false;
                for (const Singularity& s : singularities(m_.face_surface(f), tol_)) {
                    if ((s.point - m_.vertex(ed.start).point).norm() <= vtol(ed.start)) {
                        at_pole = true;
                    }
                }
                if (!at_pole) {
                    faces.push_back(ref(f));
                }
            }
            if (!faces.empty()) {
                emit(DiagnosticKind::degenerate_edge_not_at_pole, ref(e), std::move(faces), {},
                     "degenerate edge at a vertex that is no singularity of its face");
            }
            continue;
        }
        if (!m_.contains(ed.curve)) {
            continue;
        }
        double len = 0.0;
        try {
            len = length(m_.curve(ed.curve), ed.range);
        } catch (const std::exception&) {
            continue;
        }
        if (len <= tol_.linear()) {
            emit(DiagnosticKind::zero_length_edge, ref(e), {}, len,
                 "edge is shorter than the linear tolerance but not marked degenerate",
                 Severity::warning);
        }
    }
}

}  // namespace brepscope::topology::detail
