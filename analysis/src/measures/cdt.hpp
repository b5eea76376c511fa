#pragma once

// Internal: the one place CGAL is used. A constrained Delaunay triangulation of a planar
// domain bounded by constraint segments (the trimmed (u, v) domain of a face), with the
// triangles inside the domain (odd nesting depth) marked, and incremental insertion of
// interior points for refinement.

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "brepscope/kernel/types.hpp"

namespace brepscope::analysis::measures::detail {

class DomainTriangulation {
  public:
    /// `points` are the boundary points (indices are kept); `segments` index into them.
    /// Coincident input points are merged: alias() tells which index survived.
    DomainTriangulation(const std::vector<Point2>& points,
                        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& segments);
    ~DomainTriangulation();
    DomainTriangulation(const DomainTriangulation&) = delete;
    DomainTriangulation& operator=(const DomainTriangulation&) = delete;

    /// Inserts an interior point; returns its index (points().size() before the call), or
    /// the index of an existing vertex at the same place.
    std::uint32_t insert(const Point2& p);

    /// Triangles inside the domain, counter-clockwise, as indices into points(); recomputed
    /// (nesting depths re-marked) after insertions. Deterministic order (CGAL's face order
    /// is a function of the insertion sequence only).
    std::vector<std::array<std::uint32_t, 3>> domain_triangles();

    /// All vertices: the input points first, then inserted points and any Steiner points
    /// CGAL created where constraints crossed.
    const std::vector<Point2>& points() const { return points_; }
    /// For each input point, the index of the vertex it became (itself unless merged).
    const std::vector<std::uint32_t>& alias() const { return alias_; }
    /// Vertices CGAL added where two constraints crossed (a self-intersecting boundary).
    std::size_t steiner_count() const { return steiner_; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::vector<Point2> points_;
    std::vector<std::uint32_t> alias_;
    std::size_t steiner_ = 0;
};

}  // namespace brepscope::analysis::measures::detail
