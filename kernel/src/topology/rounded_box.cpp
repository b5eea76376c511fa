#include "brepscope/kernel/topology/rounded_box.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "brepscope/kernel/geometry_error.hpp"
#include "shell_assembler.hpp"

namespace brepscope::topology {

namespace {

[[noreturn]] void invalid(const std::string& what) {
    throw GeometryError(GeometryErrorKind::invalid_parameter, what);
}

struct Box {
    std::array<double, 3> d;
    double r;
    static int bit(int c, int k) { return (c >> k) & 1; }
    static double sign(int c, int k) { return bit(c, k) ? 1.0 : -1.0; }
    static Vector3 axis(int k) { return Vector3::Unit(k); }
    /// The box corner c (bit k: low or high side of axis k).
    Vector3 corner(int c) const {
        Vector3 v;
        for (int k = 0; k < 3; ++k) {
            v[k] = bit(c, k) ? d[static_cast<std::size_t>(k)] : 0.0;
        }
        return v;
    }
    /// Corner c moved inward by r along the axes in `mask`.
    Vector3 inset(int c, int mask) const {
        Vector3 v = corner(c);
        for (int k = 0; k < 3; ++k) {
            if (bit(mask, k)) {
                v[k] -= sign(c, k) * r;
            }
        }
        return v;
    }
    /// The corners of face (k, s) in cyclic order about the axis k.
    static std::array<int, 4> face_corners(int k, int s) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        std::array<int, 4> out{};
        const std::array<std::pair<int, int>, 4> ab = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
        for (std::size_t i = 0; i < 4; ++i) {
            out[i] = (s << k) | (ab[i].first << a) | (ab[i].second << b);
        }
        return out;
    }
    Plane face_plane(int k, int s, const detail::ShellAssembler& as) const {
        const Vector3 o = corner(s << k);
        return Plane(Frame(as.world(o), as.world_dir((s ? 1.0 : -1.0) * axis(k)),
                           as.world_dir(axis((k + 1) % 3))));
    }
};

void check_radius(double dx, double dy, double dz, double r) {
    if (!(dx > 0.0) || !(dy > 0.0) || !(dz > 0.0)) {
        invalid("box sides must be positive");
    }
    if (!(r > 0.0) || !(2.0 * r < std::min({dx, dy, dz}))) {
        invalid("fillet radius must be in (0, half the smallest side)");
    }
}

}  // namespace

SolidId make_rounded_box(Model& m, const Frame& frame, double dx, double dy, double dz,
                         double radius, const BuildOptions& options) {
    check_radius(dx, dy, dz, radius);
    const Box box{{dx, dy, dz}, radius};
    const double r = radius;
    detail::ShellAssembler as(m, frame, options);
    constexpr int kAll = 7;
    // V[c][k]: the vertex of face k at corner c (the inset corner pushed back out along k).
    std::array<std::array<VertexId, 3>, 8> v;
    for (int c = 0; c < 8; ++c) {
        for (int k = 0; k < 3; ++k) {
            v[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)] =
                as.vertex(box.inset(c, kAll & ~(1 << k)));
        }
    }
    auto V = [&](int c, int k) {
        return v[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)];
    };
    for (int j = 0; j < 3; ++j) {
        for (int c = 0; c < 8; ++c) {
            if (!Box::bit(c, j)) {
                for (int k = 0; k < 3; ++k) {
                    if (k != j) {
                        as.line(V(c, k), V(c | (1 << j), k));
                    }
                }
            }
        }
    }
    for (int c = 0; c < 8; ++c) {
        for (int k1 = 0; k1 < 3; ++k1) {
            for (int k2 = k1 + 1; k2 < 3; ++k2) {
                as.arc(V(c, k1), V(c, k2), box.inset(c, kAll));
            }
        }
    }
    // Planar faces, then the cylinders along each edge, then the sphere octants.
    for (int k = 0; k < 3; ++k) {
        for (int s = 0; s < 2; ++s) {
            std::vector<VertexId> cycle;
            for (const int c : Box::face_corners(k, s)) {
                cycle.push_back(V(c, k));
            }
            as.face(box.face_plane(k, s, as), cycle, (s ? 1.0 : -1.0) * Box::axis(k));
        }
    }
    for (int j = 0; j < 3; ++j) {
        const int k1 = (j + 1) % 3, k2 = (j + 2) % 3;
        for (int c = 0; c < 8; ++c) {
            if (Box::bit(c, j)) {
                continue;
            }
            const int c1 = c | (1 << j);
            const Vector3 out = Box::sign(c, k1) * Box::axis(k1) + Box::sign(c, k2) * Box::axis(k2);
            const CylindricalSurface cyl(
                Frame(as.world(box.inset(c, kAll)), as.world_dir(Box::axis(j)), as.world_dir(-out)),
                r);
            as.face(cyl, {V(c, k1), V(c1, k1), V(c1, k2), V(c, k2)}, out);
        }
    }
    for (int c = 0; c < 8; ++c) {
        const Vector3 horizontal = Box::sign(c, 0) * Box::axis(0) + Box::sign(c, 1) * Box::axis(1);
        const SphericalSurface sphere(
            Frame(as.world(box.inset(c, kAll)), as.world_dir(Box::sign(c, 2) * Box::axis(2)),
                  as.world_dir(-horizontal)),
            r);
        detail::FaceSpec spec;
        spec.pole = V(c, 2);
        as.face(sphere, {V(c, 0), V(c, 1), V(c, 2)}, horizontal + Box::sign(c, 2) * Box::axis(2),
                spec);
    }
    return as.solid();
}

