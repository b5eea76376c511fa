#pragma once

#include "brepscope/kernel/topology/builders.hpp"

namespace brepscope::topology {

/// A casing about frame.z (the symmetry paper's Figure 7): an inner ring (radii r0 < r1)
/// and an outer ring (r2 < r3), both from z = 0 to `height`, joined by `struts` radial
/// struts of rectangular section (|y| <= strut_half_width, |z − height/2| <=
/// strut_half_height in strut 0's frame, strut 0 along frame.x). Each strut is hollow: a
/// blind rectangular void (void_half_width, void_half_height) runs from the outer ring's
/// outside (r3) in to the inner ring's outside (r1), where its end lies on the inner ring's
/// cylinder. Strut k is strut 0 turned by 2πk / struts. Seams and the rings' circle
/// vertices sit at π / struts, between struts 0 and 1.
struct StrutCasingSpec {
    double r0 = 30, r1 = 35, r2 = 60, r3 = 65, height = 20;
    int struts = 14;
    double strut_half_width = 4, strut_half_height = 6;
    double void_half_width = 2, void_half_height = 3;
};

/// Faces in order: bore (r0), inner ring bottom and top, r1 (an inner loop per strut
/// root), r2 (per strut root), r3 (per void mouth), outer ring bottom and top; then per
/// strut: side +y, top, side −y, bottom, void side +y, void top, void side −y, void bottom,
/// void end (on the r1 cylinder). Throws GeometryError on bad dimensions or struts too wide
/// for their sector.
SolidId make_strut_casing(Model& m, const Frame& frame, const StrutCasingSpec& spec,
                          const BuildOptions& options = {});

}  // namespace brepscope::topology
