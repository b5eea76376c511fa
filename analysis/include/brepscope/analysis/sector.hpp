#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// The directions about an axis from `start` counter-clockwise by `span` (radians, angles
/// as AxisFrame::about(axis) measures them; 0 < span < 2π).
struct Wedge {
    double start = 0.0;
    double span = 0.0;
};

/// Why a sector cannot be cut, and the faces (of the input model) that stop it.
struct SectorProblem {
    std::string reason;
    std::vector<topology::FaceId> faces;
};

/// One solid cut down to a wedge: the faces inside it, the faces the two half-planes
/// crossed trimmed along their meridians, and one planar cut face (or several, when the
/// section has several regions) on each half-plane.
struct Sector {
    topology::Model model;  ///< the sector solid alone, compacted
    topology::SolidId solid;
    Wedge wedge;
    std::size_t faces_inside = 0;   ///< input faces wholly inside the wedge, kept as they were
    std::size_t faces_crossed = 0;  ///< input faces a half-plane crossed, kept trimmed
    /// The planar faces on the half-plane at wedge.start ([0]) and at its end ([1]), ids of
    /// `model`.
    std::array<std::vector<topology::FaceId>, 2> cut_faces;
};

struct SectorResult {
    std::optional<Sector> sector;
    SectorProblem problem;  ///< when there is no sector
};

/// Which sector to cut and what it will stand for.
struct SectorPlan {
    std::size_t order = 0;               ///< the sector spans 2π / order
    std::optional<std::size_t> pattern;  ///< the pattern whose instance it holds
    Wedge preferred;                     ///< start where the search for a clear cut begins
    double window = 0.0;                 ///< ... and how far it may move it
    /// Why the part does not repeat every 2π / order; nullopt: it does.
    std::optional<std::string> not_repeating;
    /// The sector is one of the whole sectors outside a non-axisymmetric feature's span
    /// (the cyclic region the paper's Figure 12 keeps), not a repeating unit of the part.
    bool outside_feature = false;
    /// The faces in no group that are not axisymmetric (symmetry's face ids): what keeps
    /// the part from repeating, when anything does.
    std::vector<topology::FaceId> features;
};

/// The sector of `pattern` (its step), or by default the one that repeats every full-circle
/// group: 2π / gcd of their copies (the common sector of mixed orders), placed at the
/// instance of the pattern of fewest copies that it repeats, or where a non-axisymmetric
/// feature leaves a whole sector free. nullopt, with the reason, when no group is a full
/// circle, the orders share no rotation but the full turn, or `pattern` is not a full
/// circle.
std::optional<SectorPlan> plan_sector(const SolidSymmetry& symmetry,
                                      std::optional<std::size_t> pattern,
                                      SectorProblem* why = nullptr);

/// The plan's sector: the start moved within the window, from the preferred one, to where
/// both half-planes cross only faces they can cut and pass no vertex, then the cut
/// (docs/sector.md).
SectorResult cut_planned_sector(const topology::Model& model, topology::SolidId solid,
                                const Axis& axis, const SectorPlan& plan, const Tolerance& tol);

}  // namespace brepscope::analysis
