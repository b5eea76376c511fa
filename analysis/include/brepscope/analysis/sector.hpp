#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "brepscope/analysis/pattern.hpp"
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

/// The surfaces a half-plane through `axis` may cut, because the cut curve has a closed
/// form: a plane normal to the axis (a radial line), a cylinder or cone about it (a line),
/// a sphere centred on it or a torus about it (a circle arc), a surface of revolution about
/// it whose profile lies in a half-plane through it (that profile, turned). Other
/// axisymmetric surfaces (B-spline and offset surfaces) are not cut.
bool cuttable_surface(const Surface& s, const Axis& axis, const Tolerance& tol);

/// The wedge of pattern instance `instance` (0-based) of a full-circle pattern: from the
/// cut half-plane before the instance, midway between it and the previous one, by `step`.
Wedge pattern_wedge(const Pattern& pattern, std::size_t instance);

/// A start angle near `preferred` at which both half-planes of a wedge of `span` cross
/// only faces on cuttable surfaces and pass no vertex: `preferred` itself when it is clear
/// of them by a hundredth of `window`, else the middle of the widest clear interval of
/// [preferred - window/2, preferred + window/2]. A face's angular extent is read from its
/// boundary (angular_extent). nullopt, with the faces in the way, when nothing is clear.
std::optional<double> clear_cut_start(const topology::Model& model, topology::SolidId solid,
                                      const Axis& axis, double preferred, double span,
                                      double window, const Tolerance& tol,
                                      SectorProblem* why = nullptr);

/// Cuts `solid` of `model` along the half-planes through `axis` at the wedge's two ends and
/// keeps what lies between them, closed by planar faces on the half-planes, as a solid the
/// validator finds clean (docs/sector.md). Each half-plane may cross only faces on
/// cuttable surfaces, and not through a vertex: clear_cut_start finds such angles. The
/// problem instead when a half-plane crosses another face, meets a pole or an apex, or the
/// topology it meets is one the cut does not handle (a solid with voids, a face it crosses
/// without meeting the face's boundary).
SectorResult cut_sector(const topology::Model& model, topology::SolidId solid, const Axis& axis,
                        const Wedge& wedge, const Tolerance& tol);

/// The sector of one instance of a full-circle pattern: pattern_wedge, its start moved by
/// clear_cut_start within the gap between the instance and the previous one (the whole step
/// when the instances overlap angularly), then cut_sector.
SectorResult pattern_sector(const topology::Model& model, topology::SolidId solid, const Axis& axis,
                            const Pattern& pattern, std::size_t instance, const Tolerance& tol);

/// Why turning the solid by 2π/order about the axis does not give it back (nullopt: it
/// does, so 2π/order of it stands for the whole): a face in no group that is not
/// axisymmetric (a keyway), a group that is not a full circle, or a full circle whose copies
/// are not a multiple of `order`. Group numbers are those of `symmetry`.
std::optional<std::string> repeat_breaker(const SolidSymmetry& symmetry, std::size_t order);

/// Which sector to cut and what it will stand for.
struct SectorPlan {
    std::size_t order = 0;               ///< the sector spans 2π / order
    std::optional<std::size_t> pattern;  ///< the pattern whose instance it holds
    Wedge preferred;                     ///< start where clear_cut_start begins looking
    double window = 0.0;                 ///< ... and how far it may move it
    /// Why the part does not repeat every 2π / order (repeat_breaker); nullopt: it does.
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

/// clear_cut_start from the plan's preferred start, then cut_sector.
SectorResult cut_planned_sector(const topology::Model& model, topology::SolidId solid,
                                const Axis& axis, const SectorPlan& plan, const Tolerance& tol);

}  // namespace brepscope::analysis
