#pragma once

// The query index's records and the steps its queries share. It is one class over several
// files, one concept each (docs/queries.md): query_index_build.cpp makes the records and
// the box trees, face_containment.cpp tells whether a point of a face's surface lies in
// the face, closest_point.cpp, ray_cast.cpp and point_classification.cpp answer the
// queries. Private to the kernel: nothing outside these files reads the records.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "box_tree.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/query_index.hpp"

namespace brepscope::topology {

struct QueryIndex::Impl {
    using Aabb = detail::Aabb;
    using BoxTree = detail::BoxTree;

    static constexpr double kInf = std::numeric_limits<double>::infinity();
    // Samples per direction of a face's (u, v) rectangle for its box and, on free-form
    // surfaces, for the seeds of ray intersections.
    static constexpr int kFaceGrid = 17;
    static constexpr int kEdgeSamples = 33;
    // A ray passing this many tolerances from an edge or vertex decides no containment.
    static constexpr double kBoundaryClearance = 10.0;
    // Directions tried in turn for containment rays: points of a Fibonacci sphere, fixed.
    static constexpr int kRayDirections = 24;
    static std::array<Vector3, kRayDirections> ray_directions();

    // The solids a query looks at: every one, or one solid, whose own hierarchy is walked
    // then (an assembly's other solids are never visited).
    struct Solids {
        bool all = true;
        SolidId solid;  // the one looked at unless `all`
        static Solids every() { return {}; }
        static Solids one(SolidId s) { return {false, s}; }
        bool operator()(SolidId s) const { return all || s == solid; }
    };

    const Model* model = nullptr;
    Tolerance tol;

    struct FaceData {
        FaceId face;
        SolidId solid;
        std::vector<HalfEdgeId> half_edges;  // every loop's, in loop order
        std::vector<VertexId> vertex_loops;  // point boundaries
        SurfaceDomain rect;                  // (u, v) rectangle holding the face
        // kFaceGrid² samples of `rect` (u fastest): box, and seeds on free-form surfaces.
        std::vector<Point3> grid;
        bool analytic = true;
        double sign = 1.0;  // face normal = sign · surface normal
        // The surface's period in u and v, or its domain's length where it closes on itself
        // without being periodic (a B-spline band); 0 otherwise.
        double period_u = 0.0, period_v = 0.0;
        // The loops' (u, v) polygons when every loop closes in (u, v) (no pole, no closing
        // line crossed): then a point farther than `parity_clearance` from the boundary in
        // 3D lies in the face when it lies inside an odd number of them (which needs no
        // orientation), and only nearer the boundary is the side test used.
        std::vector<std::vector<Point2>> polygons;
        Point2 polygon_origin = Point2::Zero();  // a query's (u, v) is moved by periods above it
        // Per polygon, the half-edge each point was sampled from (for the gap measurement).
        std::vector<std::vector<HalfEdgeId>> polygon_edges;
        double parity_clearance = kInf;
    };
    struct EdgeData {
        EdgeId edge;
        std::vector<SolidId> solids;
        FaceId face;  // the first face using it
    };
    std::vector<FaceData> faces;
    std::vector<EdgeData> edges;
    std::vector<std::uint32_t> face_slot;  // FaceId index -> faces index + 1 (0: none)
    BoxTree tree;                          // items: faces [0, F), edges [F, F + E)
    // Per solid, a hierarchy over its own faces and edges (`items`: their ids in `tree`'s
    // numbering), so that a query on one solid of an assembly walks that solid only.
    struct SolidTree {
        BoxTree tree;
        std::vector<std::uint32_t> items;
    };
    std::vector<SolidTree> solid_trees;  // by solid index
    const SolidTree* solid_tree(SolidId s) const {
        if (!s.valid() || s.index() >= solid_trees.size() || solid_trees[s.index()].items.empty())
            return nullptr;
        return &solid_trees[s.index()];
    }
    std::array<Vector3, kRayDirections> directions = ray_directions();

    const Surface& surface(const FaceData& f) const { return model->face_surface(f.face); }

    struct BoundaryPoint {
        double distance = kInf;
        Point3 point = Point3::Zero();
        HalfEdgeId half_edge;  // the edge's use in this face (invalid for a vertex loop)
        double t = 0.0;
        VertexId vertex;  // set when the point is an end of the edge (or a vertex loop)
    };

    enum class Side { inside, outside, on };
    struct InFace {
        Side side = Side::outside;
        BoundaryPoint boundary;
    };

    struct FaceHit {
        double t;
        Point3 point;
        double u, v;
        Vector3 normal;  // zero when undefined (a pole)
        InFace in;
        std::uint32_t face;  // faces index
    };

    // query_index_build.cpp
    void build();
    void align_polygons(FaceData& f) const;
    void orient_band(FaceData& f, const std::vector<std::vector<Point2>>& open) const;
    void orient_by_parity(FaceData& f) const;
    double add_edge_samples(EdgeId edge, Aabb& box) const;

    // face_containment.cpp
    BoundaryPoint nearest_boundary(const FaceData& f, const Point3& q) const;
    Vector3 loop_tangent(HalfEdgeId h, double t) const;
    std::optional<Vector3> face_normal(const FaceData& f, const Point3& at,
                                       std::optional<std::pair<double, double>> uv) const;
    std::pair<double, double> surface_uv(const FaceData& f, const Point3& p) const;
    std::pair<double, double> grid_uv(const FaceData& f, std::size_t k) const;
    bool in_rect(const FaceData& f, double u, double v) const;
    bool inside_polygons(const FaceData& f, double u, double v) const;
    InFace in_face(const FaceData& f, const Point3& q, std::optional<std::pair<double, double>> uv,
                   bool side_only = false) const;

    // closest_point.cpp
    ClosestPoint boundary_closest(const FaceData& f, const BoundaryPoint& b) const;
    std::optional<ClosestPoint> interior_closest(const FaceData& f, const Point3& p,
                                                 const BoundaryPoint* from) const;
    std::optional<ClosestPoint> face_closest(const FaceData& f, const Point3& p) const;
    std::optional<ClosestPoint> edge_closest(const EdgeData& ed, const Point3& p) const;
    std::optional<ClosestPoint> closest(const Point3& p, Solids keep) const;

    // ray_cast.cpp
    void face_hits(std::uint32_t fi, const Point3& o, const Vector3& d,
                   std::vector<FaceHit>& out) const;
    void free_form_hits(const FaceData& f, const Point3& o, const Vector3& d,
                        std::vector<std::array<double, 3>>& found) const;
    std::vector<FaceHit> all_hits(const Point3& o, const Vector3& d, Solids keep) const;
    std::vector<RayHit> ray_cast(const Point3& origin, const Vector3& direction, bool all,
                                 Solids keep) const;
};

}  // namespace brepscope::topology
