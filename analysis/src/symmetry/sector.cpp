// Cutting one sector out of a cyclic solid (docs/sector.md): two half-planes through the
// axis, each crossing only faces whose cut curve is a meridian with a closed form, the
// crossed faces split along those meridians with the kernel's Euler operations, the faces
// outside the wedge removed and the two sections closed by planar faces.
//
// Longer than the other sources because the Cutter is one class: its steps (edges split,
// chords, faces split, holes given to their pieces, caps) share the model and the maps it
// holds. What a half-plane cuts from a surface is in sector_meridians.cpp; where to cut, in
// sector_plan.cpp.

#include "brepscope/analysis/sector.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"

#include "sector_internal.hpp"

namespace brepscope::analysis {

using topology::CurveId;
using topology::EdgeId;
using topology::FaceId;
using topology::HalfEdgeId;
using topology::LoopId;
using topology::Model;
using topology::ShellId;
using topology::SolidId;
using topology::SurfaceId;
using topology::VertexId;

using namespace sector;

namespace {

// Below this cosine between the meridian and the face boundary the half-plane grazes the
// face there, and which side is inside cannot be told reliably.
constexpr double kGrazingCosine = 1e-6;
// Points per edge for the angular classification of faces and loops and for the cut faces'
// polygons.
constexpr int kEdgeSamples = 8;

std::string step_name(const Model& m, FaceId f) {
    const auto id = m.source_id(topology::ref(f));
    return id ? "#" + std::to_string(*id) : "face " + std::to_string(f.value());
}

// The outward unit normal of a face at a point of it: the surface normal, or its opposite
// when `along` (the face's side as its loops read, measures::FaceSides) says so.
Vector3 face_normal(const Model& m, FaceId f, const Point3& p, bool along, const Tolerance& tol) {
    const Surface& s = m.face_surface(f);
    const SurfaceProjection pr = project(s, p, tol);
    const auto n = unit_normal(s, pr.u, pr.v, tol);
    if (!n)
        refuse("no normal on " + step_name(m, f) + " where the half-plane crosses it", {f});
    return along ? *n : Vector3(-*n);
}

Vector3 leaving_tangent(const Model& m, HalfEdgeId h) {
    const topology::HalfEdge& he = m.half_edge(h);
    const topology::Edge& ed = m.edge(he.edge);
    const Vector3 d1 = derivatives(m.curve(ed.curve), m.start_parameter(h)).d1;
    return he.forward == ed.same_sense ? d1 : Vector3(-d1);
}

// An end of a chord: a vertex on the face's boundary, or the point where the meridian meets
// the axis.
struct ChordEnd {
    VertexId vertex;
    double s = 0.0;
    /// The half-edge of the face leaving `vertex` where the chord meets the boundary: the
    /// one to split at when the loop passes the vertex twice (a seam the cut crosses).
    HalfEdgeId leaving;
};

struct Chord {
    FaceId origin;
    ChordEnd a, b;
    Meridian meridian;
};

void edge_points(const Model& m, EdgeId e, std::vector<Point3>& out, int n, bool forward = true) {
    const topology::Edge& ed = m.edge(e);
    if (ed.degenerate || !ed.curve.valid()) {
        out.push_back(m.vertex(ed.start).point);
        return;
    }
    for (int i = 0; i <= n; ++i) {
        double w = static_cast<double>(i) / n;
        if (forward != ed.same_sense)
            w = 1.0 - w;
        out.push_back(point(m.curve(ed.curve), ed.range.lo + w * (ed.range.hi - ed.range.lo)));
    }
}

class Cutter {
  public:
    Cutter(Model& m, SolidId solid, const Axis& axis, const Wedge& w, const Tolerance& tol)
        : m_(m), solid_(solid), frame_(AxisFrame::about(axis)), wedge_(w), tol_(tol) {
        const std::vector<FaceId> faces(m_.faces().begin(), m_.faces().end());
        const measures::FaceSides sides(m_, tol_);
        along_.assign(m_.face_capacity(), 1);
        for (const FaceId f : faces) {
            origin_at(f) = f;
            along_[f.index()] = sides.along_surface_normal(m_, f) ? 1 : 0;
            // A face written with FACE_BOUNDs only (no FACE_OUTER_BOUND) and several loops:
            // the cut splits along its outer loop, which the geometry tells.
            if (!topology::outer_loop(m_, f))
                if (const auto outer = topology::geometric_outer_loop(m_, f, tol_))
                    m_.set_loop_outer(*outer, true);
        }
    }

