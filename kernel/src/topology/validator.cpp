#include "brepscope/kernel/topology/validator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <span>
#include <sstream>

#include "brepscope/kernel/arc_length.hpp"
#include "brepscope/kernel/knot_vector.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::topology {

namespace {

// The zero-area rule's screen: a face whose coarse area exceeds the limit by this many of
// the coarse rules' disagreements is not zero-area, as with the full rule.
constexpr double kAreaScreeningMargin = 8.0;

// A B-spline is degenerate at t when its speed times its whole parameter span is within
// the linear tolerance: the curve would not move by a tolerance if it kept that speed over
// its entire domain. Same for surfaces with |Su × Sv| times the domain's area against
// tol.linear².

// Items grouped by a dense index, in one flat array (one allocation, not one per index):
// offsets are counted first, then the items appended in order.
template <class T>
class Buckets {
  public:
    // counts[i + 1] = number of items of index i (counts[0] = 0).
    void start_at(std::vector<std::uint32_t> counts) {
        for (std::size_t i = 1; i < counts.size(); ++i) {
            counts[i] += counts[i - 1];
        }
        items_.resize(counts.empty() ? 0 : counts.back());
        next_ = counts;
        start_ = std::move(counts);
    }
    void append(std::size_t i, const T& item) { items_[next_[i]++] = item; }
    std::span<const T> operator[](std::size_t i) const {
        return {items_.data() + start_[i], start_[i + 1] - start_[i]};
    }

  private:
    std::vector<std::uint32_t> start_, next_;
    std::vector<T> items_;
};

class Checker {
  public:
    Checker(const Model& m, const Tolerance& tol, const CheckOptions& opt)
        : m_(m), tol_(tol), opt_(opt) {}

    std::vector<Diagnostic> run(bool geometry) {
        references();
        build_uses();
        radial_cycles();
        loop_cycles();
        vertex_gaps();
        disk_cycles();
        lists();
        if (geometry) {
            vertices_on_curves();
            edges_on_surfaces();
            pcurves();
            degenerate_and_short_edges();
            orientation();
            closed_shells();
            uv_rules();
            shells_inverted();
            nurbs();
        }
        for (Diagnostic& d : out_) {
            d.step_id = m_.source_id(d.entity);
        }
        return std::move(out_);
    }

  private:
    void emit(DiagnosticKind kind, EntityRef entity, std::vector<EntityRef> related,
              std::optional<double> deviation, std::string message,
              Severity severity = Severity::error) {
        Diagnostic d;
        d.kind = kind;
        d.severity = severity;
        d.entity = entity;
        d.related = std::move(related);
        d.deviation = deviation;
        d.message = std::move(message);
        out_.push_back(std::move(d));
    }

    double vtol(VertexId v) const {
        return m_.contains(v) ? std::max(tol_.linear(), m_.vertex(v).tolerance) : tol_.linear();
    }
    double etol(const Edge& e) const { return std::max(vtol(e.start), vtol(e.end)); }

    bool he_ok(HalfEdgeId h) const { return m_.contains(h) && !bad_he_[h.index()]; }
    bool edge_ok(EdgeId e) const { return m_.contains(e) && !bad_edge_[e.index()]; }
    bool face_ok(FaceId f) const { return m_.contains(f) && !bad_face_[f.index()]; }
    bool loop_ok(LoopId l) const { return m_.contains(l) && !bad_loop_[l.index()]; }

    // -- structure --------------------------------------------------------------------

