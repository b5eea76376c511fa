#include "brepscope/kernel/topology/builders.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/loop_geometry.hpp"

namespace brepscope::topology {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Points per arc when a profile's orientation is measured by its polygon area.
constexpr int kProfileArcSamples = 16;

[[noreturn]] void invalid(const std::string& what) {
    throw GeometryError(GeometryErrorKind::invalid_parameter, what);
}

double start_param(const Edge& e, bool forward) {
    const double s = e.same_sense ? e.range.lo : e.range.hi;
    const double t = e.same_sense ? e.range.hi : e.range.lo;
    return forward ? s : t;
}

// -- 2D profiles ------------------------------------------------------------------------

struct Segment2 {
    Point2 p, q;
    std::optional<Point2> center;
    bool ccw = true;
    double radius() const { return (p - *center).norm(); }
    // Start and end angles about the centre in the direction of travel (a full circle when
    // p == q).
    std::pair<double, double> angles(const Tolerance& tol) const {
        const double a = std::atan2(p.y() - center->y(), p.x() - center->x());
        double b = std::atan2(q.y() - center->y(), q.x() - center->x());
        const bool full = tol.same_point(p, q);
        if (ccw) {
            while (b <= a || (full && b < a + kTwoPi - tol.angular())) {
                b += kTwoPi;
            }
        } else {
            while (b >= a || (full && b > a - kTwoPi + tol.angular())) {
                b -= kTwoPi;
            }
        }
        if (full) {
            b = ccw ? a + kTwoPi : a - kTwoPi;
        }
        return {a, b};
    }
    Point2 at(double angle) const {
        return *center + radius() * Point2(std::cos(angle), std::sin(angle));
    }
};

std::vector<Segment2> segments(const ProfileLoop& loop) {
    std::vector<Segment2> out;
    for (std::size_t i = 0; i < loop.size(); ++i) {
        Segment2 s;
        s.p = loop[i].start;
        s.q = loop[(i + 1) % loop.size()].start;
        s.center = loop[i].arc_center;
        s.ccw = loop[i].ccw;
        out.push_back(s);
    }
    return out;
}

double profile_area(const std::vector<Segment2>& segs, const Tolerance& tol) {
    std::vector<Point2> poly;
    for (const Segment2& s : segs) {
        if (!s.center) {
            poly.push_back(s.p);
            continue;
        }
        const auto [a, b] = s.angles(tol);
        for (int i = 0; i < kProfileArcSamples; ++i) {
            poly.push_back(s.at(a + (b - a) * i / kProfileArcSamples));
        }
    }
    return signed_area(poly);
}

std::vector<Segment2> reversed(const std::vector<Segment2>& segs) {
    std::vector<Segment2> out;
    for (std::size_t i = segs.size(); i-- > 0;) {
        Segment2 s = segs[i];
        std::swap(s.p, s.q);
        s.ccw = !s.ccw;
        out.push_back(s);
    }
    return out;
}

std::vector<Segment2> oriented(const ProfileLoop& loop, bool ccw, const Tolerance& tol) {
    if (loop.empty()) {
        invalid("empty profile loop");
    }
    std::vector<Segment2> segs = segments(loop);
    for (const Segment2& s : segs) {
        if (tol.same_point(s.p, s.q) && !(segs.size() == 1 && s.center)) {
            invalid("zero-length profile segment");
        }
    }
    const double a = profile_area(segs, tol);
    if (!(std::abs(a) > 0.0)) {
        invalid("profile loop encloses no area");
    }
    return (a > 0.0) == ccw ? segs : reversed(segs);
}

ShellId new_solid_shell(Model& m) {
    const SolidId s = m.add_solid();
    return m.add_shell(s, true);
}

// Face sense so that the face normal is `outward` at point p.
bool sense_for(const Surface& s, const Point3& p, const Vector3& outward, const Tolerance& tol) {
    const SurfaceProjection pr = project(s, p, tol);
    const auto n = unit_normal(s, pr.u, pr.v, tol);
    return n && n->dot(outward) > 0.0;
}

}  // namespace

// -- general API ------------------------------------------------------------------------

