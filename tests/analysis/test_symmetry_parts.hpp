#pragma once

// Builder-made parts for the symmetry tests and benchmark (until the fixtures library has
// them all): flanges with bolt holes, a shaft, a star-shaped sector part, a ring of NURBS
// blades. Every part is about frame.z.

#include <cmath>
#include <numbers>
#include <vector>

#include "brepscope/kernel/topology/builders.hpp"

namespace symmetry_parts {

using namespace brepscope;
using namespace brepscope::topology;

inline constexpr double kPi = std::numbers::pi;

/// A circle of `count` holes of radius r at distance `at` from the axis, the first at
/// angle `phase`; `skip` omits one position (-1: none).
inline std::vector<ProfileLoop> hole_circle(int count, double at, double r, double phase = 0.0,
                                            int skip = -1) {
    std::vector<ProfileLoop> out;
    for (int k = 0; k < count; ++k) {
        if (k == skip)
            continue;
        const double a = phase + 2 * kPi * k / count;
        const Point2 c(at * std::cos(a), at * std::sin(a));
        out.push_back({arc_from(c + Point2(r, 0), c)});
    }
    return out;
}

/// A disc (radius 10, bore 3, thickness 2) with hole circles.
inline SolidId flange(Model& m, const Frame& frame, const std::vector<ProfileLoop>& holes) {
    std::vector<ProfileLoop> loops{{arc_from({10, 0}, {0, 0})}, {arc_from({3, 0}, {0, 0})}};
    loops.insert(loops.end(), holes.begin(), holes.end());
    return make_extrusion(m, frame, loops, 2.0);
}

/// A stepped shaft with a chamfer (a cone) and flat ends.
inline SolidId shaft(Model& m, const Frame& frame) {
    const ProfileLoop profile{line_from({0, 0}), line_from({5, 0}),  line_from({5, 8}),
                              line_from({4, 9}), line_from({4, 20}), line_from({0, 20})};
    return make_revolution(m, frame, profile);
}

/// An extruded star with `n` teeth (tips at radius 5, roots at 3) and a bore of radius 1:
/// a fully cyclic part of n sectors.
inline SolidId star(Model& m, const Frame& frame, int n) {
    ProfileLoop outer;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n, b = a + kPi / n;
        outer.push_back(line_from({5 * std::cos(a), 5 * std::sin(a)}));
        outer.push_back(line_from({3 * std::cos(b), 3 * std::sin(b)}));
    }
    const std::vector<ProfileLoop> loops{outer, {arc_from({1, 0}, {0, 0})}};
    return make_extrusion(m, frame, loops, 1.5);
}

/// A twisted rational bicubic blade standing off the z axis (5 × 4 poles).
inline BSplineSurface blade() {
    std::vector<Point3> poles;
    std::vector<double> weights;
    const int nu = 5, nv = 4;
    for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) {
            const double r = 2.0 + 0.5 * i, a = 0.1 * j + 0.05 * i * i, z = 0.3 * j + 0.02 * i;
            poles.emplace_back(r * std::cos(a), r * std::sin(a), z);
            weights.push_back(1.0 + 0.1 * ((i + j) % 3));
        }
    }
    return BSplineSurface(3, 3, {0, 0, 0, 0, 0.4, 1, 1, 1, 1}, {0, 0, 0, 0, 1, 1, 1, 1}, nu, nv,
                          poles, weights);
}

/// Adds a face on a clamped B-spline surface bounded by its four boundary iso-curves
/// (B-spline curves with the boundary rows of poles and weights).
inline FaceId add_bspline_patch(Model& m, ShellId shell, const BSplineSurface& s,
                                const Tolerance& tol) {
    const int nu = s.u_count(), nv = s.v_count();
    auto row = [&](int i) {  // u = const: a curve in v
        std::vector<Point3> p;
        std::vector<double> w;
        for (int j = 0; j < nv; ++j) {
            p.push_back(s.pole(i, j));
            w.push_back(s.weight(i, j));
        }
        return BSplineCurve(s.v_degree(), s.v_knots(), p, w);
    };
    auto column = [&](int j) {  // v = const: a curve in u
        std::vector<Point3> p;
        std::vector<double> w;
        for (int i = 0; i < nu; ++i) {
            p.push_back(s.pole(i, j));
            w.push_back(s.weight(i, j));
        }
        return BSplineCurve(s.u_degree(), s.u_knots(), p, w);
    };
    const VertexId v00 = m.add_vertex(s.pole(0, 0)), v10 = m.add_vertex(s.pole(nu - 1, 0));
    const VertexId v11 = m.add_vertex(s.pole(nu - 1, nv - 1)),
                   v01 = m.add_vertex(s.pole(0, nv - 1));
    const Interval unit{0.0, 1.0};
    const EdgeId e0 = m.add_edge(v00, v10, m.add_curve(column(0)), unit);
    const EdgeId e1 = m.add_edge(v10, v11, m.add_curve(row(nu - 1)), unit);
    const EdgeId e2 = m.add_edge(v01, v11, m.add_curve(column(nv - 1)), unit);
    const EdgeId e3 = m.add_edge(v00, v01, m.add_curve(row(0)), unit);
    const std::vector<LoopSpec> loops{
        {{{e0, true, {}}, {e1, true, {}}, {e2, false, {}}, {e3, false, {}}}, true}};
    return add_face_from_loops(m, shell, m.add_surface(s), true, loops, tol);
}

/// `n` copies of `b` rotated by 2π/n about frame.z, as faces of one open shell of a solid;
/// `replace` swaps copy k for another surface (a perturbed blade).
inline SolidId blade_ring(Model& m, const Frame& frame, int n, const BSplineSurface& b,
                          const Tolerance& tol, int replace_at = -1,
                          const BSplineSurface* replacement = nullptr) {
    const SolidId solid = m.add_solid();
    const ShellId shell = m.add_shell(solid, false);
    Transform place = Transform::Identity();
    place.linear().col(0) = frame.x();
    place.linear().col(1) = frame.y();
    place.linear().col(2) = frame.z();
    place.translation() = frame.origin();
    for (int k = 0; k < n; ++k) {
        Transform rot = Transform::Identity();
        rot.rotate(Eigen::AngleAxisd(2 * kPi * k / n, Vector3::UnitZ()));
        const BSplineSurface& base = (k == replace_at && replacement) ? *replacement : b;
        const BSplineSurface s = std::get<BSplineSurface>(transformed(Surface(base), place * rot));
        add_bspline_patch(m, shell, s, tol);
    }
    return solid;
}

}  // namespace symmetry_parts
