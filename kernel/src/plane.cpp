#include "brepscope/kernel/plane.hpp"

namespace brepscope {

SurfaceDerivatives Plane::derivatives(double u, double v) const {
    return {point(u, v), frame_.x(), frame_.y(), Vector3::Zero(), Vector3::Zero(), Vector3::Zero()};
}

}  // namespace brepscope
