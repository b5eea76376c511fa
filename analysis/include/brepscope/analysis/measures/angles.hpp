#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis::measures {

// Definitions: vertex angles in the face's tangent plane, dihedral angles through the
// material, bad angles below 20 or above 340 degrees.
//
// Interior angle of a face at a vertex v of a loop, in [0, 360) degrees: in the face's
// tangent plane at v, the angle from the outgoing edge's tangent t_out to the reversed
// incoming tangent -t_in, counter-clockwise about the outward face normal n (out of the
// page below). Loops keep the material on their left, so the angle sweeps the material:
//
//     -t_in ^                                   (void)    | -t_in (the incoming edge
//           |  material                                   |  came down to v)
//           |  (90)                            <----------v   material
//           v-------> t_out                     t_out         (270: all but the quadrant
//     (box corner: in along x, out along y)       material     above and left of v)
//
// Dihedral angle of an edge at a curve parameter, in [0, 360) degrees, through the
// material. t_i is the direction in which half-edge i runs, n_i its face's outward normal,
// d_i = n_i x t_i the direction from the edge into face i (perpendicular to the edge, in
// the face's tangent plane). The angle is from d_1 to d_2 about -t_1:
//
//          face 1               d_1 <------ edge        90: convex box edge
//     ===============  n_1 ^                |            180: tangent faces
//           material       |   material     | d_2        270: concave (inner) edge
//                                           v   face 2
//
// Neither is measured across a seam or a degenerate edge (nullopt), nor where a face
// normal is undefined (a pole, an apex).
//
// The outward face normal is the surface normal or its opposite, as the FaceSides argument
// says (by default, each face's same_sense flag as written). The surface normal is Su x Sv
// normalised wherever the surface is regular, however short its derivatives are; only on a
// singular iso-line of the surface (a collapsed B-spline row, a sphere's pole, a cone's apex)
// or where Su x Sv vanishes is it the kernel's limit normal (unit_normal()). A derivative is
// a length per unit of parameter: at a regular point of a face narrower than the linear
// tolerance, or of a surface with a long knot range, the derivatives are shorter than that
// tolerance, and the point is still no pole.

/// Which way each face's outward normal points: along the surface normal Su x Sv or against
/// it. Default-constructed, every face's same_sense flag decides, as written. Constructed
/// for a model, each face's loops decide (FaceDomain::normal_along_uv: counter-clockwise in
/// (u, v) means along): the loops are shared with the neighbouring faces and run opposite
/// ways along every edge, while an exporter occasionally writes a face's same_sense against
/// them; Open CASCADE's shell fixing orients such a face by its loops too. A face whose
/// (u, v) domain cannot be built keeps its flag. Each face is measured on first use, from a
/// sampling of its own edges, and kept (so one object is not for concurrent use).
class FaceSides {
  public:
    FaceSides() = default;
    FaceSides(const topology::Model& model, const Tolerance& tol);
    /// Where `known(f)` gives face f's side (the loops' reading already made, as the mass
    /// properties make it for each face they measure), that one; else as above.
    using KnownSide = std::function<std::optional<bool>(topology::FaceId)>;
    FaceSides(const topology::Model& model, const Tolerance& tol, KnownSide known);
    /// Whether face f of `model` (the model given at construction, if one was) points along
    /// Su x Sv.
    bool along_surface_normal(const topology::Model& model, topology::FaceId f) const;

    /// The surface parameters (u, v) on its face of the point at curve parameter t of
    /// half-edge h: its p-curve's point, else the point projected. The angle metrics ask
    /// at the same edge points again and again (a vertex's angle, an edge's dihedral, from
    /// several metrics), so for the model and tolerance given at construction each answer is
    /// found once and kept.
    Point2 uv_on_face(const topology::Model& model, topology::HalfEdgeId h, double t,
                      const Tolerance& tol) const;

  private:
    const topology::Model* model_ = nullptr;
    Tolerance tol_;
    /// Every edge of the model sampled once, on the first face asked about (an edge's samples
    /// do not depend on which others are sampled with it, and sampling a face's edges alone
    /// still costs the model's size).
    mutable std::shared_ptr<const ModelSampling> sampling_;
    mutable std::vector<std::int8_t> side_;  ///< by face index: 0 unknown, +1 along, -1 against
    KnownSide known_;
    /// By (half-edge index, bits of t).
    mutable std::map<std::pair<std::uint32_t, std::uint64_t>, Point2> feet_;
};

/// The angular tolerance in degrees. The analyses compare measured angles with fixed limits
/// (a blend's 90 within 3 degrees, bad angles below 20, a sweep edge's type rounded at 135);
/// a measured angle within this of a limit is read as lying on it, so that round-off in
/// how a file writes its surfaces cannot move it across.
inline double angle_resolution_degrees(const Tolerance& tol) {
    return tol.angular() * 180.0 / std::numbers::pi;
}
/// |a - b| <= limit, the angles in degrees, read at the tolerance's resolution.
inline bool within_degrees(double a, double b, double limit, const Tolerance& tol) {
    return std::abs(a - b) <= limit + angle_resolution_degrees(tol);
}
/// a < limit (degrees), read at the tolerance's resolution.
inline bool below_degrees(double a, double limit, const Tolerance& tol) {
    return a < limit - angle_resolution_degrees(tol);
}
/// a > limit (degrees), read at the tolerance's resolution.
inline bool above_degrees(double a, double limit, const Tolerance& tol) {
    return a > limit + angle_resolution_degrees(tol);
}

/// Interior angle at the end vertex of `incoming` between it and the next half-edge of its
/// loop, in degrees.
std::optional<double> vertex_angle(const topology::Model& model, topology::HalfEdgeId incoming,
                                   const Tolerance& tol, const FaceSides& sides = {});
/// The same angle between `incoming` and any half-edge `outgoing` of the same face leaving
/// its end vertex (the sweep detection joins loop pieces across a seam this way).
std::optional<double> vertex_angle(const topology::Model& model, topology::HalfEdgeId incoming,
                                   topology::HalfEdgeId outgoing, const Tolerance& tol,
                                   const FaceSides& sides = {});

struct VertexAngle {
    topology::HalfEdgeId incoming, outgoing;
    topology::VertexId vertex;
    double degrees = 0.0;
};
/// Every measurable vertex angle of a loop, in loop order.
std::vector<VertexAngle> loop_vertex_angles(const topology::Model& model, topology::LoopId loop,
                                            const Tolerance& tol, const FaceSides& sides = {});

/// Dihedral angle of a manifold edge at edge-curve parameter t, in degrees.
std::optional<double> dihedral_angle(const topology::Model& model, topology::EdgeId edge, double t,
                                     const Tolerance& tol, const FaceSides& sides = {});
/// At the middle of the edge's range (where the complexity paper measures bad angles).
std::optional<double> dihedral_angle(const topology::Model& model, topology::EdgeId edge,
                                     const Tolerance& tol, const FaceSides& sides = {});

}  // namespace brepscope::analysis::measures