FaceId add_face_from_loops(Model& m, ShellId shell, SurfaceId surface, bool same_sense,
                           std::span<const LoopSpec> loops, const Tolerance& tol) {
    const FaceId f = m.add_face(shell, surface, same_sense);
    const Surface& s = m.surface(surface);
    for (const LoopSpec& spec : loops) {
        std::vector<Coedge> coedges;
        std::optional<Point2> prev_end;
        for (const CoedgeSpec& c : spec.coedges) {
            const Edge& e = m.edge(c.edge);
            std::optional<PCurve> pc = c.pcurve;
            if (!pc && !e.degenerate && e.curve.valid()) {
                pc = pcurve_on_surface(s, m.curve(e.curve), e.range, tol);
            }
            PCurveId id;
            if (pc) {
                const double t0 = start_param(e, c.forward);
                const double t1 = start_param(e, !c.forward);
                if (prev_end) {
                    pc = shifted(*pc, period_offset(s, point(*pc, t0), *prev_end));
                }
                prev_end = point(*pc, t1);
                id = m.add_pcurve(std::move(*pc));
            } else {
                prev_end.reset();
            }
            coedges.push_back({c.edge, c.forward, id});
        }
        m.add_loop(f, coedges, spec.outer);
    }
    return f;
}

EdgeId add_line_edge(Model& m, VertexId a, VertexId b) {
    const Point3 pa = m.vertex(a).point, pb = m.vertex(b).point;
    const CurveId c = m.add_curve(Line(pa, pb - pa));
    return m.add_edge(a, b, c, {0.0, 1.0}, true);
}

EdgeId add_arc_edge(Model& m, VertexId a, VertexId b, const Circle& circle, double t0, double t1) {
    const CurveId c = m.add_curve(circle);
    if (t1 > t0) {
        return m.add_edge(a, b, c, {t0, t1}, true);
    }
    return m.add_edge(a, b, c, {t1, t0}, false);
}

// -- box --------------------------------------------------------------------------------

SolidId make_box(Model& m, const Frame& frame, double dx, double dy, double dz,
                 const BuildOptions& options) {
    if (!(dx > 0.0) || !(dy > 0.0) || !(dz > 0.0)) {
        invalid("box sides must be positive");
    }
    const ShellId shell = new_solid_shell(m);
    const SolidId solid = m.shell(shell).solid;
    std::array<VertexId, 8> v;
    for (int k = 0; k < 8; ++k) {
        v[static_cast<std::size_t>(k)] = m.add_vertex(
            frame.to_world(Vector3((k & 1) * dx, ((k >> 1) & 1) * dy, ((k >> 2) & 1) * dz)));
    }
    std::map<std::pair<int, int>, EdgeId> edges;
    auto edge = [&](int a, int b) -> CoedgeSpec {
        const auto key = std::minmax(a, b);
        auto it = edges.find(key);
        if (it == edges.end()) {
            it = edges
                     .emplace(key, add_line_edge(m, v[static_cast<std::size_t>(key.first)],
                                                 v[static_cast<std::size_t>(key.second)]))
                     .first;
        }
        return {it->second, a < b, std::nullopt};
    };
    // Corner k = x + 2y + 4z; each face counter-clockwise about its outward normal.
    struct FaceDef {
        std::array<int, 4> corners;
        Vector3 normal;
    };
    const std::array<FaceDef, 6> defs = {{
        {{0, 2, 3, 1}, -frame.z()},
        {{4, 5, 7, 6}, frame.z()},
        {{0, 1, 5, 4}, -frame.y()},
        {{2, 6, 7, 3}, frame.y()},
        {{0, 4, 6, 2}, -frame.x()},
        {{1, 3, 7, 5}, frame.x()},
    }};
    for (const FaceDef& d : defs) {
        const Point3 o = m.vertex(v[static_cast<std::size_t>(d.corners[0])]).point;
        const Point3 o1 = m.vertex(v[static_cast<std::size_t>(d.corners[1])]).point;
        const SurfaceId s = m.add_surface(Plane(Frame(o, d.normal, o1 - o)));
        LoopSpec loop;
        for (int i = 0; i < 4; ++i) {
            loop.coedges.push_back(edge(d.corners[static_cast<std::size_t>(i)],
                                        d.corners[static_cast<std::size_t>((i + 1) % 4)]));
        }
        add_face_from_loops(m, shell, s, true, std::span<const LoopSpec>(&loop, 1),
                            options.tolerance);
    }
    return solid;
}

// -- extrusion --------------------------------------------------------------------------