SolidId make_box_with_rounded_edges(Model& m, const Frame& frame, double dx, double dy, double dz,
                                    double radius, std::span<const BoxEdge> edges,
                                    const BuildOptions& options) {
    check_radius(dx, dy, dz, radius);
    const Box box{{dx, dy, dz}, radius};
    // Each rounded edge by its low corner (bit axis = 0) and the corner table.
    std::vector<int> low_corner;
    std::array<int, 8> at_corner;
    at_corner.fill(-1);
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const BoxEdge& e = edges[i];
        if (e.axis < 0 || e.axis > 2 || (e.side_a != 0 && e.side_a != 1) ||
            (e.side_b != 0 && e.side_b != 1)) {
            invalid("box edge: axis must be 0..2 and sides 0 or 1");
        }
        const int a = e.axis == 0 ? 1 : 0, b = e.axis == 2 ? 1 : 2;
        const int c0 = (e.side_a << a) | (e.side_b << b);
        low_corner.push_back(c0);
        for (const int c : {c0, c0 | (1 << e.axis)}) {
            if (at_corner[static_cast<std::size_t>(c)] >= 0) {
                invalid("rounded box edges must not share a corner");
            }
            at_corner[static_cast<std::size_t>(c)] = static_cast<int>(i);
        }
    }
    detail::ShellAssembler as(m, frame, options);
    for (int k = 0; k < 3; ++k) {
        for (int s = 0; s < 2; ++s) {
            const std::array<int, 4> corners = Box::face_corners(k, s);
            std::vector<VertexId> cycle;
            // Arc corners: the two vertices and the arc centre, to join them by an arc.
            std::vector<std::pair<std::size_t, Vector3>> arcs;
            for (std::size_t i = 0; i < 4; ++i) {
                const int c = corners[i];
                const int ei = at_corner[static_cast<std::size_t>(c)];
                if (ei < 0) {
                    cycle.push_back(as.vertex(box.corner(c)));
                    continue;
                }
                const int j = edges[static_cast<std::size_t>(ei)].axis;
                if (j != k) {
                    // The face is trimmed along the rounded edge: the corner moves inward
                    // along the third axis.
                    cycle.push_back(as.vertex(box.inset(c, 1 << (3 - j - k))));
                    continue;
                }
                // An end face: the corner becomes a quarter circle about the inset corner.
                const int t1 = (k + 1) % 3, t2 = (k + 2) % 3;
                const Vector3 centre = box.inset(c, (1 << t1) | (1 << t2));
                // p1 lies on the side where axis t1 is at its box side, p2 on the other.
                const Vector3 p1 = box.inset(c, 1 << t2);
                const Vector3 p2 = box.inset(c, 1 << t1);
                // First the one nearer the previous corner (the loop comes from there).
                const Vector3 prev = box.corner(corners[(i + 3) % 4]);
                const bool p1_first = (p1 - prev).norm() < (p2 - prev).norm();
                arcs.emplace_back(cycle.size(), centre);
                cycle.push_back(as.vertex(p1_first ? p1 : p2));
                cycle.push_back(as.vertex(p1_first ? p2 : p1));
            }
            for (std::size_t i = 0; i < cycle.size(); ++i) {
                const VertexId a = cycle[i], b = cycle[(i + 1) % cycle.size()];
                bool is_arc = false;
                for (const auto& [at, centre] : arcs) {
                    if (at == i) {
                        as.arc(a, b, centre);
                        is_arc = true;
                    }
                }
                if (!is_arc) {
                    as.line(a, b);
                }
            }
            as.face(box.face_plane(k, s, as), cycle, (s ? 1.0 : -1.0) * Box::axis(k));
        }
    }
    constexpr int kAll = 7;
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const int j = edges[i].axis;
        const int k1 = (j + 1) % 3, k2 = (j + 2) % 3;
        const int c0 = low_corner[i], c1 = c0 | (1 << j);
        const int ends = kAll & ~(1 << j);
        auto on_face = [&](int c, int k) { return as.vertex(box.inset(c, ends & ~(1 << k))); };
        const Vector3 out = Box::sign(c0, k1) * Box::axis(k1) + Box::sign(c0, k2) * Box::axis(k2);
        const CylindricalSurface cyl(
            Frame(as.world(box.inset(c0, ends)), as.world_dir(Box::axis(j)), as.world_dir(-out)),
            radius);
        as.face(cyl, {on_face(c0, k1), on_face(c1, k1), on_face(c1, k2), on_face(c0, k2)}, out);
    }
    return as.solid();
}

}  // namespace brepscope::topology