    void references() {
        bad_he_.assign(m_.half_edge_capacity(), false);
        bad_edge_.assign(m_.edge_capacity(), false);
        bad_loop_.assign(m_.loop_capacity(), false);
        bad_face_.assign(m_.face_capacity(), false);
        for (const VertexId v : m_.vertices()) {
            const EdgeId e = m_.vertex(v).first_edge;
            if (e.valid() && !m_.contains(e)) {
                emit(DiagnosticKind::invalid_reference, ref(v), {ref(e)}, {},
                     "vertex's first edge does not exist");
            }
        }
        for (const EdgeId e : m_.edges()) {
            const Edge& ed = m_.edge(e);
            const bool ok = m_.contains(ed.start) && m_.contains(ed.end) &&
                            (ed.degenerate || m_.contains(ed.curve)) &&
                            (!ed.first_half_edge.valid() || m_.contains(ed.first_half_edge)) &&
                            (!ed.next_at_start.valid() || m_.contains(ed.next_at_start)) &&
                            (!ed.next_at_end.valid() || m_.contains(ed.next_at_end));
            if (!ok) {
                bad_edge_[e.index()] = true;
                emit(DiagnosticKind::invalid_reference, ref(e), {}, {},
                     "edge refers to a missing vertex, curve or half-edge");
            }
        }
        for (const HalfEdgeId h : m_.half_edges()) {
            const HalfEdge& he = m_.half_edge(h);
            const bool ok = m_.contains(he.edge) && m_.contains(he.loop) && m_.contains(he.next) &&
                            m_.contains(he.prev) && m_.contains(he.radial_next);
            if (!ok) {
                bad_he_[h.index()] = true;
                emit(DiagnosticKind::invalid_reference, ref(h), {}, {},
                     "half-edge refers to a missing edge, loop or neighbour");
            } else if (he.pcurve.valid() && !m_.contains(he.pcurve)) {
                emit(DiagnosticKind::invalid_reference, ref(h), {ref(he.pcurve)}, {},
                     "half-edge refers to a missing p-curve");
            }
        }
        for (const LoopId l : m_.loops()) {
            const Loop& lp = m_.loop(l);
            const bool ok = m_.contains(lp.face) && (m_.contains(lp.first) ||
                                                     (!lp.first.valid() && m_.contains(lp.vertex)));
            if (!ok) {
                bad_loop_[l.index()] = true;
                emit(DiagnosticKind::invalid_reference, ref(l), {}, {},
                     "loop refers to a missing face, half-edge or vertex");
            }
        }
        for (const FaceId f : m_.faces()) {
            const Face& fa = m_.face(f);
            const bool ok = m_.contains(fa.shell) && m_.contains(fa.surface) &&
                            (!fa.first_loop.valid() || m_.contains(fa.first_loop));
            if (!ok) {
                bad_face_[f.index()] = true;
                emit(DiagnosticKind::invalid_reference, ref(f), {}, {},
                     "face refers to a missing shell, surface or loop");
            }
        }
        for (const ShellId s : m_.shells()) {
            const Shell& sh = m_.shell(s);
            if ((sh.solid.valid() && !m_.contains(sh.solid)) ||
                (sh.first_face.valid() && !m_.contains(sh.first_face))) {
                emit(DiagnosticKind::invalid_reference, ref(s), {}, {},
                     "shell refers to a missing solid or face");
            }
        }
        for (const InstanceId i : m_.instances()) {
            if (!m_.contains(m_.instance(i).solid)) {
                emit(DiagnosticKind::invalid_reference, ref(i), {}, {},
                     "instance refers to a missing solid");
            }
        }
    }

    // Inverse indices (from the half-edges' own fields, not the cycles being checked), each
    // one flat array in half-edge order.
    void build_uses() {
        std::vector<std::uint32_t> by_edge(m_.edge_capacity() + 1, 0);
        std::vector<std::uint32_t> by_loop(m_.loop_capacity() + 1, 0);
        for (const HalfEdgeId h : m_.half_edges()) {
            if (!bad_he_[h.index()]) {
                ++by_edge[m_.half_edge(h).edge.index() + 1];
                ++by_loop[m_.half_edge(h).loop.index() + 1];
            }
        }
        uses_.start_at(std::move(by_edge));
        loop_members_.start_at(std::move(by_loop));
        for (const HalfEdgeId h : m_.half_edges()) {
            if (!bad_he_[h.index()]) {
                uses_.append(m_.half_edge(h).edge.index(), h);
                loop_members_.append(m_.half_edge(h).loop.index(), h);
            }
        }
    }