    void cut(int k) {
        const HalfPlane h(frame_, k == 0 ? wedge_.start : wedge_.start + wedge_.span);
        const ShellId shell = m_.solid(solid_).first_shell;
        const std::vector<FaceId> faces = topology::shell_faces(m_, shell);
        std::vector<EdgeId> edges;
        for (const FaceId f : faces)
            for (const EdgeId e : topology::face_edges(m_, f))
                edges.push_back(e);
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());

        // 1. Split every edge the half-plane crosses at the crossing.
        std::vector<char> crossing(m_.vertex_capacity(), 0);
        for (const EdgeId e : edges) {
            if (on_cut(e))
                continue;
            const std::vector<FaceId> ef = topology::edge_faces(m_, e);
            if (!std::all_of(ef.begin(), ef.end(), [&](FaceId f) { return cuttable(f); }))
                continue;  // clear_cut_start keeps the half-planes off these faces
            std::vector<double> ts = edge_crossings(m_, e, h, tol_, ef);
            if (ts.empty())
                continue;
            const bool same = m_.edge(e).same_sense;
            std::sort(ts.begin(), ts.end(),
                      [same](double a, double b) { return same ? a < b : a > b; });
            EdgeId piece = e;
            for (const double t : ts) {
                const topology::SplitEdge se = m_.split_edge(piece, t);
                crossing.resize(m_.vertex_capacity(), 0);
                crossing[se.vertex.index()] = 1;
                piece = se.edge;
            }
        }
        crossing.resize(m_.vertex_capacity(), 0);

        // 2. The chords of each face, read from the faces before any is split.
        std::vector<Chord> chords;
        for (const FaceId f : faces)
            face_chords(f, h, crossing, chords);

        // 3. Each chord becomes an edge: a face split, two loops joined, or a spur to the axis.
        for (const Chord& c : chords)
            apply(c, k);
    }

    // After both cuts: holes to the piece that holds them, the faces outside removed, the two
    // sections closed.
    void finish(Sector& out) {
        const ShellId shell = m_.solid(solid_).first_shell;
        redistribute_holes(shell);
        std::vector<FaceId> remove;
        std::set<FaceId> kept;  // input faces with a piece inside
        const std::vector<FaceId> faces = topology::shell_faces(m_, shell);
        for (const FaceId f : faces) {
            const FaceId o = origin_at(f);
            if (inside(face_samples(f), step_name(m_, o), o))
                kept.insert(o);
            else
                remove.push_back(f);
        }
        for (const FaceId o : kept)
            ++(touched_.count(o) ? out.faces_crossed : out.faces_inside);
        if (remove.size() == faces.size())
            refuse("nothing of the solid lies inside the wedge");
        for (const FaceId f : remove)
            m_.remove_face(f);
        m_.remove_wire_edges();
        const std::vector<EdgeId> axis_edges = make_axis_edges();
        for (int k = 0; k < 2; ++k)
            cap(k, shell, axis_edges, out);
    }

  private:
    FaceId& origin_at(FaceId f) {
        if (origin_.size() <= f.index())
            origin_.resize(m_.face_capacity());
        return origin_[f.index()];
    }
    bool cuttable(FaceId f) {
        const SurfaceId s = m_.face(f).surface;
        if (cuttable_.size() <= s.index())
            cuttable_.resize(m_.surface_count(), -1);
        if (cuttable_[s.index()] < 0)
            cuttable_[s.index()] = cuttable_surface(m_.surface(s), frame_.axis, tol_) ? 1 : 0;
        return cuttable_[s.index()] == 1;
    }