SolidId make_extrusion(Model& m, const Frame& frame, std::span<const ProfileLoop> loops,
                       double height, const BuildOptions& options) {
    const Tolerance& tol = options.tolerance;
    if (!(height > 0.0)) {
        invalid("extrusion height must be positive");
    }
    if (loops.empty()) {
        invalid("extrusion needs a profile");
    }
    const ShellId shell = new_solid_shell(m);
    const SolidId solid = m.shell(shell).solid;
    auto to3 = [&](const Point2& p, double z) { return frame.to_world(Vector3(p.x(), p.y(), z)); };

    struct Built {
        std::vector<Segment2> segs;
        std::vector<EdgeId> bottom, top, vertical;
    };
    std::vector<Built> built;
    for (std::size_t li = 0; li < loops.size(); ++li) {
        Built b;
        b.segs = oriented(loops[li], li == 0, tol);
        const std::size_t n = b.segs.size();
        std::vector<VertexId> vb, vt;
        for (const Segment2& s : b.segs) {
            vb.push_back(m.add_vertex(to3(s.p, 0.0)));
            vt.push_back(m.add_vertex(to3(s.p, height)));
        }
        for (std::size_t i = 0; i < n; ++i) {
            b.vertical.push_back(add_line_edge(m, vb[i], vt[i]));
        }
        for (std::size_t i = 0; i < n; ++i) {
            const Segment2& s = b.segs[i];
            const std::size_t j = (i + 1) % n;
            if (!s.center) {
                b.bottom.push_back(add_line_edge(m, vb[i], vb[j]));
                b.top.push_back(add_line_edge(m, vt[i], vt[j]));
                continue;
            }
            const auto [a0, a1] = s.angles(tol);
            for (const double z : {0.0, height}) {
                const Circle c(Frame(to3(*s.center, z), frame.z(), frame.x()), s.radius());
                const auto& vs = z > 0.0 ? vt : vb;
                (z > 0.0 ? b.top : b.bottom).push_back(add_arc_edge(m, vs[i], vs[j], c, a0, a1));
            }
        }
        built.push_back(std::move(b));
    }

    // Bottom (normal -z) and top (+z) caps.
    std::vector<LoopSpec> bottom_loops, top_loops;
    for (std::size_t li = 0; li < built.size(); ++li) {
        LoopSpec lb, lt;
        lb.outer = lt.outer = li == 0;
        const std::size_t n = built[li].segs.size();
        for (std::size_t i = 0; i < n; ++i) {
            lt.coedges.push_back({built[li].top[i], true, std::nullopt});
            lb.coedges.push_back({built[li].bottom[n - 1 - i], false, std::nullopt});
        }
        bottom_loops.push_back(std::move(lb));
        top_loops.push_back(std::move(lt));
    }
    add_face_from_loops(m, shell, m.add_surface(Plane(frame)), false, bottom_loops, tol);
    add_face_from_loops(
        m, shell,
        m.add_surface(Plane(Frame(frame.origin() + height * frame.z(), frame.z(), frame.x()))),
        true, top_loops, tol);

    // Side faces, each counter-clockwise about its outward normal (tangent × z).
    for (const Built& b : built) {
        const std::size_t n = b.segs.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Segment2& s = b.segs[i];
            const std::size_t j = (i + 1) % n;
            SurfaceId surf;
            bool sense = true;
            if (!s.center) {
                const Vector3 t = frame.x() * (s.q - s.p).x() + frame.y() * (s.q - s.p).y();
                surf = m.add_surface(Plane(Frame(to3(s.p, 0.0), t.cross(frame.z()), t)));
            } else {
                surf = m.add_surface(CylindricalSurface(
                    Frame(to3(*s.center, 0.0), frame.z(), frame.x()), s.radius()));
                sense = s.ccw;
            }
            LoopSpec loop;
            loop.coedges = {{b.bottom[i], true, std::nullopt},
                            {b.vertical[j], true, std::nullopt},
                            {b.top[i], false, std::nullopt},
                            {b.vertical[i], false, std::nullopt}};
            add_face_from_loops(m, shell, surf, sense, std::span<const LoopSpec>(&loop, 1), tol);
        }
    }
    return solid;
}

// -- revolution -------------------------------------------------------------------------

