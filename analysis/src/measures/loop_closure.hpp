#pragma once

// Closing the loops a file leaves open: a loop once round a periodic direction closed
// through the face's pole, and a gap where the file leaves an edge out, closed along the
// neighbouring face's surface.

#include <optional>
#include <vector>

#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"
#include "periods.hpp"

namespace brepscope::analysis::measures::detail {

using topology::FaceId;
using topology::Model;
using topology::VertexId;

// Closes a loop that runs once round the periodic coordinate `dir` through the pole of the
// face: a straight cut from the loop's end to the singular line, along it (all at the
// pole's node) back above the loop's start, and a cut down to the start. The pole is the
// one at a vertex loop of the face, else the one that orients the loop as the face's
// single boundary must be (counter-clockwise in (u, v) about the face normal).
bool close_at_pole(const Model& m, FaceId f, const ModelSampling& sampling, const Tolerance& tol,
                   const detail::Periods& per, const std::vector<DomainLoop>& holes,
                   DomainLoop& dl);

// How a gap in a loop is closed: the curve it runs along, the face whose surface that is, and
// the area the polygon of the curve leaves in doubt.
struct GapClosure {
    std::vector<Point2> uv;  ///< the closing curve's inner points, from the gap's start
    double area_uncertainty = 0.0;
    FaceId along;  ///< the face whose surface it lies on
};

// The gap of face f's loop from `from` (at vertex a) to `to` (at vertex b), closed along the
// intersection of f's surface s with that of another face having both vertices (the method
// and its limits are at the definition); nullopt when no such face closes it.
std::optional<GapClosure> close_gap(const Model& m, FaceId f, const Surface& s,
                                    const detail::Periods& per, const Point2& from,
                                    const Point2& to, VertexId a, VertexId b, const Tolerance& tol);

}  // namespace brepscope::analysis::measures::detail