    void face_chords(FaceId f, const HalfPlane& h, const std::vector<char>& crossing,
                     std::vector<Chord>& chords) {
        struct Entry {
            double s;
            bool enter;
            VertexId v;
            HalfEdgeId h;
        };
        std::vector<Entry> entries;
        std::optional<Meridian> mer;
        const std::string name = step_name(m_, origin_at(f));
        for (const LoopId l : topology::face_loops(m_, f)) {
            if (!m_.loop(l).first.valid())
                continue;
            for (const HalfEdgeId he : topology::loop_half_edges(m_, l)) {
                const VertexId v = m_.start_vertex(he);
                if (!crossing[v.index()])
                    continue;
                const Point3 p = m_.vertex(v).point;
                if (!mer)
                    mer = meridian_of(m_.face_surface(f), frame_, h, p, tol_, name);
                const double s = mer->parameter(p);
                // Which side is inside is the loops' (an exporter may write same_sense
                // against them, as a revolved rim of a KiCad part does).
                const bool along = along_.at(origin_at(f).index());
                const Vector3 inward =
                    face_normal(m_, f, p, along, tol_).cross(leaving_tangent(m_, he));
                const Vector3 md = mer->direction(s);
                const double c = md.normalized().dot(inward.normalized());
                if (!(std::abs(c) > kGrazingCosine))
                    refuse("the half-plane grazes " + name + " where it meets its boundary",
                           {origin_at(f)});
                entries.push_back({s, c > 0.0, v, he});
            }
        }
        if (entries.empty()) {
            // A face all round the axis meets every half-plane; one whose boundary the
            // half-plane misses (a full sphere, a band bounded by seams only) is not cut.
            bool wraps = false;
            for (const EdgeId e : topology::face_edges(m_, f))
                wraps = wraps || (topology::is_seam(m_, e) && meridional(e));
            if (wraps && cuttable(f) && !std::holds_alternative<Plane>(m_.face_surface(f)))
                refuse("the half-plane crosses " + name + " without meeting its boundary",
                       {origin_at(f)});
            return;
        }
        touched_.insert(origin_at(f));
        std::sort(entries.begin(), entries.end(),
                  [](const Entry& a, const Entry& b) { return a.s < b.s; });
        auto chord = [&](ChordEnd a, ChordEnd b) { chords.push_back({origin_at(f), a, b, *mer}); };
        auto alternation = [&] {
            refuse("the half-plane's crossings of " + name +
                       " do not alternate between entering and leaving it",
                   {origin_at(f)});
        };
        const std::size_t n = entries.size();
        if (mer->periodic) {
            std::size_t j = 0;
            while (j < n && !entries[j].enter)
                ++j;
            if (j == n || n % 2 != 0)
                alternation();
            for (std::size_t i = 0; i < n; i += 2) {
                const Entry& a = entries[(j + i) % n];
                const Entry& b = entries[(j + i + 1) % n];
                if (!a.enter || b.enter)
                    alternation();
                // The meridian circle from a crossing round to itself (a seam's two uses).
                const double sb = b.s < a.s || (a.v == b.v) ? b.s + kTwoPi : b.s;
                chord({a.v, a.s, a.h}, {b.v, sb, b.h});
            }
            return;
        }
        std::size_t i = 0;
        if (!entries[0].enter) {
            if (!mer->axis_lo)
                alternation();
            chord({VertexId(), *mer->axis_lo, {}}, {entries[0].v, entries[0].s, entries[0].h});
            i = 1;
        }
        for (; i < n; i += 2) {
            if (!entries[i].enter)
                alternation();
            if (i + 1 < n) {
                if (entries[i + 1].enter)
                    alternation();
                chord({entries[i].v, entries[i].s, entries[i].h},
                      {entries[i + 1].v, entries[i + 1].s, entries[i + 1].h});
            } else {
                if (!mer->axis_hi)
                    alternation();
                chord({entries[i].v, entries[i].s, entries[i].h}, {VertexId(), *mer->axis_hi, {}});
            }
        }
    }

