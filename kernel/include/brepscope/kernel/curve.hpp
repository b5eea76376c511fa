#pragma once

#include <string_view>
#include <variant>

#include "brepscope/kernel/bspline_curve.hpp"
#include "brepscope/kernel/circle.hpp"
#include "brepscope/kernel/ellipse.hpp"
#include "brepscope/kernel/hyperbola.hpp"
#include "brepscope/kernel/line.hpp"
#include "brepscope/kernel/parabola.hpp"

namespace brepscope {

/// A 3D curve is a value: one of the concrete kinds. New kinds are added here and every
/// free function below dispatches over them with std::visit.
using Curve = std::variant<Line, Circle, Ellipse, Parabola, Hyperbola, BSplineCurve>;

Point3 point(const Curve& c, double t);
CurveDerivatives derivatives(const Curve& c, double t);
Interval range(const Curve& c);
bool is_periodic(const Curve& c);
double period(const Curve& c);
Curve transformed(const Curve& c, const Transform& t);
/// "line", "circle", "ellipse", "parabola", "hyperbola", "bspline".
std::string_view kind_name(const Curve& c);

}  // namespace brepscope
