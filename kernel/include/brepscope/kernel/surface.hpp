#pragma once

#include <optional>
#include <string_view>
#include <variant>

#include "brepscope/kernel/bspline_surface.hpp"
#include "brepscope/kernel/conical_surface.hpp"
#include "brepscope/kernel/cylindrical_surface.hpp"
#include "brepscope/kernel/offset_surface.hpp"
#include "brepscope/kernel/plane.hpp"
#include "brepscope/kernel/spherical_surface.hpp"
#include "brepscope/kernel/surface_of_extrusion.hpp"
#include "brepscope/kernel/surface_of_revolution.hpp"
#include "brepscope/kernel/toroidal_surface.hpp"

namespace brepscope {

/// A surface is a value: one of the concrete kinds, dispatched with std::visit.
using Surface =
    std::variant<Plane, CylindricalSurface, ConicalSurface, SphericalSurface, ToroidalSurface,
                 BSplineSurface, SurfaceOfRevolution, SurfaceOfExtrusion, OffsetSurface>;

struct SurfaceHolder {
    Surface surface;
};

/// The surface at signed distance `distance` along the normal of `basis`.
OffsetSurface offset(Surface basis, double distance);
inline const Surface& basis(const OffsetSurface& s) {
    return s.basis_holder().surface;
}

Point3 point(const Surface& s, double u, double v);
SurfaceDerivatives derivatives(const Surface& s, double u, double v);
/// The point, Su and Sv exactly as derivatives() gives them; the second derivatives are
/// unspecified (zero for a B-spline, whose first derivatives alone cost half as much).
SurfaceDerivatives first_derivatives(const Surface& s, double u, double v);
std::optional<Vector3> unit_normal(const Surface& s, double u, double v, const Tolerance& tol = {});
SurfaceDomain domain(const Surface& s);
bool is_u_periodic(const Surface& s);
bool is_v_periodic(const Surface& s);
/// Whether the surface meets itself across the ends of its u (v) domain without being
/// periodic there: bounded in that direction, and its two boundary iso-lines the same
/// curve within tol.linear (sampled), as a clamped B-spline written for a revolved or
/// swept band is.
bool closes_in_u(const Surface& s, const Tolerance& tol);
bool closes_in_v(const Surface& s, const Tolerance& tol);
double u_period(const Surface& s);
double v_period(const Surface& s);
Singularities singularities(const Surface& s, const Tolerance& tol = {});
Surface transformed(const Surface& s, const Transform& t);
/// "plane", "cylinder", "cone", "sphere", "torus", "bspline", "revolution", "extrusion",
/// "offset".
std::string_view kind_name(const Surface& s);

/// The rotation axis of a surface that has one (cylinder, cone, sphere, torus, surface of
/// revolution); the symmetry analysis reads it.
std::optional<Axis> rotation_axis(const Surface& s);

}  // namespace brepscope
