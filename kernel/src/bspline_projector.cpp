#include "brepscope/kernel/bspline_projector.hpp"

#include <cmath>
#include <vector>

#include "bspline_nearest.hpp"

namespace brepscope {

struct BSplineProjector::Pieces {
    SurfaceDomain domain;
    std::vector<detail::SurfacePiece> pieces;
    detail::NearestScratch scratch;
};

BSplineProjector::BSplineProjector(const BSplineSurface& s)
    : s_(&s), pieces_(std::make_unique<Pieces>()) {
    pieces_->domain = s.domain();
    pieces_->pieces = detail::surface_pieces(s, pieces_->domain);
}

BSplineProjector::~BSplineProjector() = default;
BSplineProjector::BSplineProjector(BSplineProjector&&) noexcept = default;
BSplineProjector& BSplineProjector::operator=(BSplineProjector&&) noexcept = default;

SurfaceProjection BSplineProjector::project(const Point3& p, const Tolerance& tol) const {
    const detail::Nearest2D n =
        detail::nearest_on_pieces(*s_, pieces_->pieces, p, pieces_->domain, tol, pieces_->scratch);
    return {n.u, n.v, n.point, std::sqrt(n.dist2)};
}

}  // namespace brepscope