    // The half-edge leaving `v` in a face descended from `origin` (and, when `other` is
    // valid, whose face also has a half-edge leaving `other`).
    std::pair<HalfEdgeId, HalfEdgeId> leaving(VertexId v, FaceId origin, VertexId other) {
        for (const EdgeId e : topology::vertex_edges(m_, v)) {
            for (const HalfEdgeId h : topology::edge_half_edges(m_, e)) {
                if (m_.start_vertex(h) != v)
                    continue;
                const FaceId f = topology::face_of(m_, h);
                if (origin_at(f) != origin)
                    continue;
                if (!other.valid())
                    return {h, HalfEdgeId()};
                for (const LoopId l : topology::face_loops(m_, f)) {
                    if (!m_.loop(l).first.valid())
                        continue;
                    for (const HalfEdgeId g : topology::loop_half_edges(m_, l))
                        if (m_.start_vertex(g) == other)
                            return {h, g};
                }
            }
        }
        return {};
    }

    // Whether an edge lies in one half-plane through the axis: a seam where a face closes
    // round the axis (a torus's other seam, a coaxial circle, does not).
    bool meridional(EdgeId e) const {
        std::vector<Point3> pts;
        edge_points(m_, e, pts, kEdgeSamples);
        return common_angle(pts, frame_, tol_).has_value();
    }

    // A pole or apex of face `f` at `p`, where the cut reaches the axis: a vertex of its
    // boundary (its degenerate edge there, if any, split where the cut meets it, so that each
    // piece keeps the part of it on its side), with the half-edge the cut arrives before; or
    // a vertex loop, removed, whose vertex a spur is to end at (no half-edge).
    struct Pole {
        VertexId vertex;
        HalfEdgeId leaving;
    };
    std::optional<Pole> pole_on_cut(FaceId f, const Point3& p, const Chord& c, double sa, double sb,
                                    const std::string& name) {
        for (const LoopId l : topology::face_loops(m_, f)) {
            const VertexId lv = m_.loop(l).vertex;
            if (lv.valid()) {
                if (tol_.same_point(m_.vertex(lv).point, p)) {
                    m_.remove_vertex_loop(l);
                    return Pole{lv, HalfEdgeId()};
                }
                continue;
            }
            if (!m_.loop(l).first.valid())
                continue;
            std::optional<VertexId> at;
            HalfEdgeId plain, degenerate;
            for (const HalfEdgeId g : topology::loop_half_edges(m_, l)) {
                const VertexId v = m_.start_vertex(g);
                if (!tol_.same_point(m_.vertex(v).point, p))
                    continue;
                at = v;
                (m_.edge(m_.half_edge(g).edge).degenerate ? degenerate : plain) = g;
            }
            if (!at)
                continue;
            if (!degenerate.valid())
                return Pole{*at, plain};
            // Where along the pole's edge the cut arrives: its p-curve's u at the meridian's.
            const topology::HalfEdge dh = m_.half_edge(degenerate);
            if (!dh.pcurve.valid())
                refuse("the pole edge of " + name + " has no p-curve to split it by", {c.origin});
            const Surface& s = m_.face_surface(f);
            const double u_cut = project(s, c.meridian.at(0.5 * (sa + sb)), tol_).u;
            const double period = is_u_periodic(s) ? u_period(s) : kTwoPi;
            const topology::PCurve& pc = m_.pcurve(dh.pcurve);
            const Interval range = m_.edge(dh.edge).range;
            auto off = [&](double t) {
                double d = std::fmod(point(pc, t).x() - u_cut, period);
                if (d > 0.5 * period)
                    d -= period;
                if (d < -0.5 * period)
                    d += period;
                return d;
            };
            // A jump of the wrapped difference across half a period is no root.
            const std::vector<double> roots = sign_changes(
                off, range.lo, range.hi, tol_,
                [&](double f0, double f1) { return std::abs(f0 - f1) < 0.5 * period; });
            const std::optional<double> t_cut =
                roots.empty() ? std::nullopt : std::optional<double>(roots.front());
            if (!t_cut || tol_.same_parameter(*t_cut, range.lo) ||
                tol_.same_parameter(*t_cut, range.hi))
                refuse("the cut meets the pole of " + name + " at an end of its pole edge",
                       {c.origin});
            const topology::SplitEdge se = m_.split_edge(dh.edge, *t_cut);
            HalfEdgeId second = degenerate;
            if (dh.forward)
                for (const HalfEdgeId g : topology::edge_half_edges(m_, se.edge))
                    if (m_.half_edge(g).loop == l)
                        second = g;
            return Pole{*at, second};
        }
        return std::nullopt;
    }

