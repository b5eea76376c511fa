#pragma once

#include "brepscope/kernel/topology/builders.hpp"

namespace brepscope::topology {

/// A blade's cross-section in the hub's top plane (frame x, y): the region between two
/// concentric arcs about `center`, radii inner_radius < outer_radius, from start_angle to
/// end_angle (radians, counter-clockwise, less than a half turn), closed by two straight
/// ends along the radii at those angles.
struct BladeSection {
    Point2 center = Point2::Zero();
    double inner_radius = 0.0;
    double outer_radius = 0.0;
    double start_angle = 0.0;
    double end_angle = 0.0;
};

struct BladedHubSpec {
    double hub_radius = 0.0;  ///< the disk about frame.z, z from 0 to hub_height
    double hub_height = 0.0;
    BladeSection section;  ///< of blade 0
    double blade_height = 0.0;
    int blades = 1;
};

/// A hub disk with `blades` blades standing on its top face (a circular pattern of a NURBS
/// feature). Blade k is blade 0 rotated by 2πk / blades about frame.z: its curves and
/// surfaces are blade 0's transformed, so knot vectors and weights are equal and poles map
/// onto each other by the rotation. Each blade is a right prism over its section: its two
/// curved sides are ruled NURBS surfaces (rational quadratic along the arc — exact — and
/// degree 1 up the blade), its ends and tip planar; its root and tip arcs are rational
/// B-spline curves. Faces in order: hub bottom, hub top (one inner loop per blade root),
/// hub rim (a seamed cylinder), then per blade: inner side, outer side, start end, end end,
/// tip. Throws GeometryError on bad dimensions, a section leaving the hub's top face or
/// reaching its axis, or blades too wide for their 2π / blades sector.
SolidId make_bladed_hub(Model& m, const Frame& frame, const BladedHubSpec& spec,
                        const BuildOptions& options = {});

}  // namespace brepscope::topology
