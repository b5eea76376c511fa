#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis::measures {

/// Default chordal deviation as a fraction of the model's bounding-box diagonal: fine
/// enough that a rendered part looks smooth and distances between boundary polylines are
/// within 0.1 % of the exact curves before local refinement.
inline constexpr double kDefaultRelativeChordalDeviation = 1e-3;
/// Default largest turn of a curve tangent along one boundary segment, or of the surface
/// normal across one triangle (radians): 15 degrees, the usual CAD viewer setting; it keeps
/// small arcs on big parts from being drawn as a single chord.
inline constexpr double kDefaultAngleTolerance = 0.2617993877991494;
/// Default number of refinement passes over a face's triangles (each pass inserts the
/// centroid of every triangle that misses the chordal deviation or the angle tolerance).
inline constexpr int kDefaultRefinementPasses = 12;

/// How finely edges and faces are sampled.
struct TessellationOptions {
    /// Largest distance between a curve and its chord or between a surface and a triangle,
    /// in model units; 0 means kDefaultRelativeChordalDeviation times the model size.
    double chordal_deviation = 0.0;
    double angle_tolerance = kDefaultAngleTolerance;
    int max_refinement_passes = kDefaultRefinementPasses;
    /// Extra uniform subdivision of every edge (each segment split in this many): only to
    /// study convergence.
    int edge_subdivision = 1;
    /// Triangulate a pole's run of (u, v) copies (a degenerate edge, a jump along a
    /// singular line) by the run's two ends only: the 3D fan round the pole cannot fold, so
    /// the mesh stays watertight there, at the price of larger (u, v) triangles at the pole.
    /// On for meshes; the quadrature turns it off (its triangles need not meet in 3D, and
    /// the finer fan integrates the pole more accurately).
    bool pole_run_ends_only = true;
};

/// A mesh node is a point shared by every face that uses it: a model vertex, an interior
/// sample of an edge (shared by both faces of the edge, which makes meshes watertight), or
/// an interior point of one face.
using NodeId = std::uint32_t;
/// The node of a point that is no sample of an edge: a triangulation's interior vertex, or a
/// point of the curve that closes a loop across a gap (UvSource::gap).
inline constexpr NodeId kInteriorVertex = 0xfffffffeU;

/// Each edge sampled once, for all its faces, at parameters from range.lo to range.hi.
struct EdgeSamples {
    std::vector<double> params;
    std::vector<NodeId> nodes;  ///< nodes[0] at range.lo, nodes.back() at range.hi
};

struct ModelSampling {
    double chordal_deviation = 0.0;  ///< the absolute value used
    double angle_tolerance = 0.0;
    int refinement_passes = 0;
    bool pole_run_ends_only = true;  ///< TessellationOptions::pole_run_ends_only
    std::vector<Point3> nodes;
    std::vector<EdgeSamples> edges;    ///< by edge index (empty: not sampled)
    std::vector<NodeId> vertex_nodes;  ///< by vertex index
    /// A node for each singular point (sphere pole, cone apex) of the surfaces of the
    /// sampled edges' faces, sorted by face: a face bounded by one loop round the axis
    /// (a cap written without a vertex loop) is closed through it.
    struct PoleNode {
        topology::FaceId face;
        Point3 point;
        NodeId node;
    };
    std::vector<PoleNode> pole_nodes;
};

/// Bounding-box diagonal of the model's vertices and sampled edge curves: the "size" that
/// relative settings refer to.
double model_size(const topology::Model& model);

/// Samples the given edges (default: every alive edge) to the chordal deviation and angle
/// tolerance. Degenerate edges get kDegenerateEdgeSegments segments, all at their vertex.
ModelSampling sample_edges(const topology::Model& model, const Tolerance& tol,
                           const TessellationOptions& options = {},
                           std::optional<std::span<const topology::EdgeId>> edges = std::nullopt);