    void radial_cycles() {
        std::vector<HalfEdgeId> seen, flagged;  // per edge, reused
        for (const EdgeId e : m_.edges()) {
            if (bad_edge_[e.index()]) {
                continue;
            }
            const std::span<const HalfEdgeId> members = uses_[e.index()];
            const HalfEdgeId first = m_.edge(e).first_half_edge;
            seen.clear();
            flagged.clear();
            if (first.valid() && he_ok(first) && m_.half_edge(first).edge == e) {
                seen.push_back(first);
                HalfEdgeId x = first;
                for (;;) {
                    const HalfEdgeId y = m_.half_edge(x).radial_next;
                    const bool bad =
                        !he_ok(y) || m_.half_edge(y).edge != e ||
                        (y != first && std::find(seen.begin(), seen.end(), y) != seen.end());
                    if (bad) {
                        flagged.push_back(x);
                        break;
                    }
                    if (y == first) {
                        break;
                    }
                    seen.push_back(y);
                    x = y;
                }
            } else if (!members.empty()) {
                flagged.push_back(members.front());
            }
            for (const HalfEdgeId h : members) {
                if (std::find(seen.begin(), seen.end(), h) == seen.end() &&
                    std::find(flagged.begin(), flagged.end(), h) == flagged.end()) {
                    flagged.push_back(h);
                }
            }
            std::sort(flagged.begin(), flagged.end());
            for (const HalfEdgeId h : flagged) {
                emit(DiagnosticKind::partner_asymmetric, ref(h), {ref(e)}, {},
                     "half-edge is not in a proper radial cycle of its edge");
            }
        }
    }

    void loop_cycles() {
        cycle_of_.assign(m_.loop_capacity(), {0, 0});
        std::vector<std::uint8_t> on_cycle(m_.half_edge_capacity(), false);
        cycle_items_.reserve(m_.half_edge_capacity());
        for (const LoopId l : m_.loops()) {
            if (bad_loop_[l.index()] || !m_.loop(l).first.valid()) {
                continue;
            }
            const HalfEdgeId first = m_.loop(l).first;
            const std::size_t begin = cycle_items_.size();
            bool ok = true;
            HalfEdgeId h = first;
            for (;;) {
                if (!he_ok(h) || m_.half_edge(h).loop != l ||
                    cycle_items_.size() - begin > m_.half_edge_capacity()) {
                    ok = false;
                    break;
                }
                cycle_items_.push_back(h);
                on_cycle[h.index()] = true;
                const HalfEdgeId n = m_.half_edge(h).next;
                if (!he_ok(n) || m_.half_edge(n).prev != h) {
                    ok = false;
                    break;
                }
                if (n == first) {
                    break;
                }
                if (on_cycle[n.index()]) {
                    ok = false;
                    break;
                }
                h = n;
            }
            const std::size_t length = cycle_items_.size() - begin;
            for (std::size_t i = begin; i < cycle_items_.size(); ++i) {
                on_cycle[cycle_items_[i].index()] = false;
            }
            if (ok && length != loop_members_[l.index()].size()) {
                ok = false;
            }
            if (!ok) {
                cycle_items_.resize(begin);
                bad_loop_[l.index()] = true;
                emit(DiagnosticKind::loop_not_closed, ref(l), {ref(m_.loop(l).face)}, {},
                     "the loop's next/prev chain is not a cycle of its half-edges");
            } else {
                cycle_of_[l.index()] = {static_cast<std::uint32_t>(begin),
                                        static_cast<std::uint32_t>(length)};
            }
        }
    }

    // The half-edges of a loop's cycle, in order; nullopt when it is not a cycle.
    std::optional<std::span<const HalfEdgeId>> cycle(LoopId l) const {
        if (cycle_of_[l.index()].second == 0) {
            return std::nullopt;
        }
        const auto [begin, length] = cycle_of_[l.index()];
        return std::span<const HalfEdgeId>(cycle_items_.data() + begin, length);
    }

