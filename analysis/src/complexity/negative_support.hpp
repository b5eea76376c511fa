#pragma once

// Helpers shared by the negative-metric sources: locations, face normals, angle tests.

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/queries.hpp"

#include "blend_groups.hpp"

namespace brepscope::analysis::detail {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;

/// The point at the middle of an edge's range (its vertex for a degenerate edge).
inline Point3 edge_middle(const topology::Model& m, topology::EdgeId e) {
    const topology::Edge& ed = m.edge(e);
    if (!m.contains(ed.curve))
        return m.vertex(ed.start).point;
    return point(m.curve(ed.curve), 0.5 * (ed.range.lo + ed.range.hi));
}

/// A point on a face's boundary: the middle of its first model edge, else its first vertex.
inline Point3 face_point(const topology::Model& m, topology::FaceId f) {
    const std::vector<topology::EdgeId> es = topology::face_edges(m, f);
    for (const topology::EdgeId e : es) {
        if (!topology::is_seam(m, e) && !topology::is_degenerate(m, e))
            return edge_middle(m, e);
    }
    if (!es.empty())
        return edge_middle(m, es.front());
    for (const topology::LoopId l : topology::face_loops(m, f)) {
        if (m.contains(m.loop(l).vertex))
            return m.vertex(m.loop(l).vertex).point;
    }
    return Point3::Zero();
}

/// The outward normal of face f at (near) point p, the face facing as `sides` says.
inline std::optional<Vector3> face_normal_at(const topology::Model& m, topology::FaceId f,
                                             const Point3& p, const Tolerance& tol,
                                             const measures::FaceSides& sides) {
    const Surface& s = m.face_surface(f);
    const SurfaceProjection pr = project(s, p, tol);
    auto n = unit_normal(s, pr.u, pr.v, tol);
    if (n && !sides.along_surface_normal(m, f))
        *n = -*n;
    return n;
}

/// |a − b| within the rules' angle tolerance (degrees), read at tol's angular resolution.
inline bool near_degrees(double a, double b, const Tolerance& tol) {
    return measures::within_degrees(a, b, kBlendAngleToleranceDegrees, tol);
}
/// 90, 180 or 270 within the tolerance.
inline bool cartesian_degrees(double a, const Tolerance& tol) {
    return near_degrees(a, 90.0, tol) || near_degrees(a, 180.0, tol) || near_degrees(a, 270.0, tol);
}

/// A model edge: not a seam, not degenerate, with a curve.
inline bool model_edge(const topology::Model& m, topology::EdgeId e) {
    return !topology::is_seam(m, e) && !topology::is_degenerate(m, e) &&
           m.contains(m.edge(e).curve);
}

/// Dihedral angles of a model's edges, measured once each at the edge middle, each face
/// facing as `sides` says (the caller's measures::FaceSides of the model, which must outlive
/// the cache: one per analysed model, so each face's side is measured once).
class DihedralCache {
  public:
    DihedralCache(const topology::Model& m, const Tolerance& tol, const measures::FaceSides& sides)
        : m_(m),
          tol_(tol),
          sides_(sides),
          done_(m.edge_capacity(), false),
          value_(m.edge_capacity()) {}
    std::optional<double> operator()(topology::EdgeId e) {
        if (!done_[e.index()]) {
            done_[e.index()] = true;
            if (model_edge(m_, e))
                value_[e.index()] = measures::dihedral_angle(m_, e, tol_, sides_);
        }
        return value_[e.index()];
    }

  private:
    const topology::Model& m_;
    const Tolerance& tol_;
    const measures::FaceSides& sides_;
    std::vector<bool> done_;
    std::vector<std::optional<double>> value_;
};

}  // namespace brepscope::analysis::detail