/// One boundary point of a face's (u, v) domain.
struct BoundaryPoint {
    Point2 uv;
    NodeId node;
    /// The half-edge whose sample this is; at a vertex between two half-edges, the one
    /// leaving it (the boundary from this point to the next is that half-edge's).
    topology::HalfEdgeId half_edge;
    double t = 0.0;  ///< its edge-curve parameter
};

/// How a piece of boundary gets its (u, v) image.
enum class UvSource : std::uint8_t {
    pcurve,     ///< the half-edge's p-curve (present and consistent with the 3D edge)
    projected,  ///< the 3D edge projected onto the surface (point inversion)
    pole,       ///< a degenerate edge or a jump along a singular line
    /// The straight (u, v) chord closing a loop the file leaves open, where the chord lies on
    /// a neighbouring face's surface too (FaceDomain::remark says which).
    gap,
};

/// One loop of a face in (u, v): boundary points in traversal order (the last joins the
/// first), moved by whole periods so the polygon is continuous.
struct DomainLoop {
    topology::LoopId loop;
    std::vector<BoundaryPoint> points;
    /// By point: how the boundary piece from this point to the next was imaged, and the
    /// whole-period offset added to the p-curve or projection there.
    std::vector<UvSource> source;
    std::vector<Vector2> offset;
    double signed_area = 0.0;  ///< of the polygon, counter-clockwise positive
    bool closed = true;        ///< closes in (u, v) without a period jump
};

/// The trimmed (u, v) domain of a face.
struct FaceDomain {
    topology::FaceId face;
    std::vector<DomainLoop> loops;
    bool from_pcurves = true;  ///< no piece needed projection
    /// Two loops that do not close in (u, v) (a seamless periodic band) were joined by a
    /// virtual cut between existing boundary nodes.
    bool band_cut = false;
    /// The loops run counter-clockwise in (u, v) (their signed areas add up positive): the
    /// face normal is Su × Sv. Normally that is the face's same_sense; an exporter
    /// occasionally writes the flag against the loops, and then the loops, which the
    /// neighbouring faces share, decide (as Open CASCADE's shell fixing does).
    bool normal_along_uv = true;
    /// Farthest a projected boundary sample lies from the surface along its normal, and on
    /// which half-edge: a boundary off its surface bounds some other region than the face's
    /// (one beside a patch's border, whose feet lie on the border, is measured as the part
    /// inside).
    double boundary_gap = 0.0;
    topology::HalfEdgeId gap_half_edge;
    /// How the domain departs from the boundary as written, where it does and is still
    /// usable (a loop closed across a gap); empty otherwise.
    std::string remark;
    /// The area the remark's reading leaves in doubt (the closing curve's polygon against
    /// the curve); 0 without one.
    double area_uncertainty = 0.0;
    /// Empty when the domain is usable; otherwise why not.
    std::string problem;
    bool ok() const { return problem.empty(); }
};

/// The (u, v) domain of `face` from the sampled edges: p-curves where present and
/// consistent with the 3D edge (within kPCurveConsistencyFactor × tol.linear), else
/// projection; seams unwrapped across the period; poles closed along the singular line.
FaceDomain face_domain(const topology::Model& model, topology::FaceId face,
                       const ModelSampling& sampling, const Tolerance& tol);

/// Calls of face_domain() in this process so far (every thread): what the tests count to see
/// that an analysis images each face in (u, v) once.
std::uint64_t domains_imaged();

/// P-curves deviating from their 3D edge by more than this multiple of tol.linear are not
/// trusted and the edge is projected instead (exporters' p-curves are often a few
/// tolerances off; beyond that they are wrong).
inline constexpr double kPCurveConsistencyFactor = 100.0;

/// A face whose projected boundary lies farther than this multiple of tol.linear from its
/// surface (along the normal) has no domain: the projection finds some region, not the one the face
/// bounds. Exporters' edges sit within a few tens of tolerances of their surfaces (at most 23 in
/// the corpus and a KiCad sample); a thousand leaves room and still catches a wrong surface.
inline constexpr double kMaxBoundaryGapFactor = 1000.0;

}  // namespace brepscope::analysis::measures
