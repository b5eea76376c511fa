#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// Section 3.2, from the surface and the loop structure, seam edges ignored: a loop is
/// peripheral when every edge of it that is not a seam is a circle about the axis or a
/// degenerate edge (a pole). A face on an axisymmetric surface is axisymmetric when all its
/// loops are peripheral, pseudo-axisymmetric when the others are holes (they cross no seam
/// or pole and, on a plane, lie inside a peripheral circle), and non-axisymmetric
/// otherwise, as is every face on any other surface. Never returns `cyclic` (that needs
/// the other faces).
FaceClass axisymmetric_class(const topology::Model& model, topology::FaceId face, const Axis& axis,
                             const Tolerance& tol);

/// Rotation-invariant description of a face, for bucketing before the exact test: the
/// discrete part (surface kind, sense, non-seam edges per loop, curve kinds) must be equal,
/// the extents of the boundary vertices about the axis equal within the linear tolerance.
struct FaceSignature {
    std::vector<std::uint32_t> key;
    double r_min = 0.0, r_max = 0.0;  ///< distance of boundary vertices from the axis
    double h_min = 0.0, h_max = 0.0;  ///< their height along it
};

/// The paper's three-step test for pairs of faces (Table 1 on the surfaces through
/// rotations_between; then the boundary topology; then every edge's curve and end vertices
/// under the same rotation), with the per-face data cached. Seam edges are skipped: where a
/// periodic face's seam lies is a parametrisation choice.
class CyclicMatcher {
  public:
    /// Faces face the way their loops say (measures::FaceSides of `model`, its own).
    CyclicMatcher(const topology::Model& model, const Axis& axis, const Tolerance& tol);
    /// Faces face as `sides` says (which must outlive the matcher).
    CyclicMatcher(const topology::Model& model, const Axis& axis, const Tolerance& tol,
                  const measures::FaceSides& sides);
    ~CyclicMatcher();
    CyclicMatcher(const CyclicMatcher&) = delete;
    CyclicMatcher& operator=(const CyclicMatcher&) = delete;

    const FaceSignature& signature(topology::FaceId face);
    /// Same key and extents: a necessary condition for rotations() to find anything.
    bool same_signature(topology::FaceId a, topology::FaceId b);
    /// Every angle in [0, 2π), ascending, by which `a` rotated about the axis is `b`.
    std::vector<double> rotations(topology::FaceId a, topology::FaceId b);
    /// Whether rotating `a` by `angle` gives `b` (surface, boundary topology, curves).
    bool rotates_onto(topology::FaceId a, topology::FaceId b, double angle);
    /// The smallest angle 2π/k (k >= 2) by which a face maps onto itself, if any: a face
    /// on an axisymmetric surface with a cyclic boundary (a star-shaped end face).
    std::optional<double> self_rotation(topology::FaceId face);

  private:
    struct Boundary;
    const Boundary& boundary(topology::FaceId face);
    std::vector<double> candidate_angles(const Boundary& a, const Boundary& b, bool self);
    bool boundary_maps(const Boundary& a, const Boundary& b, double angle) const;
    /// Whether `a` rotated by `angle` faces the way `b` does (outward normals agree).
    bool same_orientation(const Boundary& a, const Boundary& b, double angle) const;
    /// Whether the surfaces of the faces along `ea`, rotated by `r`, are those along `eb`.
    bool same_surface_pair(topology::EdgeId ea, topology::EdgeId eb, const Transform& r) const;
    /// Whether edge `ea` rotated by `r` is `eb` although their curves are written
    /// differently: the same surface pair, and a's middle lands on b's curve.
    bool same_intersection(topology::EdgeId ea, topology::EdgeId eb, const Transform& r) const;

    const topology::Model& model_;
    Axis axis_;
    Tolerance tol_;
    std::unique_ptr<measures::FaceSides> own_sides_;
    const measures::FaceSides* sides_;
    std::vector<std::unique_ptr<Boundary>> cache_;
};

}  // namespace brepscope::analysis