    bool usable(HalfEdgeId h, VertexId v, FaceId origin) {
        return h.valid() && m_.contains(h) && m_.start_vertex(h) == v &&
               origin_at(topology::face_of(m_, h)) == origin;
    }

    VertexId axis_vertex(const Point3& p) const {
        for (const auto& [q, v] : axis_vertices_)
            if (tol_.same_point(p, q))
                return v;
        return VertexId();
    }

    void apply(const Chord& c, int k) {
        const std::string name = step_name(m_, c.origin);
        ChordEnd a = c.a, b = c.b;
        if (!a.vertex.valid())
            std::swap(a, b);  // the axis end, if any, is b
        if (!b.vertex.valid()) {
            const Point3 p = c.meridian.at(b.s);
            b.vertex = axis_vertex(p);
            if (!b.vertex.valid()) {
                HalfEdgeId ha = leaving(a.vertex, c.origin, VertexId()).first;
                if (usable(a.leaving, a.vertex, c.origin))
                    ha = a.leaving;
                if (!ha.valid())
                    refuse("the cut lost its way on " + name, {c.origin});
                const FaceId f = topology::face_of(m_, ha);
                VertexId tip;
                if (const auto pole = pole_on_cut(f, p, c, a.s, b.s, name)) {
                    if (pole->leaving.valid()) {  // on the boundary: a chord to it
                        b.vertex = pole->vertex;
                        b.leaving = pole->leaving;
                        axis_vertices_.push_back({p, pole->vertex});
                    } else {
                        tip = pole->vertex;  // a vertex loop, now removed
                    }
                }
                if (!b.vertex.valid()) {
                    const CurveId curve = m_.add_curve(c.meridian.curve);
                    const bool up = a.s < b.s;
                    const Interval range = up ? Interval{a.s, b.s} : Interval{b.s, a.s};
                    const topology::SplitEdge sp = m_.add_spur(ha, curve, range, up, tol_, tip);
                    axis_vertices_.push_back({p, sp.vertex});
                    chord_edge(k, sp.edge);
                    return;
                }
            }
        }
        auto [ha, hb] = leaving(a.vertex, c.origin, b.vertex);
        // The half-edges where the chord met the boundary, when still those of one face
        // descended from the crossed one (earlier chords of this cut may have split it).
        if (usable(a.leaving, a.vertex, c.origin) && usable(b.leaving, b.vertex, c.origin) &&
            topology::face_of(m_, a.leaving) == topology::face_of(m_, b.leaving)) {
            ha = a.leaving;
            hb = b.leaving;
        }
        if (!ha.valid() || !hb.valid() || ha == hb)
            refuse("the cut's ends on " + name + " do not lie on one face", {c.origin});
        const CurveId curve = m_.add_curve(c.meridian.curve);
        const bool up = a.s < b.s;
        const Interval range = up ? Interval{a.s, b.s} : Interval{b.s, a.s};
        const LoopId la = m_.half_edge(ha).loop, lb = m_.half_edge(hb).loop;
        if (la != lb) {
            chord_edge(k, m_.join_loops(ha, hb, curve, range, up, tol_));
            return;
        }
        if (!m_.loop(la).outer)
            refuse("the half-plane cuts a piece off " + name + " between two points of one hole",
                   {c.origin});
        const topology::SplitFace sf = m_.split_face(ha, hb, curve, range, up, tol_);
        origin_at(sf.face) = c.origin;
        chord_edge(k, sf.edge);
    }

    void chord_edge(int k, EdgeId e) {
        auto& v = chord_edges_[k];
        v.insert(std::upper_bound(v.begin(), v.end(), e), e);
    }
    bool on_cut(EdgeId e) const {
        for (const auto& v : chord_edges_)
            if (std::binary_search(v.begin(), v.end(), e))
                return true;
        return false;
    }

