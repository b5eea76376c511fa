#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "brepscope/analysis/axis_proposal.hpp"
#include "brepscope/analysis/face_class.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/analysis/pattern.hpp"
#include "brepscope/kernel/topology/maximal_view.hpp"

namespace brepscope::analysis {

/// One face of the analysed solid (a maximal face).
struct FaceSymmetry {
    topology::FaceId face;
    FaceClass face_class = FaceClass::non_axisymmetric;
    double area = 0.0;
    std::optional<std::size_t> group;  ///< index into SolidSymmetry::groups
};

/// Where cyclic symmetry stops: several orders in one part (the paper's Figure 6), or faces
/// that break a pattern (its Figure 5).
struct Interaction {
    /// non_axisymmetric_feature: a connected set of faces in no group and not axisymmetric
    /// (a keyway, a flat) on a part with full-circle groups, which no single sector repeats
    /// (the paper's Figures 5 and 12).
    enum class Kind { mixed_orders, broken_pattern, non_axisymmetric_feature };
    Kind kind = Kind::mixed_orders;
    std::vector<std::size_t> groups;
    /// mixed_orders: the faces where groups of different orders meet (a group face next to
    /// a face of another order, or another face next to two orders). broken_pattern: the
    /// non-axisymmetric faces next to the group's faces or standing where a missing
    /// repetition of a partial arc would be.
    std::vector<topology::FaceId> faces;
    /// mixed_orders: the distinct rotation orders, ascending (a regular partial arc counts
    /// as 2π / step, the order its copies were broken from).
    std::vector<std::size_t> orders;
    /// mixed_orders: the order of the rotation that repeats every full-circle group, the
    /// gcd of their orders (each is a multiple of it, so a sector of 2π / common_order
    /// maps onto itself under each group's step): 1 when only the full turn does, 0 when
    /// no group is a full circle.
    std::size_t common_order = 0;
    /// Whether every group is a full circle (a partial arc is not repeated by any sector).
    bool common_covers_all = false;
    /// non_axisymmetric_feature: the features' angular span about the axis (`groups` are
    /// the full-circle groups it interrupts) and, per full-circle pattern with cut
    /// half-planes, the sectors between consecutive cuts that lie wholly outside it: the
    /// cyclic region a sector model still covers.
    AngularArc extent;
    struct SectorsOutside {
        std::size_t pattern = 0;     ///< index into SolidSymmetry::patterns
        std::vector<double> starts;  ///< each whole sector's first cut angle, ascending
    };
    std::vector<SectorsOutside> outside;
};
/// "mixed_orders", "broken_pattern", "non_axisymmetric_feature".
std::string_view to_string(Interaction::Kind kind);

/// Surface-area fractions by face class (they add up to 1 when any area was measured).
struct AreaFractions {
    double axisymmetric = 0.0;
    double pseudo_axisymmetric = 0.0;
    double cyclic = 0.0;
    double non_axisymmetric = 0.0;
};

struct SolidSymmetry {
    std::vector<FaceSymmetry> faces;  ///< every face of the solid, by increasing id
    std::vector<CyclicGroup> groups;  ///< ordered by their smallest face id
    std::vector<Pattern> patterns;
    std::vector<Interaction> interactions;
    AreaFractions area_fraction;
    double total_area = 0.0;
    std::vector<topology::FaceId> unmeasured_faces;  ///< whose area could not be computed
};

/// Analyses one solid of a model that is already a maximal view (maximal_view), about
/// `axis`: face classes, cyclic groups (faces bucketed by FaceSignature and compared only
/// within a bucket, along increasing distance from the axis, each against the first face of
/// its group), self-symmetric faces, patterns, interactions and area fractions.
/// `face_areas` (by face index; NaN: could not be measured) may be given to skip
/// measuring them.
SolidSymmetry analyze_solid_symmetry(const topology::Model& view, topology::SolidId solid,
                                     const Axis& axis, const Tolerance& tol,
                                     std::span<const double> face_areas = {});
/// The same with the faces facing as `sides` (of `view`) says; the overload above reads each
/// face's side from its loops (measures::FaceSides of `view`, built for the call).
SolidSymmetry analyze_solid_symmetry(const topology::Model& view, topology::SolidId solid,
                                     const Axis& axis, const Tolerance& tol,
                                     std::span<const double> face_areas,
                                     const measures::FaceSides& sides);

/// A solid to analyse and where it stands in the world (an assembly occurrence).
struct PlacedSolid {
    topology::SolidId solid;
    Transform placement = Transform::Identity();
};

struct SymmetryOptions {
    /// The axis in world coordinates; nullopt proposes one (propose_axes).
    std::optional<Axis> axis = Axis{Point3::Zero(), Vector3::UnitZ()};
    /// The areas of the model's faces by face index (NaN: not measured), as
    /// original_face_areas() gives them, from a caller that already integrated them; empty:
    /// analyze_symmetry measures them. A maximal face's area is the sum of its faces'.
    std::span<const double> face_areas;
    /// The model's shared analysis state (PartAnalysis: its maximal view, face measures and
    /// face sides), shared with its other analyses; the face areas are read there when
    /// face_areas is empty. Null: built for the call.
    const PartAnalysis* part = nullptr;
};

/// The areas of the faces of `solids` (by face index of `model`, NaN elsewhere and where a
/// face cannot be measured), integrated solid by solid as solid_mass_properties does.
std::vector<double> original_face_areas(const topology::Model& model,
                                        std::span<const topology::SolidId> solids,
                                        const Tolerance& tol);
/// The same from faces measured once (of the model).
std::vector<double> original_face_areas(const measures::FaceMeasures& measures,
                                        std::span<const topology::SolidId> solids);

/// A proposed axis is dominant when at least this fraction of the solids' measured area is
/// axisymmetric, pseudo-axisymmetric or cyclic about it. A tenth: the prismatic NIST parts
/// have at most 6.4 % so (their best axis is a few holes' or fillets' axis), every fixture
/// with a cyclic pattern 24 % or more (a plate with 6 holes 24 %, the notched wheel 98 %,
/// hubs, flanges and casings 100 %), ctc_05 86 %; below it the groups found are
/// coincidences of a few faces, not symmetry.
inline constexpr double kDominantAxisFraction = 0.1;

struct ModelSymmetry {
    std::shared_ptr<const topology::MaximalView> view;
    Axis axis;  ///< world coordinates
    bool axis_proposed = false;
    std::vector<AxisCandidate> candidates;  ///< when proposed
    /// Proposed axes only: whether it is dominant (kDominantAxisFraction), and the fraction
    /// it carries (NaN when no area is known; then it counts as dominant). An axis that is
    /// not dominant leaves every solid without groups, patterns and interactions, its
    /// cyclic faces counted as non-axisymmetric.
    bool dominant = true;
    double symmetric_fraction = std::numeric_limits<double>::quiet_NaN();
    /// Per placed solid, in the order given; each about the axis brought into the solid's
    /// own coordinates. Face ids are the view's.
    std::vector<SolidSymmetry> solids;
    std::vector<topology::SolidId> view_solids;  ///< the solid in the view, per placed solid
};

/// The maximal view of `model`, the axis (given, or proposed from every placed solid's
/// faces), then analyze_solid_symmetry on each placed solid.
ModelSymmetry analyze_symmetry(const topology::Model& model, std::span<const PlacedSolid> solids,
                               const SymmetryOptions& options, const Tolerance& tol);

}  // namespace brepscope::analysis
