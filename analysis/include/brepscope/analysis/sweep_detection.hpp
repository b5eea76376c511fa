#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

// Sweep detection, the complexity paper's Section 3.1.2 (Algorithms 1 and 2) on the auto
// sweep detection of White and Tautges, with the choices the papers leave open made explicit below.
// Everything runs on the faces of one solid of the model it is given (a topology view).

/// Sweep detection's value for a sweepable part (Algorithm 1 step 3).
inline constexpr double kSweepableValue = 1.0;
/// For a primitive shape (Algorithm 1 step 6).
inline constexpr double kPrimitiveValue = 0.95;
/// The partial value ζ(V) is clamped to this: Table 2's largest
/// partial value is 0.8, below primitives and sweepable parts, while Eq. (5) with Mb = 4
/// can exceed 1.
inline constexpr double kPartialSweepCap = 0.8;
/// Algorithm 2 step 4, literally: an unstructured face with more than this many holes is
/// forced to the rectangle primitive.
inline constexpr std::size_t kRectanglePrimitiveMinHoles = 1;
/// Mh's lower bound (Section 3.1.2): holes still indicate some sweep direction.
inline constexpr double kHoleModifierFloor = 0.01;
/// Mc applies above this many chains.
inline constexpr std::size_t kManyChains = 10;
/// Mb compares the chains' box and the volume's box per axis: equal when both ends agree
/// within this fraction of the volume's extent along that axis
/// (docs/complexity.md#partial-sweep).
inline constexpr double kBoxAxisRelativeTolerance = 1e-3;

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
    double unclamped = 0.0;             ///< Eq. (5) before the kPartialSweepCap clamp
    std::size_t forced_rectangles = 0;  ///< faces Algorithm 2 step 5 forced to rectangles

    /// A short reason for the verdict ("sweepable", "primitive: sphere", "no linking chains",
    /// "partial", or why auto sweep failed).
    std::string reason;
};

/// Algorithms 1 and 2 on the faces of `solid` (all its shells) in `model`, each face facing
/// as `sides` says (vertex types, edge types, the sweep direction, holes); the first
/// overload: as its loops say (measures::FaceSides of the model). The partial sweep's face
/// areas and boxes come from `measures` (of `model`) when given, else are measured here.
SweepResult detect_sweep(const topology::Model& model, topology::SolidId solid,
                         const Tolerance& tol);
SweepResult detect_sweep(const topology::Model& model, topology::SolidId solid,
                         const Tolerance& tol, const measures::FaceSides& sides,
                         const measures::FaceMeasures* measures = nullptr);

}  // namespace brepscope::analysis
