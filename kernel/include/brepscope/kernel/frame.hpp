#pragma once

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/types.hpp"

namespace brepscope {

/// A right-handed orthonormal placement, as STEP's AXIS2_PLACEMENT_3D: origin, main axis z
/// and reference direction x (y = z × x). The analytic curves and surfaces are defined in it.
class Frame {
  public:
    /// World frame.
    Frame();
    /// `axis` and `ref_direction` need not be unit or orthogonal: x is the part of
    /// `ref_direction` orthogonal to `axis` (as ISO 10303-42 defines it). Throws
    /// GeometryError when the axis is zero or parallel to the reference direction.
    Frame(const Point3& origin, const Vector3& axis, const Vector3& ref_direction);
    /// A frame with the given axis and an arbitrary (but deterministic) x direction.
    static Frame from_axis(const Point3& origin, const Vector3& axis);
    /// The frame with exactly these axes, bit for bit (a frame read back from a file, which
    /// must not be renormalised). Throws GeometryError unless every value is finite and the
    /// axes are unit, mutually orthogonal and right-handed within tol.angular().
    static Frame from_axes(const Point3& origin, const Vector3& x, const Vector3& y,
                           const Vector3& z, const Tolerance& tol);

    const Point3& origin() const { return origin_; }
    const Vector3& x() const { return x_; }
    const Vector3& y() const { return y_; }
    const Vector3& z() const { return z_; }

    Point3 to_world(const Vector3& local) const {
        return origin_ + local.x() * x_ + local.y() * y_ + local.z() * z_;
    }
    Vector3 to_local(const Point3& world) const {
        const Vector3 d = world - origin_;
        return {d.dot(x_), d.dot(y_), d.dot(z_)};
    }

    Frame transformed(const Transform& t) const;

  private:
    Point3 origin_;
    Vector3 x_, y_, z_;
};

/// A directed line: origin and unit direction (STEP's AXIS1_PLACEMENT).
struct Axis {
    Point3 origin = Point3::Zero();
    Vector3 direction = Vector3::UnitZ();

    /// Throws GeometryError for a zero direction.
    static Axis make(const Point3& origin, const Vector3& direction);
    Axis transformed(const Transform& t) const { return {t * origin, t.linear() * direction}; }
    /// Distance of a point from the (infinite) axis line.
    double distance(const Point3& p) const;
};

}  // namespace brepscope