    void vertex_gaps() {
        for (const LoopId l : m_.loops()) {
            if (cycle_of_[l.index()].second == 0) {
                continue;
            }
            const std::span<const HalfEdgeId> hs = *cycle(l);
            double worst = 0.0;
            std::vector<EntityRef> related;
            for (std::size_t i = 0; i < hs.size(); ++i) {
                const HalfEdgeId h = hs[i], n = hs[(i + 1) % hs.size()];
                if (bad_edge_[m_.half_edge(h).edge.index()] ||
                    bad_edge_[m_.half_edge(n).edge.index()]) {
                    continue;
                }
                const VertexId a = m_.end_vertex(h), b = m_.start_vertex(n);
                if (a != b) {
                    worst = std::max(worst, (m_.vertex(a).point - m_.vertex(b).point).norm());
                    related.push_back(ref(h));
                    related.push_back(ref(n));
                }
            }
            if (!related.empty()) {
                bad_loop_[l.index()] = true;
                emit(DiagnosticKind::loop_vertex_gap, ref(l), std::move(related), worst,
                     "a half-edge ends at another vertex than the next one starts at");
            }
        }
    }

    void disk_cycles() {
        Buckets<EdgeId> expected;
        {
            std::vector<std::uint32_t> counts(m_.vertex_capacity() + 1, 0);
            for (const EdgeId e : m_.edges()) {
                if (!bad_edge_[e.index()]) {
                    const Edge& ed = m_.edge(e);
                    ++counts[ed.start.index() + 1];
                    if (ed.end != ed.start) {
                        ++counts[ed.end.index() + 1];
                    }
                }
            }
            expected.start_at(std::move(counts));
        }
        for (const EdgeId e : m_.edges()) {
            if (bad_edge_[e.index()]) {
                continue;
            }
            const Edge& ed = m_.edge(e);
            expected.append(ed.start.index(), e);
            if (ed.end != ed.start) {
                expected.append(ed.end.index(), e);
            }
        }
        std::vector<EdgeId> got;
        for (const VertexId v : m_.vertices()) {
            got.clear();
            bool ok = true;
            const EdgeId first = m_.vertex(v).first_edge;
            for (EdgeId e = first; e.valid();) {
                if (!edge_ok(e) || got.size() > m_.edge_capacity()) {
                    ok = false;
                    break;
                }
                const Edge& ed = m_.edge(e);
                if (ed.start != v && ed.end != v) {
                    ok = false;
                    break;
                }
                got.push_back(e);
                e = ed.start == v ? ed.next_at_start : ed.next_at_end;
                if (e == first) {
                    break;
                }
                if (!e.valid()) {
                    ok = false;
                    break;
                }
            }
            std::sort(got.begin(), got.end());
            const std::span<const EdgeId> want = expected[v.index()];
            if (!ok || !std::equal(got.begin(), got.end(), want.begin(), want.end())) {
                emit(DiagnosticKind::disk_cycle_broken, ref(v), {}, {},
                     "the vertex's edge cycle does not list exactly the edges that end there");
            }
        }
    }

