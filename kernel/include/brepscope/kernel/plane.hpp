#pragma once

#include <optional>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/frame.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// S(u, v) = o + u x + v y; normal z.
class Plane {
  public:
    explicit Plane(const Frame& frame) : frame_(frame) {}

    const Frame& frame() const { return frame_; }
    const Point3& origin() const { return frame_.origin(); }
    const Vector3& normal() const { return frame_.z(); }

    Point3 point(double u, double v) const {
        return frame_.origin() + u * frame_.x() + v * frame_.y();
    }
    SurfaceDerivatives derivatives(double u, double v) const;
    std::optional<Vector3> unit_normal(double, double, const Tolerance& = {}) const {
        return frame_.z();
    }
    SurfaceDomain domain() const { return {Interval::unbounded(), Interval::unbounded()}; }
    bool is_u_periodic() const { return false; }
    bool is_v_periodic() const { return false; }
    double u_period() const { return 0.0; }
    double v_period() const { return 0.0; }
    Singularities singularities(const Tolerance& = {}) const { return {}; }

    /// Signed distance along the normal.
    double signed_distance(const Point3& p) const { return (p - origin()).dot(normal()); }
    Plane transformed(const Transform& t) const { return Plane(frame_.transformed(t)); }

  private:
    Frame frame_;
};

}  // namespace brepscope
