#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "brepscope/analysis/measures/face_domain.hpp"

namespace brepscope::analysis::measures {

/// A face's trimmed (u, v) domain triangulated: a constrained Delaunay triangulation (CGAL)
/// of its boundary samples, refined by interior points until every triangle meets the
/// chordal deviation and angle tolerance in 3D. Boundary vertices are the shared edge
/// samples, so two faces of an edge mesh it with the same nodes.
struct FaceTriangulation {
    topology::FaceId face;
    FaceDomain domain;
    /// Local vertices: the domain's boundary points (loop after loop, in order), then the
    /// interior points and any Steiner points.
    std::vector<Point2> uv;
    /// By local vertex: its node (boundary), or kInteriorVertex.
    std::vector<NodeId> nodes;
    /// Counter-clockwise in (u, v).
    std::vector<std::array<std::uint32_t, 3>> triangles;
    /// By boundary point (same indexing as uv's first part): the local vertex it became
    /// (itself, unless it coincided in (u, v) with an earlier one).
    std::vector<std::uint32_t> boundary_alias;
    /// A domain the quadrature integrates without triangles (triangles then empty): a whole
    /// band round a cylinder's or cone's axis, its (u, v) rectangle lo..hi and how far (in
    /// parameter) its boundary strays from the rectangle's sides.
    struct Band {
        Point2 lo, hi;
        double off = 0.0;
    };
    std::optional<Band> band;
    /// A plane, cylinder or cone face whose loops bound it as they run, integrated by Green's
    /// theorem along its boundary alone (triangles then empty).
    bool by_boundary = false;
    /// A B-spline face whose domain is its patch's whole (u, v) rectangle, or lies close
    /// beside the sides of one, integrated cell by cell of the knot grid with slivers along
    /// the sides where the boundary strays from them (triangles then empty): the rectangle.
    std::optional<Band> cells;
    /// The cells' rectangle is the patch's whole one, the loop running round its sides (off
    /// them by Band::off), rather than one the loop runs close beside.
    bool cells_whole = false;
    /// Empty when the face was triangulated; otherwise why not.
    std::string problem;
    bool ok() const { return problem.empty(); }
};

/// Calls of triangulate_face() and triangulate_domain() in this process so far (every
/// thread): what the benchmarks and tests count to see that an analysis triangulates each
/// face at most once per purpose.
std::uint64_t triangulations_performed();

/// Triangulates one face; `sampling` must cover the face's edges.
FaceTriangulation triangulate_face(const topology::Model& model, topology::FaceId face,
                                   const ModelSampling& sampling, const Tolerance& tol);

/// A triangle mesh of a model: positions, triangles oriented by the face normals (outward
/// on a solid), and the face each triangle came from.
struct Mesh {
    std::vector<Point3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<topology::FaceId> triangle_faces;
    /// Faces that could not be triangulated, with the reason.
    std::vector<std::pair<topology::FaceId, std::string>> failed_faces;
};

/// Tessellates every alive face of the model's definitions (instances are not expanded).
/// Deterministic: the same model and options give the same mesh, bit for bit.
Mesh tessellate(const topology::Model& model, const Tolerance& tol,
                const TessellationOptions& options = {});

/// The same from a sampling of the model's edges the caller already holds (sample_edges),
/// whose polylines are then exactly the mesh's face boundaries.
Mesh tessellate(const topology::Model& model, const ModelSampling& sampling, const Tolerance& tol);

/// Tessellates the given faces only (their edges are sampled as tessellate() would).
Mesh tessellate_faces(const topology::Model& model, std::span<const topology::FaceId> faces,
                      const Tolerance& tol, const TessellationOptions& options = {});

/// A shell placed in the world: a placed solid's shells, or a free shell, with the
/// placement of that use (assemblies place one definition many times).
struct ShellPlacement {
    topology::ShellId shell;
    Transform placement = Transform::Identity();
};

/// The definitions' mesh at every placement: each placement's faces copied with their
/// positions moved, vertices shared within a placement only. Triangles keep their faces;
/// a mirroring placement has its triangles turned so that they still face outwards. Faces
/// that failed in `definitions` are listed once.
Mesh place_mesh(const topology::Model& model, const Mesh& definitions,
                std::span<const ShellPlacement> placements);

/// How often each undirected mesh edge is used. A watertight closed mesh uses every edge
/// exactly twice, once in each direction (consistent orientation).
struct MeshEdgeUse {
    std::size_t edges = 0;
    std::size_t used_once = 0;
    std::size_t used_twice = 0;
    std::size_t used_more = 0;
    /// Edges used twice in the same direction (inconsistent orientation).
    std::size_t same_direction = 0;
    /// Triangles with two equal vertices (none in tessellate()'s output).
    std::size_t degenerate_triangles = 0;
    bool watertight() const {
        return used_once == 0 && used_more == 0 && same_direction == 0 && degenerate_triangles == 0;
    }
};
MeshEdgeUse mesh_edge_use(const Mesh& mesh);

}  // namespace brepscope::analysis::measures