    void lists() {
        Buckets<LoopId> loops_of;
        {
            std::vector<std::uint32_t> counts(m_.face_capacity() + 1, 0);
            for (const LoopId l : m_.loops()) {
                if (m_.contains(m_.loop(l).face)) {
                    ++counts[m_.loop(l).face.index() + 1];
                }
            }
            loops_of.start_at(std::move(counts));
        }
        for (const LoopId l : m_.loops()) {
            if (m_.contains(m_.loop(l).face)) {
                loops_of.append(m_.loop(l).face.index(), l);
            }
        }
        std::vector<LoopId> got;
        for (const FaceId f : m_.faces()) {
            got.clear();
            bool ok = true;
            const LoopId first = m_.face(f).first_loop;
            for (LoopId l = first; l.valid();) {
                if (!m_.contains(l) || m_.loop(l).face != f || got.size() > m_.loop_capacity() ||
                    !m_.contains(m_.loop(l).next) || m_.loop(m_.loop(l).next).prev != l) {
                    ok = false;
                    break;
                }
                got.push_back(l);
                l = m_.loop(l).next;
                if (l == first) {
                    break;
                }
            }
            std::sort(got.begin(), got.end());
            const std::span<const LoopId> want = loops_of[f.index()];
            if (!ok || !std::equal(got.begin(), got.end(), want.begin(), want.end())) {
                bad_face_[f.index()] = true;
                emit(DiagnosticKind::list_inconsistent, ref(f), {}, {},
                     "the face's loop list does not hold exactly its loops");
            }
        }
        std::vector<std::vector<FaceId>> faces_of(m_.shell_capacity());
        for (const FaceId f : m_.faces()) {
            if (m_.contains(m_.face(f).shell)) {
                faces_of[m_.face(f).shell.index()].push_back(f);
            }
        }
        std::vector<FaceId> listed;
        for (const ShellId s : m_.shells()) {
            listed.clear();
            bool ok = true;
            const FaceId first = m_.shell(s).first_face;
            for (FaceId f = first; f.valid();) {
                if (!m_.contains(f) || m_.face(f).shell != s ||
                    listed.size() > m_.face_capacity() || !m_.contains(m_.face(f).next) ||
                    m_.face(m_.face(f).next).prev != f) {
                    ok = false;
                    break;
                }
                listed.push_back(f);
                f = m_.face(f).next;
                if (f == first) {
                    break;
                }
            }
            std::sort(listed.begin(), listed.end());
            if (!ok || listed != faces_of[s.index()]) {
                emit(DiagnosticKind::list_inconsistent, ref(s), {}, {},
                     "the shell's face list does not hold exactly its faces");
            }
        }
    }

    // -- geometry ---------------------------------------------------------------------

