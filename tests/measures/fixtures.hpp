#pragma once

// Parts for the measures tests: the kernel's builders plus hand-built models.

#include <cmath>
#include <numbers>
#include <random>

#include "brepscope/kernel/topology/topology.hpp"

namespace measures_test {

using namespace brepscope;
using namespace brepscope::topology;

constexpr double kPi = std::numbers::pi;

/// A random rigid placement (deterministic for a seed).
inline Frame random_frame(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Point3 o(5 * u(rng), 5 * u(rng), 5 * u(rng));
    Vector3 z(u(rng), u(rng), u(rng));
    Vector3 x(u(rng), u(rng), u(rng));
    return Frame(o, z, x);
}

/// A copy of the model with every p-curve dropped (as files without PCURVEs read).
inline Model without_pcurves(const Model& m) {
    Model c = m;
    for (const HalfEdgeId h : c.half_edges()) {
        c.raw(h).pcurve = PCurveId();
    }
    return c;
}

/// 10 x 6 plate, thickness 1, with a hole of radius 1 at (3, 3) and one of radius 0.5 at
/// (7, 3).
inline SolidId plate_with_holes(Model& m, const Frame& f) {
    const ProfileLoop outer = {line_from({0, 0}), line_from({10, 0}), line_from({10, 6}),
                               line_from({0, 6})};
    const ProfileLoop h1 = {arc_from({4, 3}, {3, 3})};
    const ProfileLoop h2 = {arc_from({7.5, 3}, {7, 3})};
    const ProfileLoop loops[] = {outer, h1, h2};
    return make_extrusion(m, f, loops, 1.0);
}

/// L-bracket profile: 2 x 2 square minus the 1 x 1 upper-right quadrant, extruded by 1.
inline SolidId l_bracket(Model& m, const Frame& f) {
    const ProfileLoop outer = {line_from({0, 0}), line_from({2, 0}), line_from({2, 1}),
                               line_from({1, 1}), line_from({1, 2}), line_from({0, 2})};
    const ProfileLoop loops[] = {outer};
    return make_extrusion(m, f, loops, 1.0);
}

/// A spherical cap of a sphere of radius R above the plane z = h0, closed by a disk.
inline SolidId spherical_cap(Model& m, const Frame& f, double R, double h0) {
    const double a = std::sqrt(R * R - h0 * h0);
    const ProfileLoop p = {line_from({0, h0}), arc_from({a, h0}, {0, 0}), line_from({0, R})};
    return make_revolution(m, f, p);
}

/// A wedge: a right prism whose profile triangle has a 15-degree angle at the origin.
inline SolidId wedge(Model& m, const Frame& f, double degrees) {
    const double a = degrees * kPi / 180.0;
    const ProfileLoop outer = {line_from({0, 0}), line_from({4, 0}),
                               line_from({4, 4 * std::tan(a)})};
    const ProfileLoop loops[] = {outer};
    return make_extrusion(m, f, loops, 1.0);
}

/// A slot: a 4 x 2 block whose right end is a half-cylinder of radius 1 meeting the flat
/// sides tangentially (dihedral 180 along those edges), extruded by 1.
inline SolidId slot(Model& m, const Frame& f) {
    const ProfileLoop outer = {line_from({0, 0}), arc_from({4, 0}, {4, 1}), line_from({4, 2}),
                               line_from({0, 2})};
    const ProfileLoop loops[] = {outer};
    return make_extrusion(m, f, loops, 1.0);
}

/// A cylinder written without a seam (as ACIS writes it): two closed circle edges, a side
/// face bounded by both, two disks. Radius r, height h, about f.z.
inline SolidId seamless_cylinder(Model& m, const Frame& f, double r, double h) {
    const SolidId solid = m.add_solid();
    const ShellId shell = m.add_shell(solid, true);
    const Circle c0(f, r);
    const Frame top(f.origin() + h * f.z(), f.z(), f.x());
    const Circle c1(top, r);
    const VertexId v0 = m.add_vertex(c0.point(0.0));
    const VertexId v1 = m.add_vertex(c1.point(0.0));
    const EdgeId e0 = add_arc_edge(m, v0, v0, c0, 0.0, 2 * kPi);
    const EdgeId e1 = add_arc_edge(m, v1, v1, c1, 0.0, 2 * kPi);
    const Tolerance tol;
    const SurfaceId cyl = m.add_surface(CylindricalSurface(f, r));
    const LoopSpec side[] = {{{{e0, true, std::nullopt}}, true},
                             {{{e1, false, std::nullopt}}, false}};
    add_face_from_loops(m, shell, cyl, true, side, tol);
    const LoopSpec bottom[] = {{{{e0, false, std::nullopt}}, true}};
    add_face_from_loops(m, shell, m.add_surface(Plane(f)), false, bottom, tol);
    const LoopSpec topl[] = {{{{e1, true, std::nullopt}}, true}};
    add_face_from_loops(m, shell, m.add_surface(Plane(top)), true, topl, tol);
    return solid;
}

/// A B-spline surface (bicubic, 4 x 4 poles) that is the plane z = 0 over [0, 1]^2 with a
/// non-uniform, non-affine parametrisation (x and y are cubic in u and v).
inline BSplineSurface planar_bspline(const Frame& f) {
    const std::vector<double> k = {0, 0, 0, 0, 1, 1, 1, 1};
    const double xs[] = {0.0, 0.1, 0.6, 1.0};
    const double ys[] = {0.0, 0.5, 0.7, 1.0};
    std::vector<Point3> poles;
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            poles.push_back(f.to_world(Vector3(xs[i], ys[j], 0.0)));
        }
    }
    return BSplineSurface(3, 3, k, k, 4, 4, poles);
}

/// One face on planar_bspline, trimmed by a circle of radius r about (0.5, 0.5) (projected
/// p-curves: the builder cannot write exact ones on a B-spline), in an open shell.
inline FaceId bspline_disk(Model& m, const Frame& f, double r) {
    const ShellId shell = m.add_shell(SolidId(), false);
    const SurfaceId s = m.add_surface(planar_bspline(f));
    const Circle c(Frame(f.to_world(Vector3(0.5, 0.5, 0.0)), f.z(), f.x()), r);
    const VertexId v = m.add_vertex(c.point(0.0));
    const EdgeId e = add_arc_edge(m, v, v, c, 0.0, 2 * kPi);
    const LoopSpec loop[] = {{{{e, true, std::nullopt}}, true}};
    return add_face_from_loops(m, shell, s, true, loop, Tolerance());
}

}  // namespace measures_test
