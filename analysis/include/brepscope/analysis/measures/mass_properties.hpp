#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brepscope/analysis/measures/tessellation.hpp"

namespace brepscope::analysis::measures {

/// Gauss–Legendre points per direction of the collapsed (Duffy) product rule on each (u, v)
/// triangle and of the tensor rule on each curved-boundary sliver, at most: 8 × 8 integrates
/// a polynomial of total degree 14 exactly. With local refinement every piece starts at two
/// points fewer (on analytic surfaces' 30-degree triangles 6 × 6 is already exact to
/// round-off) and is raised to this order only where its error estimate asks for it.
inline constexpr int kDefaultGaussPoints = 8;
/// The quadrature triangulation is coarser than a display mesh: the integrand is smooth and
/// the rule is high order, so triangles only need to resolve it, not the silhouette. A
/// 30-degree normal turn per triangle (the integrands are then low-frequency trigonometric
/// or polynomial over each triangle) and a chordal deviation of 10 % of the model size,
/// which only matters for faces whose normals barely turn.
inline constexpr double kMassRelativeChordalDeviation = 1e-1;
inline constexpr double kMassAngleTolerance = 0.5235987755982988;

/// A face's integrals are accepted when their estimated error is within this fraction of its
/// area (of area × model size for the flux, and area × model size² for the second flux the
/// centroid comes from); estimates below 1e-12 of a piece's value are not claimed (round-off),
/// so a target below that is not reached. Until it is, the piece of the face's quadrature
/// whose estimate is largest is raised to the full order or, once there, refined (a
/// triangle split into four, a stretch of curved boundary in two), at most
/// kDefaultQuadratureSplits splits.
/// Faces still short of the target are those whose projected boundary kinks (an edge off
/// its patch, clamped at the patch border): more splits barely help them (on nist_ctc_02,
/// 512 instead of 128 moved the solid's area by 3e-12 for twice the time). A caller may
/// then ask for re-triangulation, max_adaptive_levels times, each level halving the angle
/// tolerance and quartering the chordal deviation (about four times the triangles); by
/// default none, as the local refinement does the same work where it is needed.
inline constexpr double kDefaultRelativeAccuracy = 1e-10;
inline constexpr int kDefaultQuadratureSplits = 128;
inline constexpr int kDefaultAdaptiveLevels = 0;
inline constexpr double kAdaptiveAngleFactor = 0.5;
inline constexpr double kAdaptiveDeviationFactor = 0.25;
/// A face whose boundary polygon in (u, v) does not bound its domain as the loops say (two
/// chords cross, or a hole's chords lie outside the outer loop's: a notch or hole a sagitta
/// away from an arc) is re-sampled with the adaptive factors, at most this many times,
/// whatever max_adaptive_levels says: the quadrature's triangles and boundary slivers are
/// only exact when that polygon is. Resampling stops early when a finer sampling leaves the
/// crossings as they were (the file's loop crosses itself). A face still crossed then is
/// measured only if what the crossings can misplace is within the file's linear tolerance
/// times the face's boundary length (it is added to the face's error bounds), else it is
/// not measured.
inline constexpr int kBoundaryResamplingLevels = 8;

struct MassOptions {
    int gauss_points = kDefaultGaussPoints;
    TessellationOptions tessellation = {0.0, kMassAngleTolerance, kDefaultRefinementPasses, 1,
                                        false};
    /// Used when tessellation.chordal_deviation is 0: this fraction of the model size.
    double relative_chordal_deviation = kMassRelativeChordalDeviation;
    /// Each face's normal side from its loops (FaceDomain::normal_along_uv), which survive
    /// an exporter's wrong same_sense flag; false: from same_sense as written.
    bool orient_by_loops = true;
    double relative_accuracy = kDefaultRelativeAccuracy;
    /// Local refinements per face (0: the rule on the triangulation as it is).
    int max_quadrature_splits = kDefaultQuadratureSplits;
    int max_adaptive_levels = kDefaultAdaptiveLevels;
    /// The model size (model_size()) the flux accuracy is relative to; 0: measured from the
    /// model on each call, which costs O(model): callers measuring faces one at a time
    /// resolve it once.
    double model_size = 0.0;
};

/// Surface integrals over one face with the exact surface Jacobian: Gauss quadrature on the
/// (u, v) triangles plus, along every curved piece of boundary, the sliver between the
/// boundary chord and the exact p-curve (or projected edge), so the trimmed domain is
/// integrated exactly, not its polygon. A boundary piece whose image is straight (a p-curve
/// line, a line on a plane, a projected circle about a surface's axis or a ruling) needs no
/// sliver, or only the straight-sided one its ends' gap leaves. A B-spline face whose
/// domain is its patch's whole parameter rectangle takes a tensor-product rule on each cell
/// of the knot grid instead of triangles. A plane, cylinder or cone face whose loops bound it
/// as they run is not triangulated at all: every integrand there is a polynomial of degree 2
/// in (u, v) on a plane, of degree 3 at most in v on the others, and Green's theorem takes
/// it round the exact boundary alone (on a plane exact along straight pieces; a rule along
/// the others). r = x − reference, n the unit face normal.
struct FaceIntegrals {
    topology::FaceId face;                   ///< the face integrated
    double area = 0.0;                       ///< ∫ dA
    Vector3 first_moment = Vector3::Zero();  ///< ∫ r dA
    double flux = 0.0;                       ///< ∫ r·n dA (3 × the cone volume)
    Vector3 second_flux = Vector3::Zero();  ///< (∫ r_x² n_x dA, ∫ r_y² n_y dA, ∫ r_z² n_z dA)
    /// ∫ n dA and (∫ r_x n_x dA, ∫ r_y n_y dA, ∫ r_z n_z dA): with them the values above can
    /// be taken about another point exactly (detail::about), as a closed shell's volume
    /// should be, about a point near it, not a far one.
    Vector3 vector_area = Vector3::Zero();
    Vector3 first_flux = Vector3::Zero();
    /// Σ over the quadrature's pieces of each one's estimated error: |I(n) − I(n−2)| for rules
    /// of n and n − 2 points per direction (the lower rule's error, a conservative bound),
    /// or, on a triangle whose three rules n, n − 2, n − 4 converge geometrically, ten times
    /// the extrapolated error of I(n) (the rate times that difference; the third rule is
    /// only evaluated on pieces the refinement would otherwise raise or split); never below
    /// 1e-12 of the piece's value. `brepscope_quadrature_check` tests them on real files.
    double area_error = 0.0;
    double flux_error = 0.0;
    /// Quadrature triangles (or, on a face whose domain is its B-spline patch's whole
    /// rectangle, knot cells), after cuts and refinement.
    std::size_t triangles = 0;
    /// Whether the domain was triangulated for the quadrature: not a whole band round a
    /// cylinder's or cone's axis, which takes a rule of its own over its (u, v) rectangle,
    /// nor a plane, cylinder or cone face integrated along its boundary (then `slivers`
    /// counts the pieces of its boundary that take a rule of their own).
    bool triangulated = true;
    /// Curved-boundary pieces integrated beside them: the slivers between boundary chords and
    /// the exact boundary, after refinement (none where the boundary's image is straight).
    std::size_t slivers = 0;
    /// Boundary chords that are not an edge of the triangulated domain on the side the loops
    /// put the face on (crossed by another chord, or with the domain on the wrong side): the
    /// values above are then not the face's.
    std::size_t crossed_chords = 0;
    /// The area crossed chords can put on the wrong side; 0 without crossings.
    double misplaced_area = 0.0;
    /// Where the triangles do not cover what the loops enclose, that (u, v) area times the
    /// face's mean area element (infinite where the face has no (u, v) area); else 0.
    double uncovered_area = 0.0;
    /// What the file itself leaves undefined of the face's area, beyond the quadrature's
    /// error: a loop written across itself puts this much on either side (what the crossings
    /// misplace). The values above stand, this much less sure; flux_uncertainty is the same
    /// for the flux (that area times the model size). 0 for a face the file defines.
    double area_uncertainty = 0.0;
    double flux_uncertainty = 0.0;
    /// How the face was read where the file does not say it plainly (a loop closed across
    /// a gap, crossing loops and the area they leave in doubt); empty otherwise.
    std::string remark;
    /// The face's normal is Su x Sv (FaceDomain::normal_along_uv); the flux above is taken
    /// with the normal so, or by same_sense as MassOptions::orient_by_loops says.
    bool normal_along_uv = true;
    std::string problem;  ///< empty when the face was integrated
    bool ok() const { return problem.empty(); }
};

/// Mass properties of a set of faces. For a closed shell (or solid: outer shell plus voids,
/// whose faces point into the cavity), volume = (1/3) ∮ r·n dA (divergence theorem),
/// centroid = reference + (1/2V) ∮ r_i² n_i dA.
struct MassProperties {
    double area = 0.0;
    double volume = 0.0;
    Point3 centroid = Point3::Zero();       ///< of the enclosed volume
    Point3 area_centroid = Point3::Zero();  ///< of the surface
    double area_error = 0.0;                ///< estimated absolute errors
    double volume_error = 0.0;
    /// ∮ n dA over the faces: zero for a surface that closes. Where it is not, the volume
    /// depends on the point it is taken about, by (1/3) c·∮ n dA for a move c: faces that
    /// do not meet where their shared edges say (edges off their surfaces) leave it.
    Vector3 vector_area = Vector3::Zero();
    /// Sums of the faces' FaceIntegrals::area_uncertainty, and of their flux uncertainty
    /// over 3: what the file leaves undefined, not the quadrature's error.
    double area_uncertainty = 0.0;
    double volume_uncertainty = 0.0;
    std::size_t faces = 0;
    std::size_t triangles = 0;
    std::vector<std::pair<topology::FaceId, std::string>> failed_faces;
    /// Faces measured with a remark (FaceIntegrals::remark), in the order given.
    std::vector<std::pair<topology::FaceId, std::string>> remarks;
    bool ok() const { return failed_faces.empty(); }
};

MassProperties face_mass_properties(const topology::Model& model,
                                    std::span<const topology::FaceId> faces, const Tolerance& tol,
                                    const MassOptions& options = {});

/// face_mass_properties with each face's integrals kept (in the order of `faces`; a face
/// that could not be integrated has its problem set), for callers that need the totals and
/// the faces' areas from one integration. Each face's values are those face_area() gives.
struct MassTable {
    MassProperties total;
    std::vector<FaceIntegrals> faces;
};
MassTable face_mass_table(const topology::Model& model, std::span<const topology::FaceId> faces,
                          const Tolerance& tol, const MassOptions& options = {});
MassProperties shell_mass_properties(const topology::Model& model, topology::ShellId shell,
                                     const Tolerance& tol, const MassOptions& options = {});
MassProperties solid_mass_properties(const topology::Model& model, topology::SolidId solid,
                                     const Tolerance& tol, const MassOptions& options = {});
/// The solid's faces (shell by shell), as solid_mass_properties integrates them, kept.
MassTable solid_mass_table(const topology::Model& model, topology::SolidId solid,
                           const Tolerance& tol, const MassOptions& options = {});

/// Area of one face (nullopt when its domain cannot be built).
std::optional<double> face_area(const topology::Model& model, topology::FaceId face,
                                const Tolerance& tol, const MassOptions& options = {});

/// Areas of many faces (same order; nullopt where a domain cannot be built), sampling the
/// model and its edges once rather than once per face as face_area() does.
std::vector<std::optional<double>> face_areas(const topology::Model& model,
                                              std::span<const topology::FaceId> faces,
                                              const Tolerance& tol,
                                              const MassOptions& options = {});

/// Signed enclosed volume of a shell (positive when its faces point out of the region they
/// bound, by their same_sense flags): the validator's CheckOptions::shell_volume hook.
std::optional<double> shell_volume(const topology::Model& model, topology::ShellId shell,
                                   const Tolerance& tol);

}  // namespace brepscope::analysis::measures
