#pragma once

#include <memory>

#include "brepscope/kernel/bspline_surface.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// project()'s global search on one B-spline surface over its natural domain, with what
/// does not depend on the point prepared once: the knot-span patches and the boxes of their
/// poles, and the search's buffers. A face's boundary samples are hundreds of projections
/// onto one surface (on NIST ctc_02 each then costs about a quarter less). Returns exactly
/// what project() returns for the surface.
///
/// Not thread-safe (it keeps scratch buffers between calls): one per thread, as per face.
/// Holds a pointer to the surface, which must outlive it.
class BSplineProjector {
  public:
    explicit BSplineProjector(const BSplineSurface& s);
    ~BSplineProjector();
    BSplineProjector(BSplineProjector&&) noexcept;
    BSplineProjector& operator=(BSplineProjector&&) noexcept;

    SurfaceProjection project(const Point3& p, const Tolerance& tol) const;
    const BSplineSurface& surface() const { return *s_; }

  private:
    struct Pieces;
    const BSplineSurface* s_;
    std::unique_ptr<Pieces> pieces_;
};

}  // namespace brepscope
