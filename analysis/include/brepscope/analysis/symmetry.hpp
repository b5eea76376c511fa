#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/maximal_view.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

// Everything analyze_symmetry and the sector (sector.hpp) return is declared here; how it
// is found (the axis proposal, face matching, groups and patterns) is internal
// (src/symmetry/).

/// The symmetry paper's face classes (its Section 3.2).
enum class FaceClass : std::uint8_t {
    axisymmetric,         ///< axisymmetric surface bounded only by axisymmetric loops
    pseudo_axisymmetric,  ///< axisymmetric surface and outer boundary, with inner loops
    cyclic,               ///< equivalent to other faces (or to itself) by a rotation
    non_axisymmetric,
};
/// "axisymmetric", "pseudo_axisymmetric", "cyclic", "non_axisymmetric".
std::string_view to_string(FaceClass c);

/// The canonical form of an axis line, so that the same line always prints the same way:
/// unit direction with its largest component positive (the first of equal ones), origin the
/// foot of the perpendicular from the world origin.
Axis canonical_axis(const Axis& axis);

/// Cylindrical coordinates about an axis: polar angles are measured from `x` (the world x
/// axis projected on the plane normal to the axis, or the world y axis when x is along it),
/// right-handed about the axis direction.
struct AxisFrame {
    Axis axis;
    Vector3 x = Vector3::UnitX();
    Vector3 y = Vector3::UnitY();

    static AxisFrame about(const Axis& axis);
    double radius(const Point3& p) const;
    double height(const Point3& p) const;
    /// In [0, 2π).
    double polar_angle(const Point3& p) const;
};

/// An arc of directions about the axis: from `start` counter-clockwise by `span`, both in
/// radians, start in [0, 2π).
struct AngularArc {
    double start = 0.0;
    double span = 0.0;
};

/// One proposed axis and the surface area that supports it.
struct AxisCandidate {
    Axis axis;                      ///< canonical_axis form
    double support_area = 0.0;      ///< area of the faces on this axis (spheres: centred on it)
    double support_fraction = 0.0;  ///< support_area / total area of all voters
    std::size_t faces = 0;          ///< faces supporting it
    /// Other candidates whose support ties with this one (counted among all of them, not
    /// only the kMaxAxisCandidates reported): the first of a tie is taken by position
    /// alone, so a tie says the choice is one of ties + 1 equally supported axes.
    std::size_t ties = 0;
};

/// Most candidates a proposal reports.
inline constexpr std::size_t kMaxAxisCandidates = 5;

/// A group G(n, i) of faces equivalent by rotation about the axis.
struct CyclicGroup {
    /// In angle order: faces[k] is faces[0] rotated by angles[k] (radians, ascending, in
    /// [0, 2π), angles[0] = 0). A full circle starts at its smallest face id, an arc at its
    /// first face counter-clockwise after the gap.
    std::vector<topology::FaceId> faces;
    std::vector<double> angles;
    /// Repetitions: the number of faces (for a self-symmetric face, its order).
    std::size_t n = 0;
    /// The angular step (radians): 2π/n for a full circle, 2π/order when the faces stand on
    /// a circle of `order` positions, else the constant spacing of an arc or the smallest
    /// spacing of an irregular group.
    double step = 0.0;
    bool full_circle = false;  ///< n · step = 2π with equal spacing
    /// Equal spacing (a full circle or a partial arc). A group with gaps inside its run of
    /// positions (10 of 12 holes, two left out) is not regular: its `missing` says where.
    bool regular = false;
    /// The number of positions of the full circle the faces stand on, every angle being a
    /// multiple of 2π/order (within the angular tolerance): n for a full circle, more for
    /// an arc or a circle with gaps, 0 when no circle with a step of at least the smallest
    /// spacing (and at most kMaxLatticeOrder positions) fits.
    std::size_t order = 0;
    /// The positions of that circle with no face, as angles from faces[0] (radians,
    /// ascending, in (0, 2π)).
    std::vector<double> missing;
    /// One face invariant under rotation by step (an end face with n teeth): the cyclic
    /// axisymmetric faces the paper cuts through, never part of a pattern instance.
    bool self_symmetric = false;
    /// How precisely its angles are known (radians): the angular tolerance it was built with.
    double angle_tolerance = 0.0;
};

/// Most positions tried for the circle a group's faces stand on (a step of a tenth of a
/// degree): bounds the search, whose cost is the faces times the positions.
inline constexpr std::size_t kMaxLatticeOrder = 3600;

/// A repeated sector: one face from each of several groups with the same n and step.
struct Pattern {
    std::size_t n = 0;
    double step = 0.0;
    bool full_circle = false;
    /// Indices into the groups it was found among (SolidSymmetry::groups), ascending.
    std::vector<std::size_t> groups;
    /// instances[k][i] is the face of groups[i] in instance k; instance k + 1 is instance k
    /// rotated by `step`. A full circle has n instances; a partial arc those that fit.
    std::vector<std::vector<topology::FaceId>> instances;
    /// Edges shared by two faces of one instance (maximised by the optimisation loop).
    std::size_t shared_edges = 0;
    /// Angular extent of instances[0].
    AngularArc extent;
    /// Half-plane angles (radians, ascending, in [0, 2π)) midway between consecutive
    /// instances; empty when the instances overlap angularly (extent.span >= step), where
    /// no half-plane separates them.
    std::vector<double> cut_angles;
};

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
    /// The axis in world coordinates; nullopt proposes one (the axis most surface area
    /// turns about: docs/symmetry.md).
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
