#pragma once

#include <span>
#include <vector>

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
    double dihedral = 0.0;      ///< step 4: of `edge`, about 180 degrees
};

/// Section 3.2.5's four steps: for each small vertex angle of a face F at vertex v, each
/// face G across one of F's two edges at v whose dihedral angle with F is 90 degrees, the
/// edge e of G at v that F does not use, counted when its dihedral angle is 180 degrees
/// (angles within kBlendAngleToleranceDegrees). An intersection is its edge e: the same
/// tangential edge capped at both ends, or found through both side faces, is one instance
/// (the first finding is kept). Ordered by edge id.
std::vector<TangentialIntersection> tangential_intersections(
    const topology::Model& model, std::span<const SmallVertexAngle> small_angles,
    const Tolerance& tol);

}  // namespace brepscope::analysis
