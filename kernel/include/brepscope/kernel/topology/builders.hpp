#pragma once

#include <optional>
#include <span>
#include <vector>

#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology {

// ---------------------------------------------------------------------------------------
// General construction: faces from loops of existing edges.
// ---------------------------------------------------------------------------------------

/// One coedge of a loop being built; a missing p-curve is computed with
/// pcurve_on_surface() when the edge's curve allows it.
struct CoedgeSpec {
    EdgeId edge;
    bool forward = true;
    std::optional<PCurve> pcurve;
};

struct LoopSpec {
    std::vector<CoedgeSpec> coedges;
    bool outer = true;
};

/// Adds a face of `shell` on `surface` bounded by `loops`. P-curves (given or computed) are
/// moved by whole periods so that each starts where the previous one ended: the two uses
/// of a seam land on the two sides of the periodic domain, as STEP exporters write them.
FaceId add_face_from_loops(Model& m, ShellId shell, SurfaceId surface, bool same_sense,
                           std::span<const LoopSpec> loops, const Tolerance& tol);

/// A straight edge from a to b: Line(a, b − a) over [0, 1].
EdgeId add_line_edge(Model& m, VertexId a, VertexId b);
/// An arc of `circle` from parameter t0 (at a) to t1 (at b); t1 < t0 runs against the
/// circle (same_sense false). |t1 − t0| = 2π with a == b is a full circle.
EdgeId add_arc_edge(Model& m, VertexId a, VertexId b, const Circle& circle, double t0, double t1);

// ---------------------------------------------------------------------------------------
// Solids. Each builder adds one solid with one closed shell, faces pointing out, written
// as STEP exporters write them: a seam edge on every periodic face (at u = 0 of the
// surface), pole vertices at sphere poles and cone apices, with a degenerate edge there
// unless `degenerate_pole_edges` is off (then the loop passes through the pole vertex, as
// exporters without degenerate edges write it).
// ---------------------------------------------------------------------------------------

struct BuildOptions {
    bool degenerate_pole_edges = true;
    Tolerance tolerance;
};

/// The box [0, dx] × [0, dy] × [0, dz] in `frame`: 6 planes, 12 lines, 8 vertices.
SolidId make_box(Model& m, const Frame& frame, double dx, double dy, double dz,
                 const BuildOptions& options = {});
/// Radius r about frame.z from z = 0 to z = height: 3 faces, 3 edges (one seam), 2 vertices.
SolidId make_cylinder(Model& m, const Frame& frame, double radius, double height,
                      const BuildOptions& options = {});
/// A cone or frustum about frame.z: radius `base_radius` at z = 0, `top_radius` at
/// z = height (either may be 0: an apex). Cone: 2 faces, 3 edges (circle, seam,
/// degenerate), 2 vertices.
SolidId make_cone(Model& m, const Frame& frame, double base_radius, double top_radius,
                  double height, const BuildOptions& options = {});
/// A sphere about frame.origin: 1 face, 3 edges (a meridian seam and two degenerate edges),
/// 2 pole vertices.
SolidId make_sphere(Model& m, const Frame& frame, double radius, const BuildOptions& options = {});
/// A torus about frame.z: 1 face, 2 seams (a meridian and the outer equator), 1 vertex.
SolidId make_torus(Model& m, const Frame& frame, double major_radius, double minor_radius,
                   const BuildOptions& options = {});

/// A 2D profile segment, from `start` to the next segment's start (cyclically): a straight
/// line, or an arc about `arc_center` turning counter-clockwise (`ccw`) or clockwise. A
/// loop of a single arc segment is a full circle.
struct ProfileSegment {
    Point2 start;
    std::optional<Point2> arc_center;
    bool ccw = true;
};
using ProfileLoop = std::vector<ProfileSegment>;
inline ProfileSegment line_from(const Point2& start) {
    return {start, std::nullopt, true};
}
inline ProfileSegment arc_from(const Point2& start, const Point2& center, bool ccw = true) {
    return {start, center, ccw};
}

/// Extrudes a planar profile in frame's (x, y) plane by `height` (> 0) along frame.z.
/// loops[0] is the outer boundary, the others holes; orientations are normalised. Lines give
/// planar side faces, arcs cylindrical ones (a full circle: a cylinder with a seam).
SolidId make_extrusion(Model& m, const Frame& frame, std::span<const ProfileLoop> loops,
                       double height, const BuildOptions& options = {});

/// Revolves a closed profile a full turn about frame.z. Profile points are (r, z): r along
/// frame.x (r >= 0), z along frame.z; segments lying on the axis are dropped and their
/// vertices become poles. Lines give planes, cylinders or cones, arcs spheres (centre on the
/// axis) or tori; each non-planar face has the profile segment as its seam.
SolidId make_revolution(Model& m, const Frame& frame, const ProfileLoop& profile,
                        const BuildOptions& options = {});

// More builders, each in its own header: polyhedron.hpp (planar polyhedra), patterns.hpp
// (circular and linear patterns of profile loops); exact NURBS arcs and ruled surfaces in
// ../nurbs_construction.hpp. Builders of particular parts (rounded boxes, a bladed hub, a
// strut casing, the test parts) are in the fixtures library (brepscope/fixtures/builders).

}  // namespace brepscope::topology
