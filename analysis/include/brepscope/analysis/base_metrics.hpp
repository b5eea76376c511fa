#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/topology_view.hpp"
#include "brepscope/analysis/viewed_model.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

// What sweep detection found is part of the base side's result, so its types live here;
// the detection itself is internal (src/complexity/sweep_detection.hpp).

/// Algorithm 1 step 5, recognised from surface kinds and face counts
/// (docs/complexity.md#primitives).
enum class Primitive { none, sphere, half_sphere, torus, tetrahedron, cone };
std::string_view to_string(Primitive p);

/// Procedure 1's surface meshing scheme of a face (docs/complexity.md#vertex-types; a band:
/// docs/complexity.md#band-faces).
enum class FaceScheme {
    submappable,  ///< every loop's vertex-type sum is right: outer 4, inner −4
    band,         ///< a periodic band between two corner-free loops: maps round
    rectangle,    ///< forced to the rectangle primitive by Algorithm 2 (corners picked)
    unstructured  ///< paving / Q-Morph
};
std::string_view to_string(FaceScheme s);

/// One chain of procedure 2: faces linked through opposite sides of their (i, j) parameter
/// space. A face appears once per chain, with the axis along which the chain crosses it.
struct SweepChain {
    std::vector<topology::FaceId> faces;  ///< increasing ids
    /// Per face (same order): the chain crosses it along i (false) or j (true); a band face
    /// is crossed round its period (reported as i).
    std::vector<bool> along_j;
    bool complete = false;           ///< every crossing side meets a linking face (wraps)
    bool self_intersecting = false;  ///< some face crossed along both i and j
    bool cylinder_hole = false;      ///< one or two faces of one cylinder, a hole (Mh)
};

struct SweepResult {
    double value = 0.0;  ///< B2 in [0, 1]
    bool sweepable = false;
    Primitive primitive = Primitive::none;
    /// When sweepable: the unit direction from the source faces to the target faces (mean
    /// target outward normal minus mean source outward normal), when it is defined.
    std::optional<Vector3> direction;
    /// When sweepable (procedure 4): source and target faces (ids of the model swept); when
    /// several faces play one role, it is the sources (many-to-one sweep).
    std::vector<topology::FaceId> source_faces, target_faces;
    std::vector<topology::FaceId> linking_faces;

    /// Procedure 1, by position in the solid's face list (faces, increasing ids).
    std::vector<topology::FaceId> faces;
    std::vector<FaceScheme> schemes;
    /// Procedure 2: the chains used (complete, not self-intersecting), deterministic order
    /// (by first face, then axis). For a partial sweep, the chains of Algorithm 2 step 7.
    std::vector<SweepChain> chains;

    /// Partial sweep (Algorithm 2, Eq. 5), when neither sweepable nor primitive.
    bool partial = false;
    std::size_t chain_faces = 0;  ///< TCF: faces in the chains, counted once per chain
    double face_fraction = 0.0;   ///< TCF / q
    double area_fraction = 0.0;   ///< Σ chain face areas / Σ face areas (once per chain)
    std::size_t box_axes_equal = 0;
    double mb = 1.0, mh = 1.0, mc = 1.0;
    double unclamped = 0.0;             ///< Eq. (5) before the clamp to 0.8 (Table 2)
    std::size_t forced_rectangles = 0;  ///< faces Algorithm 2 step 5 forced to rectangles

    /// A short reason for the verdict ("sweepable", "primitive: sphere", "no linking chains",
    /// "partial", or why auto sweep failed).
    std::string reason;
};

/// The three base metrics of the complexity paper (Section 3.1), each in [0, 1].
struct BaseMetrics {
    double inverse_topology_count = 0.0;  ///< B1, Eq. (3)-(4)
    double sweep_detection = 0.0;         ///< B2, Algorithms 1-2
    double cartesian_edges = 0.0;         ///< B3, Section 3.1.3
    /// Sweep detection found the part sweepable (B2 = 1), which forces C = 1 (Section 2.2).
    /// Kept as a flag, not read off B2 with ==, because it is a decision, not a measure.
    bool sweepable = false;
};

/// Base metric weights (Section 3.1.4): w1 for the inverse topology count, w2 for sweep
/// detection; w3 follows Algorithm 3.
inline constexpr double kInverseTopologyWeight = 0.1;
inline constexpr double kSweepDetectionWeight = 0.5;

struct BaseMetricsOptions {
    TopologyView view = TopologyView::maximal;
    /// The model's tolerance (a STEP import's ImportResult::tolerance).
    Tolerance tolerance;
};

/// The base side of the meshing-complexity metric for one solid, with the facts behind it.
/// The negative-metrics side extends this result; the CLI prints it.
struct BaseMetricsResult {
    topology::SolidId solid;  ///< same id in the original model and the view
    TopologyView view = TopologyView::maximal;
    /// B1, B2, B3 and the sweepable flag, which C combines (SolidComplexity).
    BaseMetrics metrics;

    /// Topology counted on the view: F, E (model edges: seams and degenerate edges
    /// excluded, docs/complexity.md#seams-and-poles) and the excluded edges apart.
    std::size_t faces = 0, edges = 0, seam_edges = 0, degenerate_edges = 0;

    /// Cartesian edges: count, ratio over E (B3 is the ratio, or 0 below kCartesianRatioFloor)
    /// and Algorithm 3's weight of B3.
    std::size_t cartesian_edge_count = 0;
    double cartesian_ratio = 0.0;
    double cartesian_weight = 0.0;

    /// Sweep detection in full (its face ids are the view's).
    SweepResult sweep;
};

/// Counts, I, B3 and sweep detection of `solid` on an already built view (build the view
/// once per model when there are several solids). Angles are measured with each face facing
/// the way its loops say (measures::FaceSides of the view's model, built for the call), or
/// as `sides` (of the view's model) says. Face areas and boxes come from `measures` (of the
/// view's model) when given.
BaseMetricsResult compute_base_metrics(const ViewedModel& view, topology::SolidId solid,
                                       const Tolerance& tol);
BaseMetricsResult compute_base_metrics(const ViewedModel& view, topology::SolidId solid,
                                       const Tolerance& tol, const measures::FaceSides& sides,
                                       const measures::FaceMeasures* measures = nullptr);
/// Builds the view of options.view and computes the metrics on it.
BaseMetricsResult compute_base_metrics(const topology::Model& model, topology::SolidId solid,
                                       const BaseMetricsOptions& options = {});

}  // namespace brepscope::analysis
