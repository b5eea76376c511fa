#pragma once

#include <memory>
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include "brepscope/kernel/bspline_curve.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope::topology {

/// A p-curve is a 2D curve in a face's (u, v) parameter domain. brepscope's p-curves are
/// *same-parameter*: a half-edge's p-curve is evaluated at the parameter t of its edge's 3D
/// curve, so surface(pcurve(t)) ≈ curve(t) over the edge's range. (STEP's PCURVE says the
/// same through its SURFACE_CURVE; an importer whose file says otherwise reparametrises.)

/// p(t) = origin + t * direction.
struct PLine {
    Point2 origin = Point2::Zero();
    Vector2 direction = Vector2::UnitX();
};

/// p(t) = center + a cos t + b sin t: a circle or ellipse in the (u, v) plane, turning either
/// way (a 3D circle on a plane maps to one; a := r x_2d, b := r y_2d).
struct PConic {
    Point2 center = Point2::Zero();
    Vector2 a = Vector2::UnitX();
    Vector2 b = Vector2::UnitY();
};

/// A 2D B-spline (optionally rational), stored as a BSplineCurve whose poles have z = 0.
/// The spline is held by a shared immutable pointer (as OffsetSurface holds its basis):
/// copies are cheap, it is never mutated, so PCurve still behaves as a value, and the
/// variant stays small (lines and conics are most p-curves).
struct PBSpline {
    std::shared_ptr<const BSplineCurve> spline;
    const BSplineCurve& curve() const { return *spline; }
};

using PCurve = std::variant<PLine, PConic, PBSpline>;

/// A 2D B-spline from 2D poles (validated like BSplineCurve: throws GeometryError).
PBSpline make_pbspline(int degree, std::vector<double> knots, const std::vector<Point2>& poles,
                       std::vector<double> weights = {}, bool periodic = false);

Point2 point(const PCurve& c, double t);
Vector2 derivative(const PCurve& c, double t);
/// The same p-curve moved by `offset` in (u, v) (a whole period on a periodic surface).
PCurve shifted(const PCurve& c, const Vector2& offset);
/// "line2d", "conic2d", "bspline2d".
std::string_view kind_name(const PCurve& c);

/// The p-curve of `curve` on `surface` over `range`, when brepscope can write it exactly:
/// any line, circle, ellipse or B-spline lying in a plane (an exact 2D image), and any curve
/// whose (u, v) image is a straight line in parameter space — rulings and coaxial circles of
/// cylinders and cones, meridians and parallels of spheres and tori, the swept curve's
/// isolines of revolutions and extrusions. The result is verified by sampling against the
/// 3D curve to within tol.linear; nullopt when the image is not of these kinds. Periodic
/// coordinates are returned on the branch of the point at mid-range, in the surface's base
/// period; callers align consecutive p-curves of a loop with align_to().
std::optional<PCurve> pcurve_on_surface(const Surface& surface, const Curve& curve,
                                        const Interval& range, const Tolerance& tol);

/// The whole-period offset (in each periodic direction of `surface`) that moves `from` nearest
/// to `to`; zero in non-periodic directions.
Vector2 period_offset(const Surface& surface, const Point2& from, const Point2& to);

/// Largest distance between surface(pcurve(t)) and curve(t) at `samples` parameters spread
/// over `range` (ends included).
double pcurve_deviation(const Surface& surface, const PCurve& pcurve, const Curve& curve,
                        const Interval& range, int samples);

}  // namespace brepscope::topology