    // Faces (distinct, sorted) that use an edge through structurally sound half-edges.
    std::vector<FaceId> faces_of_edge(EdgeId e) const {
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

    std::vector<double> samples(const Interval& r) const {
        std::vector<double> t;
        const int n = std::max(opt_.samples_per_edge, 2);
        for (int i = 0; i < n; ++i) {
            t.push_back(r.lo + r.length() * i / (n - 1));
        }
        return t;
    }

    void vertices_on_curves() {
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

    void edges_on_surfaces() {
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

    void pcurves() {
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

    void degenerate_and_short_edges() {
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

    void orientation() {
        for (const EdgeId e : m_.edges()) {
            if (bad_edge_[e.index()]) {
                continue;
            }
            const auto& hs = uses_[e.index()];
            if (hs.size() != 2) {
                continue;
            }
            if (m_.half_edge(hs[0]).forward == m_.half_edge(hs[1]).forward) {
                emit(DiagnosticKind::orientation_inconsistent, ref(e), {ref(hs[0]), ref(hs[1])}, {},
                     "both faces traverse this edge in the same direction");
            }
        }
    }

    void closed_shells() {
        for (const EdgeId e : m_.edges()) {
            if (bad_edge_[e.index()] || m_.edge(e).degenerate) {
                continue;
            }
            std::map<ShellId, int> per_shell;
            for (const HalfEdgeId h : uses_[e.index()]) {
                const LoopId l = m_.half_edge(h).loop;
                if (!m_.contains(l) || !m_.contains(m_.loop(l).face)) {
                    continue;
                }
                ++per_shell[m_.face(m_.loop(l).face).shell];
            }
            for (const auto& [s, n] : per_shell) {
                if (m_.contains(s) && m_.shell(s).closed && n != 2) {
                    std::ostringstream msg;
                    msg << "edge of a closed shell used by " << n << " half-edge"
                        << (n == 1 ? "" : "s") << " (needs 2)";
                    emit(DiagnosticKind::shell_not_closed, ref(e), {ref(s)}, {}, msg.str());
                }
            }
        }
    }

    void uv_rules() {
        for (const FaceId f : m_.faces()) {
            if (bad_face_[f.index()]) {
                continue;
            }
            bool usable = true;  // every loop images to a closed, simple polygon
            bool any_edge_loop = false;
            struct Info {
                LoopId loop;
                double area;
            };
            std::vector<Info> infos;
            std::vector<UvLoop> images;  // of the edge loops, for the area
            for (const LoopId l : face_loops(m_, f)) {
                if (!m_.loop(l).first.valid()) {
                    continue;
                }
                any_edge_loop = true;
                if (!cycle(l) || bad_loop_[l.index()]) {
                    usable = false;
                    continue;
                }
                std::optional<UvLoop> uv;
                try {
                    if (opt_.loop_image) {
                        uv = opt_.loop_image(m_, l);
                    }
                    if (!uv) {
                        uv = uv_loop(m_, l, tol_);
                    }
                } catch (const std::exception&) {
                    uv.reset();
                }
                if (!uv) {
                    usable = false;
                    continue;
                }
                if (!uv->through_pole && !uv->across_closure) {
                    // Where two pieces meet, their images may miss each other by what the
                    // vertex's tolerance allows and so cross there: not the loop crossing.
                    const Surface& surface = m_.face_surface(f);
                    std::vector<std::pair<Point3, double>> corners;
                    for (const HalfEdgeId h : uv->pieces) {
                        const VertexId v = m_.start_vertex(h);
                        if (m_.contains(v)) {
                            corners.emplace_back(m_.vertex(v).point,
                                                 std::max(tol_.linear(), m_.vertex(v).tolerance));
                        }
                    }
                    const auto at_corner = [&](const Point2& x) {
                        const Point3 p = point(surface, x.x(), x.y());
                        return std::any_of(corners.begin(), corners.end(), [&](const auto& c) {
                            return (p - c.first).norm() <= c.second;
                        });
                    };
                    if (const auto x =
                            first_self_intersection(uv->points, uv->closed, tol_, at_corner)) {
                        auto piece_of = [&](std::size_t seg) {
                            const auto it = std::upper_bound(uv->piece_start.begin(),
                                                             uv->piece_start.end(), seg);
                            const std::size_t k =
                                static_cast<std::size_t>(it - uv->piece_start.begin()) - 1;
                            return uv->pieces[std::min(k, uv->pieces.size() - 1)];
                        };
                        emit(DiagnosticKind::loop_self_intersection, ref(l),
                             {ref(f), ref(piece_of(x->first)), ref(piece_of(x->second))}, {},
                             "the loop crosses itself in the face's (u, v) domain");
                        usable = false;
                        continue;
                    }
                }
                if (!uv->closed || uv->through_pole) {
                    usable = false;
                    continue;
                }
                const double sign = m_.face(f).same_sense ? 1.0 : -1.0;
                infos.push_back({l, sign * signed_area(uv->points)});
                images.push_back(std::move(*uv));
            }
            if (!usable || !any_edge_loop || infos.empty()) {
                continue;
            }
            // The outer loop: the declared one, or the largest when none or several are.
            std::size_t outer = infos.size();
            std::size_t declared = 0;
            for (std::size_t i = 0; i < infos.size(); ++i) {
                if (m_.loop(infos[i].loop).outer) {
                    ++declared;
                    outer = i;
                }
            }
            if (declared != 1) {
                outer = 0;
                for (std::size_t i = 1; i < infos.size(); ++i) {
                    if (std::abs(infos[i].area) > std::abs(infos[outer].area)) {
                        outer = i;
                    }
                }
            }
            bool oriented = true;
            for (std::size_t i = 0; i < infos.size(); ++i) {
                if (seam_only_loop(m_, infos[i].loop)) {
                    continue;  // runs either way round for the same face
                }
                const bool want_positive = i == outer;
                const bool positive = infos[i].area > 0.0;
                const bool negative = infos[i].area < 0.0;
                if ((want_positive && negative) || (!want_positive && positive)) {
                    oriented = false;
                    emit(DiagnosticKind::loop_orientation, ref(infos[i].loop), {ref(f)},
                         std::abs(infos[i].area),
                         want_positive ? "outer loop runs clockwise about the face normal"
                                       : "inner loop runs counter-clockwise about the face normal");
                }
            }
            if (!oriented) {
                continue;
            }
            // Zero area: thinner than the linear tolerance on average, A <= tol * perimeter.
            double perimeter = 0.0;
            for (const LoopId l : face_loops(m_, f)) {
                const std::vector<Point3> pts = loop_points(m_, l);
                for (std::size_t i = 0; i < pts.size(); ++i) {
                    perimeter += (pts[(i + 1) % pts.size()] - pts[i]).norm();
                }
            }
            const double limit = tol_.linear() * perimeter;
            std::optional<double> area;
            if (opt_.face_area) {
                area = opt_.face_area(m_, f);
            }
            if (!area) {
                try {
                    // Almost every face is far above the limit, which two coarse rules
                    // settle; the others get the full rule, which also gives the value.
                    const AreaEstimate screen = face_area_estimate(m_, f, images);
                    if (std::abs(screen.area) - limit > kAreaScreeningMargin * screen.error) {
                        continue;
                    }
                    area = face_area(m_, f, images);
                } catch (const std::exception&) {
                    area.reset();
                }
            }
            if (!area) {
                continue;
            }
            if (std::abs(*area) <= limit) {
                emit(DiagnosticKind::zero_area_face, ref(f), {}, std::abs(*area),
                     "face area is below the linear tolerance times its perimeter");
            }
        }
    }

    void shells_inverted() {
        if (!opt_.shell_volume) {
            return;
        }
        for (const ShellId s : m_.shells()) {
            if (!m_.shell(s).closed) {
                continue;
            }
            const std::optional<double> vol = opt_.shell_volume(m_, s);
            if (!vol) {
                continue;
            }
            const bool want_positive = !m_.shell(s).is_void;
            if ((want_positive && *vol < 0.0) || (!want_positive && *vol > 0.0)) {
                emit(DiagnosticKind::inverted_shell, ref(s), {}, std::abs(*vol),
                     want_positive ? "outer shell encloses negative volume (faces point in)"
                                   : "void shell encloses positive volume (faces point out)");
            }
        }
    }

    void nurbs() {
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
                emit(DiagnosticKind::degenerate_nurbs, ref(c), std::move(users),
                     slowest * r.length(), "B-spline curve has a zero derivative");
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

    const Model& m_;
    Tolerance tol_;
    const CheckOptions& opt_;
    std::vector<Diagnostic> out_;
    // Bytes, not std::vector<bool>: these are read in every inner loop of the structural
    // rules, and a bit vector's proxy access did not inline there.
    std::vector<std::uint8_t> bad_he_, bad_edge_, bad_loop_, bad_face_;
    Buckets<HalfEdgeId> uses_, loop_members_;
    // Every loop's cycle, one flat array: (begin, length) per loop; length 0 when the loop
    // is not a cycle (a cycle has at least one half-edge).
    std::vector<HalfEdgeId> cycle_items_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> cycle_of_;
    std::vector<std::pair<EdgeId, FaceId>> off_surface_;
};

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

std::vector<Diagnostic> check(const Model& model, const Tolerance& tol,
                              const CheckOptions& options) {
    return Checker(model, tol, options).run(options.geometry);
}

std::vector<Diagnostic> check_structure(const Model& model) {
    if (structure_is_sound(model)) {
        return {};
    }
    const CheckOptions options;
    return Checker(model, Tolerance{}, options).run(false);
}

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
