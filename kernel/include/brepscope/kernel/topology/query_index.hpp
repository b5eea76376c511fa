#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology {

/// Where a point lies with respect to a solid.
enum class Containment : std::uint8_t {
    outside,
    inside,
    on,       ///< within the linear tolerance of its boundary (ClosestPoint says where)
    unknown,  ///< the solid bounds no region the rays could decide (see Classification)
};
std::string_view to_string(Containment c);

/// The point of a model's boundary closest to a query point, and the entity it lies on: a
/// face (in its interior, with its (u, v)), an edge (in its interior, with its curve
/// parameter in `u`) or a vertex.
struct ClosestPoint {
    double distance = std::numeric_limits<double>::infinity();
    Point3 point = Point3::Zero();
    EntityRef entity;
    std::optional<std::int64_t> step_id;  ///< the entity's source #id, when it has one
    FaceId face;  ///< the face the point was found on (for an edge or vertex, one of them)
    double u = std::numeric_limits<double>::quiet_NaN();
    double v = std::numeric_limits<double>::quiet_NaN();
};

struct Classification {
    Containment containment = Containment::unknown;
    /// For `on`: where on the boundary; otherwise the closest boundary point is not computed.
    std::optional<ClosestPoint> on;
    /// Rays tried before one decided (1 when the first did); for `unknown`, why none did.
    int rays = 0;
    std::string reason;
};

/// Where a ray crosses a face. Crossings within the linear tolerance of an edge or vertex
/// are one hit on that edge or vertex, however many faces meet there.
struct RayHit {
    double t = 0.0;  ///< along the ray: origin + t · direction (direction as given)
    Point3 point = Point3::Zero();
    Vector3 normal = Vector3::Zero();  ///< the face's outward normal (face sense applied)
    EntityRef entity;                  ///< the face, or the edge or vertex hit
    std::optional<std::int64_t> step_id;
    FaceId face;  ///< the face crossed (for an edge or vertex hit, the first in id order)
    double u = std::numeric_limits<double>::quiet_NaN();
    double v = std::numeric_limits<double>::quiet_NaN();
};

/// Geometric queries on a model's boundary: point containment, closest point and ray
/// casting, exact on the model's own curves and surfaces (no tessellation), pruned by a
/// bounding-volume hierarchy over faces and edges built once. Thread-safe to query
/// concurrently; the batch forms share the points among `threads` threads (0: one per core)
/// and give the same results for every thread count.
///
/// How the answers are decided (docs/queries.md):
/// - A point of a surface lies in its face when the side of the face's boundary it is on,
///   at the boundary point nearest to it, is the material side: left of the loop about the
///   face normal at an edge, inside the corner's wedge at a vertex.
/// - The closest point of a face is its surface's closest point when that lies in the face,
///   else the closest point of its boundary; on free-form surfaces (B-spline, swept,
///   offset) a local minimum inside the face is also sought from the boundary's closest
///   point.
/// - Containment: `on` within the tolerance of the boundary; otherwise the signed crossings
///   of a ray (+1 leaving the material, -1 entering) sum to 1 inside and 0 outside. A ray
///   that grazes a face (|cos| below kGrazingCosine) or passes within ten tolerances of an
///   edge or vertex decides nothing, nor one whose sum is neither; the next of a fixed
///   sequence of directions is tried. No randomness: the same point gets the same rays.
class QueryIndex {
  public:
    /// Indexes `model`, which must outlive the index and not change while it is used.
    QueryIndex(const Model& model, const Tolerance& tol);
    ~QueryIndex();
    QueryIndex(QueryIndex&&) noexcept;
    QueryIndex& operator=(QueryIndex&&) noexcept;
    QueryIndex(const QueryIndex&) = delete;
    QueryIndex& operator=(const QueryIndex&) = delete;

    const Model& model() const;
    const Tolerance& tolerance() const;

    Classification classify(SolidId solid, const Point3& p) const;
    /// The closest boundary point of the whole model, of one solid, or of one face.
    std::optional<ClosestPoint> closest(const Point3& p) const;
    std::optional<ClosestPoint> closest(SolidId solid, const Point3& p) const;
    std::optional<ClosestPoint> closest(FaceId face, const Point3& p) const;
    /// Hits of the ray with t > 0, ordered by t; only the first unless `all`.
    std::vector<RayHit> ray_cast(const Point3& origin, const Vector3& direction,
                                 bool all = false) const;
    /// The same on one solid's faces only.
    std::vector<RayHit> ray_cast(SolidId solid, const Point3& origin, const Vector3& direction,
                                 bool all = false) const;

    std::vector<Classification> classify(SolidId solid, std::span<const Point3> points,
                                         unsigned threads) const;
    std::vector<std::optional<ClosestPoint>> closest(std::span<const Point3> points,
                                                     unsigned threads) const;
    struct Ray {
        Point3 origin;
        Vector3 direction;
    };
    std::vector<std::vector<RayHit>> ray_cast(std::span<const Ray> rays, bool all,
                                              unsigned threads) const;

    /// Faces and edges in the hierarchy, and its depth (for benchmarks and tests).
    struct Stats {
        std::size_t faces = 0, edges = 0, nodes = 0, depth = 0;
    };
    Stats stats() const;

    struct Impl;

  private:
    std::unique_ptr<Impl> impl_;
};

/// Rays whose angle to a face's tangent plane has a cosine (|n · d|) below this do not
/// decide a containment: a tangency's two crossings are one root, found once or not at all.
inline constexpr double kGrazingCosine = 1e-4;

}  // namespace brepscope::topology
