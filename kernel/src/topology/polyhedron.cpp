#include "brepscope/kernel/topology/polyhedron.hpp"

#include <map>
#include <string>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope::topology {

namespace {

[[noreturn]] void invalid(const std::string& what) {
    throw GeometryError(GeometryErrorKind::invalid_parameter, what);
}

// Newell's normal of a polygon (area-weighted: its length is the polygon's area): exact for
// planar polygons, the best-fit normal otherwise.
Vector3 newell_normal(std::span<const Point3> points, const std::vector<std::size_t>& face) {
    Vector3 n = Vector3::Zero();
    for (std::size_t i = 0; i < face.size(); ++i) {
        const Point3& a = points[face[i]];
        const Point3& b = points[face[(i + 1) % face.size()]];
        n += a.cross(b);
    }
    return 0.5 * n;
}

}  // namespace

SolidId make_polyhedron(Model& m, std::span<const Point3> points,
                        std::span<const std::vector<std::size_t>> faces,
                        const BuildOptions& options) {
    const Tolerance& tol = options.tolerance;
    // Each directed side once, and its reverse once.
    std::map<std::pair<std::size_t, std::size_t>, int> sides;
    for (const std::vector<std::size_t>& face : faces) {
        if (face.size() < 3) {
            invalid("polyhedron face with fewer than 3 points");
        }
        for (std::size_t i = 0; i < face.size(); ++i) {
            if (face[i] >= points.size()) {
                invalid("polyhedron face index out of range");
            }
            ++sides[{face[i], face[(i + 1) % face.size()]}];
        }
    }
    for (const auto& [side, uses] : sides) {
        const auto back = sides.find({side.second, side.first});
        if (uses != 1 || back == sides.end() || back->second != 1) {
            invalid("polyhedron side " + std::to_string(side.first) + "-" +
                    std::to_string(side.second) + " is not shared by exactly two faces");
        }
    }
    for (const std::vector<std::size_t>& face : faces) {
        const Vector3 n = newell_normal(points, face);
        if (tol.is_zero(n.norm())) {
            invalid("polyhedron face encloses no area");
        }
        const Vector3 u = n.normalized();
        for (const std::size_t k : face) {
            if (!tol.is_zero(u.dot(points[k] - points[face[0]]))) {
                invalid("polyhedron face is not planar");
            }
        }
    }

    const SolidId solid = m.add_solid();
    const ShellId shell = m.add_shell(solid, true);
    std::vector<VertexId> v;
    v.reserve(points.size());
    for (const Point3& p : points) {
        v.push_back(m.add_vertex(p));
    }
    std::map<std::pair<std::size_t, std::size_t>, EdgeId> edges;
    for (const std::vector<std::size_t>& face : faces) {
        LoopSpec loop;
        for (std::size_t i = 0; i < face.size(); ++i) {
            const std::size_t a = face[i], b = face[(i + 1) % face.size()];
            const auto key = std::minmax(a, b);
            auto it = edges.find(key);
            if (it == edges.end()) {
                it = edges.emplace(key, add_line_edge(m, v[key.first], v[key.second])).first;
            }
            loop.coedges.push_back({it->second, a < b, std::nullopt});
        }
        const Point3& o = points[face[0]];
        const Vector3 n = newell_normal(points, face).normalized();
        const Vector3 x = points[face[1]] - o;
        const SurfaceId s = m.add_surface(Plane(Frame(o, n, x - x.dot(n) * n)));
        add_face_from_loops(m, shell, s, true, std::span<const LoopSpec>(&loop, 1), tol);
    }
    return solid;
}

}  // namespace brepscope::topology