SolidId make_revolution(Model& m, const Frame& frame, const ProfileLoop& profile,
                        const BuildOptions& options) {
    const Tolerance& tol = options.tolerance;
    const std::vector<Segment2> segs = oriented(profile, true, tol);
    for (const Segment2& s : segs) {
        if (s.p.x() < -tol.linear()) {
            invalid("revolution profile must lie at r >= 0");
        }
    }
    const ShellId shell = new_solid_shell(m);
    const SolidId solid = m.shell(shell).solid;
    auto to3 = [&](const Point2& p) {
        return frame.origin() + p.x() * frame.x() + p.y() * frame.z();
    };
    auto on_axis = [&](const Point2& p) { return tol.is_zero(p.x()); };
    auto axis_frame = [&](double z) {
        return Frame(frame.origin() + z * frame.z(), frame.z(), frame.x());
    };

    const std::size_t n = segs.size();
    // Profile vertices become topological vertices when an edge needs them: off-axis ones
    // (with the parallel they sweep) and poles; a disk's centre is no vertex.
    std::vector<VertexId> verts(n);
    std::vector<EdgeId> circles(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Point2& p = segs[i].p;
        if (!on_axis(p)) {
            verts[i] = m.add_vertex(to3(p));
            const CurveId c = m.add_curve(Circle(axis_frame(p.y()), p.x()));
            circles[i] = m.add_edge(verts[i], verts[i], c, {0.0, kTwoPi}, true);
        }
    }
    auto vertex_at = [&](std::size_t i) {
        if (!verts[i].valid()) {
            verts[i] = m.add_vertex(to3(Point2(0.0, segs[i].p.y())));
        }
        return verts[i];
    };

    for (std::size_t i = 0; i < n; ++i) {
        const Segment2& s = segs[i];
        const std::size_t j = (i + 1) % n;
        if (!s.center && on_axis(s.p) && on_axis(s.q)) {
            continue;  // on the axis: sweeps nothing
        }
        // Surface, and the segment's midpoint and tangent (direction of travel).
        std::optional<Surface> surf;
        Point2 mid, tangent;
        bool planar = false;
        if (!s.center) {
            mid = 0.5 * (s.p + s.q);
            tangent = s.q - s.p;
            if (tol.is_zero(s.p.x() - s.q.x())) {
                surf = CylindricalSurface(axis_frame(0.0), s.p.x());
            } else if (tol.is_zero(s.p.y() - s.q.y())) {
                surf = Plane(axis_frame(s.p.y()));
                planar = true;
            } else {
                const bool p_small = s.p.x() < s.q.x();
                const Point2& lo = p_small ? s.p : s.q;
                const Point2& hi = p_small ? s.q : s.p;
                const Vector3 dir = hi.y() > lo.y() ? frame.z() : Vector3(-frame.z());
                const double alpha = std::atan2(hi.x() - lo.x(), std::abs(hi.y() - lo.y()));
                surf = ConicalSurface(Frame(frame.origin() + lo.y() * frame.z(), dir, frame.x()),
                                      std::max(lo.x(), 0.0), alpha);
            }
        } else {
            const auto [a0, a1] = s.angles(tol);
            const double am = 0.5 * (a0 + a1);
            mid = s.at(am);
            tangent =
                s.ccw ? Point2(-std::sin(am), std::cos(am)) : Point2(std::sin(am), -std::cos(am));
            const Frame f = axis_frame(s.center->y());
            if (on_axis(*s.center)) {
                surf = SphericalSurface(f, s.radius());
            } else {
                surf = ToroidalSurface(f, s.center->x(), s.radius());
            }
        }
        // Outward normal of a counter-clockwise (r, z) profile: the tangent turned clockwise.
        const Vector3 outward = tangent.y() * frame.x() - tangent.x() * frame.z();
        const bool sense = sense_for(*surf, to3(mid), outward, tol);
        const SurfaceId sid = m.add_surface(*surf);

        if (planar) {
            // A disk or an annulus bounded by the parallels of its off-axis ends.
            const Vector3 face_normal = sense ? frame.z() : Vector3(-frame.z());
            const bool ccw_about_normal = face_normal.dot(frame.z()) > 0.0;
            std::vector<LoopSpec> loops;
            std::vector<std::pair<double, std::size_t>> ends;
            for (const std::size_t k : {i, j}) {
                if (!on_axis(segs[k].p)) {
                    ends.emplace_back(segs[k].p.x(), k);
                }
            }
            std::sort(ends.begin(), ends.end(), std::greater<>());
            for (std::size_t e = 0; e < ends.size(); ++e) {
                LoopSpec l;
                l.outer = e == 0;
                l.coedges.push_back(
                    {circles[ends[e].second], l.outer == ccw_about_normal, std::nullopt});
                loops.push_back(std::move(l));
            }
            add_face_from_loops(m, shell, sid, sense, loops, tol);
            continue;
        }

        // The profile segment at angle 0 is the seam.
        EdgeId seam;
        if (!s.center) {
            seam = add_line_edge(m, vertex_at(i), vertex_at(j));
        } else {
            const auto [a0, a1] = s.angles(tol);
            const Circle c(Frame(to3(*s.center), -frame.y(), frame.x()), s.radius());
            seam = add_arc_edge(m, vertex_at(i), vertex_at(j), c, a0, a1);
        }
        // What closes the loop at each end: the parallel, or a degenerate edge at a pole.
        const double turn = rotation_axis(*surf)->direction.dot(frame.z()) > 0.0 ? 1.0 : -1.0;
        auto end_piece = [&](std::size_t k) -> std::optional<CoedgeSpec> {
            if (!on_axis(segs[k].p)) {
                return CoedgeSpec{circles[k], true, std::nullopt};
            }
            if (!options.degenerate_pole_edges) {
                return std::nullopt;
            }
            double v_pole = 0.0;
            for (const Singularity& sg : singularities(*surf, tol)) {
                if (sg.iso == Singularity::Iso::v_constant &&
                    tol.same_point(sg.point, m.vertex(verts[k]).point)) {
                    v_pole = sg.parameter;
                }
            }
            const EdgeId d = m.add_degenerate_edge(verts[k], {0.0, kTwoPi});
            return CoedgeSpec{d, true, PLine{Point2(0.0, v_pole), Vector2(turn, 0.0)}};
        };
        std::vector<CoedgeSpec> c;
        if (auto x = end_piece(i)) {
            c.push_back(*x);
        }
        c.push_back({seam, true, std::nullopt});
        if (auto x = end_piece(j)) {
            x->forward = false;
            c.push_back(*x);
        }
        c.push_back({seam, false, std::nullopt});
        LoopSpec loop{c, true};
        add_face_from_loops(m, shell, sid, sense, std::span<const LoopSpec>(&loop, 1), tol);
    }
    return solid;
}