    // Samples of a face's or loop's boundary off the cut half-planes.
    std::vector<Point3> loop_samples(LoopId l) const {
        std::vector<Point3> out;
        if (m_.loop(l).vertex.valid()) {
            out.push_back(m_.vertex(m_.loop(l).vertex).point);
            return out;
        }
        for (const HalfEdgeId h : topology::loop_half_edges(m_, l)) {
            const EdgeId e = m_.half_edge(h).edge;
            if (!on_cut(e))
                edge_points(m_, e, out, kEdgeSamples);
        }
        return out;
    }
    std::vector<Point3> face_samples(FaceId f) const {
        std::vector<Point3> out;
        for (const LoopId l : topology::face_loops(m_, f)) {
            std::vector<Point3> s = loop_samples(l);
            out.insert(out.end(), s.begin(), s.end());
        }
        return out;
    }

    // Whether the samples lie inside the wedge, read at the one farthest from both cuts.
    bool inside(const std::vector<Point3>& samples, const std::string& name, FaceId origin) const {
        double best = -1.0;
        bool in = false;
        const double c0 = wedge_.start, c1 = wedge_.start + wedge_.span;
        for (const Point3& p : samples) {
            const double r = frame_.radius(p);
            if (tol_.is_zero(r))
                continue;
            const double phi = frame_.polar_angle(p);
            const double clearance =
                r * std::min(std::abs(wrap_pm(phi - c0)), std::abs(wrap_pm(phi - c1)));
            if (clearance > best) {
                best = clearance;
                in = wrap(phi - c0) < wedge_.span;
            }
        }
        if (!(best > 10.0 * tol_.linear()))
            refuse("cannot tell which side of the cut " + name + " lies on", {origin});
        return in;
    }

    void redistribute_holes(ShellId shell) {
        std::map<FaceId, std::vector<FaceId>> by_origin;
        for (const FaceId f : topology::shell_faces(m_, shell))
            by_origin[origin_at(f)].push_back(f);
        for (const auto& [origin, pieces] : by_origin) {
            if (pieces.size() < 2)
                continue;
            const std::string name = step_name(m_, origin);
            std::vector<char> piece_in;
            for (const FaceId p : pieces) {
                std::vector<Point3> outer;
                if (const auto ol = topology::outer_loop(m_, p))
                    outer = loop_samples(*ol);
                piece_in.push_back(inside(outer, name, origin));
            }
            for (const FaceId p : pieces) {
                for (const LoopId l : topology::inner_loops(m_, p)) {
                    const std::vector<Point3> s = loop_samples(l);
                    const bool in = inside(s, name, origin);
                    std::vector<FaceId> targets;
                    for (std::size_t i = 0; i < pieces.size(); ++i)
                        if (static_cast<bool>(piece_in[i]) == in)
                            targets.push_back(pieces[i]);
                    if (targets.empty())
                        refuse("a hole of " + name + " lies in no piece of it", {origin});
                    FaceId to = targets.front();
                    if (targets.size() > 1)
                        to = containing_piece(targets, s.front()).value_or(to);
                    if (to != p)
                        m_.move_loop(l, to);
                }
            }
        }
    }

    // The piece whose outer loop's (u, v) polygon holds the point.
    std::optional<FaceId> containing_piece(const std::vector<FaceId>& pieces,
                                           const Point3& q) const {
        for (const FaceId f : pieces) {
            const auto ol = topology::outer_loop(m_, f);
            if (!ol)
                continue;
            const auto uv = topology::uv_loop(m_, *ol, tol_);
            if (!uv || uv->points.size() < 3)
                continue;
            const Surface& s = m_.face_surface(f);
            const SurfaceProjection pr = project(s, q, tol_);
            double u = pr.u;
            if (is_u_periodic(s)) {
                double umin = uv->points.front().x();
                for (const Point2& p : uv->points)
                    umin = std::min(umin, p.x());
                const double per = u_period(s);
                u = umin + std::fmod(std::fmod(u - umin, per) + per, per);
            }
            bool odd = false;
            const auto& pts = uv->points;
            for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
                if ((pts[i].y() > pr.v) != (pts[j].y() > pr.v) &&
                    u < (pts[j].x() - pts[i].x()) * (pr.v - pts[i].y()) /
                                (pts[j].y() - pts[i].y()) +
                            pts[i].x())
                    odd = !odd;
            }
            if (odd)
                return f;
        }
        return std::nullopt;
    }

