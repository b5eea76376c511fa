#pragma once

// Parts for the base-metrics and sweep tests, made with the kernel builders.

#include <array>
#include <vector>

#include "brepscope/kernel/topology/builders.hpp"

namespace sweep_test {

using namespace brepscope;
using namespace brepscope::topology;

inline const Tolerance kTol;

/// An L profile (legs `a` along x and `b` along y, thickness t) extruded by `depth`.
inline SolidId make_l_bracket(Model& m, const Frame& f, double a, double b, double t,
                              double depth) {
    const ProfileLoop l = {line_from({0, 0}), line_from({a, 0}), line_from({a, t}),
                           line_from({t, t}), line_from({t, b}), line_from({0, b})};
    return make_extrusion(m, f, std::span(&l, 1), depth);
}

/// A dx × dy plate of thickness t with `holes` round through holes along its length.
inline SolidId make_plate_with_holes(Model& m, const Frame& f, double dx, double dy, double t,
                                     int holes) {
    std::vector<ProfileLoop> loops = {
        {line_from({0, 0}), line_from({dx, 0}), line_from({dx, dy}), line_from({0, dy})}};
    const double r = 0.2 * dy;
    for (int i = 0; i < holes; ++i) {
        const double cx = dx * (i + 1) / (holes + 1);
        loops.push_back({arc_from({cx + r, dy / 2}, {cx, dy / 2})});
    }
    return make_extrusion(m, f, loops, t);
}

/// Half a sphere of radius r on the plane z = 0.
inline SolidId make_half_sphere(Model& m, const Frame& f, double r) {
    return make_revolution(m, f, {line_from({0, 0}), arc_from({r, 0}, {0, 0}), line_from({0, r})});
}

/// A cylinder of radius r and height h closed at the top by a half sphere.
inline SolidId make_domed_cylinder(Model& m, const Frame& f, double r, double h) {
    return make_revolution(
        m, f,
        {line_from({0, 0}), line_from({r, 0}), arc_from({r, h}, {0, h}), line_from({0, h + r})});
}

/// The tetrahedron with corners at the origin and the unit points of the axes.
inline SolidId make_tetrahedron(Model& m) {
    const SolidId s = m.add_solid();
    const ShellId sh = m.add_shell(s);
    const std::array<Point3, 4> p = {Point3(0, 0, 0), Point3(1, 0, 0), Point3(0, 1, 0),
                                     Point3(0, 0, 1)};
    std::array<VertexId, 4> v;
    for (std::size_t i = 0; i < 4; ++i) {
        v[i] = m.add_vertex(p[i]);
    }
    // Edge between corners i < j, running i -> j.
    std::array<std::array<EdgeId, 4>, 4> e;
    for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = i + 1; j < 4; ++j) {
            e[i][j] = add_line_edge(m, v[i], v[j]);
        }
    }
    // Faces counter-clockwise seen from outside.
    const std::array<std::array<std::size_t, 3>, 4> tri = {
        {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
    for (const auto& t : tri) {
        LoopSpec loop;
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t a = t[k], b = t[(k + 1) % 3];
            loop.coedges.push_back({a < b ? e[a][b] : e[b][a], a < b, std::nullopt});
        }
        const Vector3 n = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).normalized();
        const SurfaceId pl = m.add_surface(Plane(Frame(p[t[0]], n, p[t[1]] - p[t[0]])));
        add_face_from_loops(m, sh, pl, true, std::span(&loop, 1), kTol);
    }
    return s;
}

}  // namespace sweep_test
