#pragma once

#include <span>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// A small vertex angle of a face (the input of Section 3.2.5's first step, reused from the
/// bad-angles metric).
struct SmallVertexAngle {
    topology::FaceId face;
    topology::VertexId vertex;
    topology::HalfEdgeId incoming, outgoing;  ///< the two half-edges of `face` at `vertex`
    double degrees = 0.0;
};

/// One tangential face intersection capped by a face with a small vertex angle.
struct TangentialIntersection {
    topology::EdgeId edge;  ///< step 3: the edge of the side face at the vertex, off the cap
    topology::FaceId cap;   ///< the face with the small vertex angle
    topology::VertexId vertex;
    topology::FaceId side;      ///< step 2: the face at 90 degrees to the cap
    double vertex_angle = 0.0;  ///< degrees
    double dihedral = 0.0;      ///< step 4: material angle of `edge`, about 0 or 360 degrees
};

/// Section 3.2.5's four steps: for each small vertex angle of a face F at vertex v, each
/// face G across one of F's two edges at v at "a 90 degree dihedral angle" with F, the edge
/// e of G at v that F does not use, counted when its "dihedral angle is 180 degrees". Both
/// angles are read as Section 3.2.2 defines an edge's angle, between the faces' normals
/// (within kBlendAngleToleranceDegrees): 90 is a material angle of 90 or 270 degrees, 180
/// one of 0 or 360 — faces tangent with opposite normals, the cusp that makes the capping
/// face's small angle (Figure 7 b). An intersection is its edge e: the same tangential edge
/// capped at both ends, or found through both side faces, is one instance (the first
/// finding is kept). Ordered by edge id. The dihedral angles are measured with each face
/// facing as `sides` says (the first overload: as its loops say).
std::vector<TangentialIntersection> tangential_intersections(
    const topology::Model& model, std::span<const SmallVertexAngle> small_angles,
    const Tolerance& tol);
std::vector<TangentialIntersection> tangential_intersections(
    const topology::Model& model, std::span<const SmallVertexAngle> small_angles,
    const Tolerance& tol, const measures::FaceSides& sides);

}  // namespace brepscope::analysis
