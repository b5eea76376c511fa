#include "cartesian_edges.hpp"

#include <cmath>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

bool planar(const Model& m, FaceId f) {
    return std::holds_alternative<Plane>(m.face_surface(f));
}

}  // namespace

std::size_t count_cartesian_edges(const Model& m, const std::vector<EdgeId>& edges,
                                  const Tolerance& tol) {
    return count_cartesian_edges(m, edges, tol, measures::FaceSides(m, tol));
}

std::size_t count_cartesian_edges(const Model& m, const std::vector<EdgeId>& edges,
                                  const Tolerance& tol, const measures::FaceSides& sides) {
    static constexpr double kCartesian[] = {90.0, 180.0, 270.0};
    std::size_t n = 0;
    for (const EdgeId e : edges) {
        const std::vector<FaceId> fs = edge_faces(m, e);
        if (fs.size() != 2 || use_count(m, e) != 2 || !planar(m, fs[0]) || !planar(m, fs[1])) {
            continue;
        }
        const auto a = measures::dihedral_angle(m, e, tol, sides);
        if (!a) {
            continue;
        }
        for (const double c : kCartesian) {
            if (measures::within_degrees(*a, c, kCartesianAngleDegrees, tol)) {
                ++n;
                break;
            }
        }
    }
    return n;
}

}  // namespace brepscope::analysis
