#pragma once

#include "brepscope/kernel/types.hpp"

namespace brepscope {

/// Every geometric comparison in brepscope goes through a Tolerance: two points are the same
/// when they are within `linear` (model units), two directions when they are within
/// `angular` (radians), two curve/surface parameters when within `parametric`.
/// No geometry code compares doubles with == or with an epsilon of its own.
class Tolerance {
  public:
    /// Linear tolerance as a fraction of the model size when nothing else is known
    /// (a STEP file's UNCERTAINTY_MEASURE_WITH_UNIT overrides it).
    static constexpr double kDefaultRelativeLinear = 1e-6;
    static constexpr double kDefaultAngular = 1e-9;
    static constexpr double kDefaultParametric = 1e-9;

    /// Defaults for a model of unit size.
    constexpr Tolerance() = default;
    constexpr Tolerance(double linear, double angular, double parametric)
        : linear_(linear), angular_(angular), parametric_(parametric) {}

    /// Defaults scaled to a model whose bounding-box diagonal is `model_size`.
    static Tolerance for_model_size(double model_size);

    constexpr double linear() const { return linear_; }
    constexpr double angular() const { return angular_; }
    constexpr double parametric() const { return parametric_; }

    Tolerance with_linear(double linear) const { return {linear, angular_, parametric_}; }
    Tolerance with_angular(double angular) const { return {linear_, angular, parametric_}; }
    Tolerance with_parametric(double parametric) const { return {linear_, angular_, parametric}; }

    /// The same three settings (what a cache of answers found with one tolerance checks).
    friend bool operator==(const Tolerance&, const Tolerance&) = default;

    // Lengths and points (linear).
    bool is_zero(double length) const;
    bool same_length(double a, double b) const;
    bool same_point(const Point3& a, const Point3& b) const;
    bool same_point(const Point2& a, const Point2& b) const;
    bool is_zero_vector(const Vector3& v) const;

    // Directions (angular). Inputs need not be unit vectors; a zero vector is never the same
    // direction as anything, nor parallel to anything.
    bool same_direction(const Vector3& a, const Vector3& b) const;
    bool opposite_direction(const Vector3& a, const Vector3& b) const;
    bool parallel(const Vector3& a, const Vector3& b) const;
    bool perpendicular(const Vector3& a, const Vector3& b) const;
    bool same_angle(double a, double b) const;
    /// Same angle modulo a full turn.
    bool same_angle_mod_2pi(double a, double b) const;

    // Parameters (parametric).
    bool same_parameter(double a, double b) const;

    // Relative comparison of magnitudes such as radii: |a-b| <= linear, so radius checks
    // share the linear scale.
    bool same_radius(double a, double b) const { return same_length(a, b); }

  private:
    double linear_ = kDefaultRelativeLinear;
    double angular_ = kDefaultAngular;
    double parametric_ = kDefaultParametric;
};

/// The unsigned angle between two vectors in [0, pi], accurate near 0 and pi (atan2 form).
double angle_between(const Vector3& a, const Vector3& b);

}  // namespace brepscope
