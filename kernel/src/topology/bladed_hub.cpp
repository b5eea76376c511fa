#include "brepscope/kernel/topology/bladed_hub.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/nurbs_construction.hpp"
#include "shell_assembler.hpp"

namespace brepscope::topology {

namespace {

constexpr double kPi = std::numbers::pi;
// Points per arc when a section's angular span about the hub axis and its distance from the
// axis are measured (a check of the input, not geometry: a coarse polygon suffices).
constexpr int kSectionSamples = 64;

[[noreturn]] void invalid(const std::string& what) {
    throw GeometryError(GeometryErrorKind::invalid_parameter, what);
}

Point2 on_arc(const BladeSection& s, double radius, double angle) {
    return s.center + radius * Point2(std::cos(angle), std::sin(angle));
}

void check_spec(const BladedHubSpec& spec, const Tolerance& tol) {
    const BladeSection& s = spec.section;
    if (!(spec.hub_radius > 0.0) || !(spec.hub_height > 0.0) || !(spec.blade_height > 0.0) ||
        spec.blades < 1) {
        invalid("bladed hub needs positive dimensions and at least one blade");
    }
    if (!(s.inner_radius > 0.0) || !(s.outer_radius > s.inner_radius) ||
        !(s.end_angle > s.start_angle) || !(s.end_angle - s.start_angle < kPi)) {
        invalid("blade section needs 0 < inner < outer radius and a span in (0, pi)");
    }
    // The section's boundary, sampled: inside the hub disk, off the axis, and within an
    // angular span about the axis that leaves room for the next blade.
    double lo = 0.0, hi = 0.0;
    bool first = true;
    double reference = 0.0;
    for (const double r : {s.inner_radius, s.outer_radius}) {
        for (int i = 0; i <= kSectionSamples; ++i) {
            const double a = s.start_angle + (s.end_angle - s.start_angle) * i / kSectionSamples;
            const Point2 p = on_arc(s, r, a);
            const double d = p.norm();
            if (!(d < spec.hub_radius - tol.linear()) || tol.is_zero(d)) {
                invalid("blade section must lie inside the hub's top face, off its axis");
            }
            double polar = std::atan2(p.y(), p.x());
            if (first) {
                reference = polar;
                first = false;
            }
            polar = std::remainder(polar - reference, 2.0 * kPi);
            lo = std::min(lo, polar);
            hi = std::max(hi, polar);
        }
    }
    if (!(hi - lo < 2.0 * kPi / spec.blades)) {
        invalid("blades too wide for " + std::to_string(spec.blades) + " per turn");
    }
}

}  // namespace

SolidId make_bladed_hub(Model& m, const Frame& frame, const BladedHubSpec& spec,
                        const BuildOptions& options) {
    const Tolerance& tol = options.tolerance;
    check_spec(spec, tol);
    const BladeSection& s = spec.section;
    const double top = spec.hub_height, tip = spec.hub_height + spec.blade_height;
    detail::ShellAssembler as(m, frame, options);

    // Hub: the two rim circles and the seam.
    const double R = spec.hub_radius;
    const VertexId vb = as.new_vertex(Vector3(R, 0, 0)), vt = as.new_vertex(Vector3(R, 0, top));
    auto axis_frame = [&](double z) {
        return Frame(as.world(Vector3(0, 0, z)), frame.z(), frame.x());
    };
    const EdgeId bottom_circle =
        as.curve_edge(vb, vb, Circle(axis_frame(0.0), R), {0.0, 2.0 * kPi});
    const EdgeId top_circle = as.curve_edge(vt, vt, Circle(axis_frame(top), R), {0.0, 2.0 * kPi});
    const EdgeId seam = as.line(vb, vt);

    // Blade 0's NURBS arcs (root and tip), in world coordinates.
    auto arc_frame = [&](double z) {
        return Frame(as.world(Vector3(s.center.x(), s.center.y(), z)), frame.z(), frame.x());
    };
    const std::array<BSplineCurve, 4> arcs0 = {
        nurbs_arc(arc_frame(top), s.inner_radius, s.start_angle, s.end_angle, tol),
        nurbs_arc(arc_frame(tip), s.inner_radius, s.start_angle, s.end_angle, tol),
        nurbs_arc(arc_frame(top), s.outer_radius, s.start_angle, s.end_angle, tol),
        nurbs_arc(arc_frame(tip), s.outer_radius, s.start_angle, s.end_angle, tol)};
    // Section corners of blade 0 (hub-local): inner/outer × start/end.
    const std::array<Point2, 4> corners = {
        on_arc(s, s.inner_radius, s.start_angle), on_arc(s, s.inner_radius, s.end_angle),
        on_arc(s, s.outer_radius, s.start_angle), on_arc(s, s.outer_radius, s.end_angle)};

    struct Blade {
        std::array<VertexId, 4> root, tip;  // inner start, inner end, outer start, outer end
        std::array<BSplineCurve, 4> arcs;   // as arcs0
        std::array<EdgeId, 4> arc_edges;
        std::array<EdgeId, 4> vertical;
    };
    std::vector<Blade> blades;
    blades.reserve(static_cast<std::size_t>(spec.blades));
    const Vector3 axis_point = frame.origin();
    for (int k = 0; k < spec.blades; ++k) {
        const double angle = 2.0 * kPi * k / spec.blades;
        const Transform rot = Eigen::Translation3d(axis_point) *
                              Eigen::AngleAxisd(angle, frame.z()) *
                              Eigen::Translation3d(-axis_point);
        const double c = std::cos(angle), sn = std::sin(angle);
        auto turned = [&](const Point2& p, double z) {
            return Vector3(c * p.x() - sn * p.y(), sn * p.x() + c * p.y(), z);
        };
        Blade b{{},
                {},
                {arcs0[0].transformed(rot), arcs0[1].transformed(rot), arcs0[2].transformed(rot),
                 arcs0[3].transformed(rot)},
                {},
                {}};
        for (std::size_t i = 0; i < 4; ++i) {
            b.root[i] = as.new_vertex(turned(corners[i], top));
            b.tip[i] = as.new_vertex(turned(corners[i], tip));
        }
        // Arcs run start → end with their curve's parameter [0, 1].
        b.arc_edges = {as.curve_edge(b.root[0], b.root[1], b.arcs[0], {0.0, 1.0}),
                       as.curve_edge(b.tip[0], b.tip[1], b.arcs[1], {0.0, 1.0}),
                       as.curve_edge(b.root[2], b.root[3], b.arcs[2], {0.0, 1.0}),
                       as.curve_edge(b.tip[2], b.tip[3], b.arcs[3], {0.0, 1.0})};
        for (std::size_t i = 0; i < 4; ++i) {
            b.vertical[i] = as.line(b.root[i], b.tip[i]);  // root → tip over [0, 1]
        }
        for (const std::size_t i : {std::size_t{0}, std::size_t{1}}) {  // the straight ends
            as.line(b.root[i], b.root[i + 2]);
            as.line(b.tip[i], b.tip[i + 2]);
        }
        blades.push_back(std::move(b));
    }

    // Hub faces: bottom (normal −z), top with the blade roots as holes, rim.
    {
        LoopSpec bottom{{{bottom_circle, false, std::nullopt}}, true};
        as.face_from_loops(Plane(Frame(as.world(Vector3::Zero()), -frame.z(), frame.x())), true,
                           std::span<const LoopSpec>(&bottom, 1));
        detail::FaceSpec top_spec;
        for (const Blade& b : blades) {
            top_spec.inner.push_back({b.root[0], b.root[1], b.root[3], b.root[2]});
        }
        // The outer loop is the single closed top circle: stated directly.
        std::vector<LoopSpec> loops = {LoopSpec{{{top_circle, true, std::nullopt}}, true}};
        const Plane top_plane(axis_frame(top));
        for (const std::vector<VertexId>& hole : top_spec.inner) {
            loops.push_back(as.cycle_loop(top_plane, hole, Vector3::UnitZ(), false));
        }
        as.face_from_loops(top_plane, true, loops);
        LoopSpec rim{{{bottom_circle, true, std::nullopt},
                      {seam, true, std::nullopt},
                      {top_circle, false, std::nullopt},
                      {seam, false, std::nullopt}},
                     true};
        as.face_from_loops(CylindricalSurface(axis_frame(0.0), R), true,
                           std::span<const LoopSpec>(&rim, 1));
    }

    // Blade faces. On a ruled side S(u, v) (u along the arc, v up) the root arc is v = 0,
    // the tip arc v = 1, the verticals u = 0 and u = 1.
    for (int k = 0; k < spec.blades; ++k) {
        const Blade& b = blades[static_cast<std::size_t>(k)];
        const double angle = 2.0 * kPi * k / spec.blades;
        const double c = std::cos(angle), sn = std::sin(angle);
        auto turned_dir = [&](const Vector2& d) {
            return Vector3(c * d.x() - sn * d.y(), sn * d.x() + c * d.y(), 0.0);
        };
        for (const std::size_t side : {std::size_t{0}, std::size_t{2}}) {  // inner, outer
            detail::FaceSpec fs;
            fs.pcurves = {{b.arc_edges[side], PLine{Point2(0, 0), Vector2(1, 0)}},
                          {b.arc_edges[side + 1], PLine{Point2(0, 1), Vector2(1, 0)}},
                          {b.vertical[side], PLine{Point2(0, 0), Vector2(0, 1)}},
                          {b.vertical[side + 1], PLine{Point2(1, 0), Vector2(0, 1)}}};
            // The ruled surface's normal (arc tangent × up) points away from the arcs'
            // centre: outward on the outer side, inward on the inner one.
            fs.same_sense = side == 2;
            const double mid = 0.5 * (s.start_angle + s.end_angle);
            const Vector2 radial(std::cos(mid), std::sin(mid));
            as.face(ruled_surface(b.arcs[side], b.arcs[side + 1], tol),
                    {b.root[side], b.root[side + 1], b.tip[side + 1], b.tip[side]},
                    turned_dir(side == 2 ? radial : Vector2(-radial)), fs);
        }
        for (const std::size_t end : {std::size_t{0}, std::size_t{1}}) {  // start, end
            const double a = end == 0 ? s.start_angle : s.end_angle;
            const Vector2 tangent(-std::sin(a), std::cos(a));
            const Vector3 out = turned_dir(end == 0 ? Vector2(-tangent) : tangent);
            const Point3 o = m.vertex(b.root[end]).point;
            const Vector3 along = m.vertex(b.root[end + 2]).point - o;
            as.face(Plane(Frame(o, as.world_dir(out), along)),
                    {b.root[end], b.root[end + 2], b.tip[end + 2], b.tip[end]}, out);
        }
        as.face(Plane(Frame(m.vertex(b.tip[0]).point, frame.z(), frame.x())),
                {b.tip[0], b.tip[1], b.tip[3], b.tip[2]}, Vector3::UnitZ());
    }
    return as.solid();
}

}  // namespace brepscope::topology