    // The segments of the axis inside the material, between the axis vertices in height order.
    std::vector<EdgeId> make_axis_edges() {
        std::vector<std::pair<double, VertexId>> on_axis;
        for (const auto& [p, v] : axis_vertices_)
            if (m_.contains(v))
                on_axis.push_back({frame_.height(p), v});
        std::sort(on_axis.begin(), on_axis.end());
        if (on_axis.size() % 2 != 0)
            refuse("the axis enters the material and does not leave it (" +
                   std::to_string(on_axis.size()) + " crossings)");
        std::vector<EdgeId> out;
        if (on_axis.empty())
            return out;
        const CurveId line = m_.add_curve(Line(frame_.axis.origin, frame_.axis.direction));
        for (std::size_t i = 0; i + 1 < on_axis.size(); i += 2)
            out.push_back(m_.add_edge(on_axis[i].second, on_axis[i + 1].second, line,
                                      {on_axis[i].first, on_axis[i + 1].first}, true));
        return out;
    }

    struct CapCoedge {
        EdgeId edge;
        bool forward = true;
        VertexId from, to;
    };

    void cap(int k, ShellId shell, const std::vector<EdgeId>& axis_edges, Sector& out) {
        const HalfPlane h(frame_, k == 0 ? wedge_.start : wedge_.start + wedge_.span);
        std::vector<CapCoedge> co;
        for (const EdgeId e : chord_edges_[k]) {
            if (!m_.contains(e))
                continue;
            const std::vector<HalfEdgeId> uses = topology::edge_half_edges(m_, e);
            if (uses.size() != 1)
                refuse("a cut edge is used " + std::to_string(uses.size()) +
                       " times after the faces outside were removed");
            const bool fwd = !m_.half_edge(uses[0]).forward;
            const topology::Edge& ed = m_.edge(e);
            co.push_back({e, fwd, fwd ? ed.start : ed.end, fwd ? ed.end : ed.start});
        }
        std::vector<char> used(co.size(), 0), axis_used(axis_edges.size(), 0);
        std::vector<std::vector<CapCoedge>> loops;
        for (std::size_t first = 0; first < co.size(); ++first) {
            if (used[first])
                continue;
            std::vector<CapCoedge> loop{co[first]};
            used[first] = 1;
            VertexId at = co[first].to;
            for (std::size_t guard = 0; at != co[first].from; ++guard) {
                if (guard > co.size() + axis_edges.size())
                    refuse("the section on a cut half-plane does not close");
                bool found = false;
                for (std::size_t i = 0; i < co.size() && !found; ++i) {
                    if (!used[i] && co[i].from == at) {
                        used[i] = 1;
                        loop.push_back(co[i]);
                        at = co[i].to;
                        found = true;
                    }
                }
                for (std::size_t i = 0; i < axis_edges.size() && !found; ++i) {
                    const topology::Edge& ed = m_.edge(axis_edges[i]);
                    if (axis_used[i] || (ed.start != at && ed.end != at))
                        continue;
                    axis_used[i] = 1;
                    const bool fwd = ed.start == at;
                    loop.push_back({axis_edges[i], fwd, at, fwd ? ed.end : ed.start});
                    at = loop.back().to;
                    found = true;
                }
                if (!found)
                    refuse("the section on a cut half-plane does not close");
            }
            loops.push_back(std::move(loop));
        }
        for (std::size_t i = 0; i < axis_edges.size(); ++i)
            if (!axis_used[i])
                refuse("an axis segment inside the material bounds no section");

        // Polygons in the half-plane (x along er, y along the axis) and which are outer: the
        // cut face at the start faces -et, which is er × d, so its outer loops turn
        // counter-clockwise in (er, d); the one at the end faces +et, clockwise.
        std::vector<std::vector<Point2>> poly(loops.size());
        std::vector<double> area(loops.size());
        for (std::size_t i = 0; i < loops.size(); ++i) {
            std::vector<Point3> pts;
            for (const CapCoedge& c : loops[i]) {
                edge_points(m_, c.edge, pts, kEdgeSamples, c.forward);
                pts.pop_back();
            }
            for (const Point3& p : pts)
                poly[i].push_back({h.reach(p), (p - h.origin).dot(h.d)});
            area[i] = topology::signed_area(poly[i]);
        }
        const double outer_sign = k == 0 ? 1.0 : -1.0;
        const SurfaceId plane = m_.add_surface(Plane(Frame(h.origin, h.er.cross(h.d), h.er)));
        std::vector<std::size_t> outers;
        for (std::size_t i = 0; i < loops.size(); ++i)
            if (area[i] * outer_sign > 0.0)
                outers.push_back(i);
        std::vector<std::vector<std::size_t>> holes(outers.size());
        for (std::size_t i = 0; i < loops.size(); ++i) {
            if (area[i] * outer_sign > 0.0)
                continue;
            std::optional<std::size_t> best;
            for (std::size_t o = 0; o < outers.size(); ++o) {
                if (contains(poly[outers[o]], poly[i].front()) &&
                    (!best || std::abs(area[outers[o]]) < std::abs(area[outers[*best]])))
                    best = o;
            }
            if (!best)
                refuse("a hole of the section on a cut half-plane lies in no region of it");
            holes[*best].push_back(i);
        }
        auto spec = [&](std::size_t i, bool outer) {
            topology::LoopSpec ls;
            ls.outer = outer;
            for (const CapCoedge& c : loops[i])
                ls.coedges.push_back({c.edge, c.forward, std::nullopt});
            return ls;
        };
        for (std::size_t o = 0; o < outers.size(); ++o) {
            std::vector<topology::LoopSpec> specs{spec(outers[o], true)};
            for (const std::size_t i : holes[o])
                specs.push_back(spec(i, false));
            out.cut_faces[k].push_back(
                topology::add_face_from_loops(m_, shell, plane, k == 0, specs, tol_));
        }
    }