// -- primitives -------------------------------------------------------------------------

SolidId make_cylinder(Model& m, const Frame& frame, double radius, double height,
                      const BuildOptions& options) {
    if (!(radius > 0.0) || !(height > 0.0)) {
        invalid("cylinder radius and height must be positive");
    }
    const ProfileLoop p = {line_from({0.0, 0.0}), line_from({radius, 0.0}),
                           line_from({radius, height}), line_from({0.0, height})};
    return make_revolution(m, frame, p, options);
}

SolidId make_cone(Model& m, const Frame& frame, double base_radius, double top_radius,
                  double height, const BuildOptions& options) {
    const Tolerance& tol = options.tolerance;
    if (!(height > 0.0) || base_radius < 0.0 || top_radius < 0.0 ||
        tol.same_radius(base_radius, top_radius)) {
        invalid("cone needs height > 0 and two different non-negative radii");
    }
    ProfileLoop p = {line_from({0.0, 0.0})};
    if (!tol.is_zero(base_radius)) {
        p.push_back(line_from({base_radius, 0.0}));
    }
    if (!tol.is_zero(top_radius)) {
        p.push_back(line_from({top_radius, height}));
    }
    p.push_back(line_from({0.0, height}));
    return make_revolution(m, frame, p, options);
}

SolidId make_sphere(Model& m, const Frame& frame, double radius, const BuildOptions& options) {
    if (!(radius > 0.0)) {
        invalid("sphere radius must be positive");
    }
    const ProfileLoop p = {arc_from({0.0, -radius}, {0.0, 0.0}), line_from({0.0, radius})};
    return make_revolution(m, frame, p, options);
}

SolidId make_torus(Model& m, const Frame& frame, double major_radius, double minor_radius,
                   const BuildOptions& options) {
    if (!(minor_radius > 0.0) || !(major_radius > minor_radius)) {
        invalid("torus needs major radius > minor radius > 0");
    }
    const ProfileLoop p = {arc_from({major_radius + minor_radius, 0.0}, {major_radius, 0.0})};
    return make_revolution(m, frame, p, options);
}

}  // namespace brepscope::topology
