#pragma once

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology {

/// Gives a face that covers its whole closed surface, and has no edge loop, the seams that
/// every other part of brepscope reads (the convention of the kernel's builders):
///
/// - a sphere: one seam meridian at u = 0 from the south pole to the north pole, the two
///   poles as vertices, no degenerate edge;
/// - a torus (major radius > minor): the outer equator (v = 0) and the meridian at u = 0,
///   both closed seams through one vertex, each used twice by one loop.
///
/// Writers bound such faces in other ways: Open CASCADE writes a full sphere as one face
/// whose only bound is a VERTEX_LOOP at a pole; a face with no edge loop at all encloses no
/// (u, v) region that the measures could integrate. A vertex loop whose vertex lies where a
/// new vertex goes (a pole, the torus's seam crossing) is replaced by that vertex; any other
/// vertex loop stays. The p-curves run counter-clockwise about the face normal. Returns
/// false, and changes nothing, when the face has an edge loop or another kind of surface.
bool bound_closed_surface_face(Model& m, FaceId face, const Tolerance& tol);

}  // namespace brepscope::topology