    static bool contains(const std::vector<Point2>& poly, const Point2& q) {
        bool odd = false;
        for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
            if ((poly[i].y() > q.y()) != (poly[j].y() > q.y()) &&
                q.x() < (poly[j].x() - poly[i].x()) * (q.y() - poly[i].y()) /
                                (poly[j].y() - poly[i].y()) +
                            poly[i].x())
                odd = !odd;
        }
        return odd;
    }

    Model& m_;
    SolidId solid_;
    AxisFrame frame_;
    Wedge wedge_;
    Tolerance tol_;
    std::vector<FaceId> origin_;
    std::vector<signed char> cuttable_;
    std::vector<char> along_;  ///< by input face: its outward normal along Su x Sv
    std::array<std::vector<EdgeId>, 2> chord_edges_;
    std::vector<std::pair<Point3, VertexId>> axis_vertices_;
    std::set<FaceId> touched_;
};

}  // namespace

SectorResult cut_sector(const Model& model, SolidId solid, const Axis& axis, const Wedge& wedge,
                        const Tolerance& tol) {
    try {
        if (!model.contains(solid))
            refuse("no such solid");
        if (!(wedge.span > tol.angular() && wedge.span < kTwoPi - tol.angular()))
            refuse("a sector spans more than nothing and less than the full turn");
        if (topology::solid_shells(model, solid).size() != 1)
            refuse("the cut does not handle solids with voids yet");
        Sector out;
        out.wedge = {wrap(wedge.start), wedge.span};
        Model m = model;
        const std::vector<SolidId> others = [&] {
            std::vector<SolidId> v;
            for (const SolidId s : m.solids())
                if (s != solid)
                    v.push_back(s);
            return v;
        }();
        for (const SolidId s : others)
            m.remove_solid(s);
        const Axis unit{axis.origin, axis.direction.normalized()};
        Cutter cutter(m, solid, unit, out.wedge, tol);
        cutter.cut(0);
        cutter.cut(1);
        cutter.finish(out);
        topology::Compaction maps;
        out.model = m.compacted(&maps);
        out.solid = maps.solid.at(solid.index());
        for (auto& faces : out.cut_faces)
            for (FaceId& f : faces)
                f = maps.face.at(f.index());
        return {std::move(out), {}};
    } catch (const Refusal& r) {
        return {std::nullopt, r.problem};
    } catch (const topology::TopologyError& e) {
        return {std::nullopt, {std::string("the cut could not be applied: ") + e.what(), {}}};
    }
}

}  // namespace brepscope::analysis
