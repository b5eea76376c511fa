#include "brepscope/kernel/nurbs_construction.hpp"

#include <cmath>
#include <numbers>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/same_geometry.hpp"

namespace brepscope {

namespace {

[[noreturn]] void invalid(const char* what) {
    throw GeometryError(GeometryErrorKind::invalid_parameter, what);
}

}  // namespace

BSplineCurve nurbs_arc(const Frame& frame, double radius, double a0, double a1,
                       const Tolerance& tol) {
    const double span = a1 - a0;
    if (!(radius > 0.0) || !(span > 0.0) || span > 2.0 * std::numbers::pi + tol.angular()) {
        invalid("nurbs_arc needs radius > 0 and a0 < a1 <= a0 + 2 pi");
    }
    const int segments =
        static_cast<int>(std::ceil((span - tol.angular()) / (0.5 * std::numbers::pi)));
    const double theta = span / segments;
    const double w = std::cos(0.5 * theta);
    auto at = [&](double a, double r) {
        return frame.to_world(Vector3(r * std::cos(a), r * std::sin(a), 0.0));
    };
    std::vector<Point3> poles;
    std::vector<double> weights;
    std::vector<double> knots = {0.0, 0.0, 0.0};
    for (int i = 0; i < segments; ++i) {
        const double s = a0 + i * theta;
        if (i == 0) {
            poles.push_back(at(s, radius));
            weights.push_back(1.0);
        }
        poles.push_back(at(s + 0.5 * theta, radius / w));
        weights.push_back(w);
        poles.push_back(at(s + theta, radius));
        weights.push_back(1.0);
        const double k = static_cast<double>(i + 1) / segments;
        knots.insert(knots.end(), i + 1 < segments ? 2 : 3, k);
    }
    return BSplineCurve(2, std::move(knots), std::move(poles), std::move(weights));
}

BSplineSurface ruled_surface(const BSplineCurve& c0, const BSplineCurve& c1, const Tolerance& tol) {
    bool compatible = c0.degree() == c1.degree() && c0.poles().size() == c1.poles().size() &&
                      c0.weights().size() == c1.weights().size() &&
                      c0.knots().size() == c1.knots().size();
    // The same knots, not merely the same up to reparametrisation: u must mean the same on
    // both curves for the rulings to join corresponding points.
    for (std::size_t i = 0; compatible && i < c0.knots().size(); ++i) {
        compatible = tol.same_parameter(c0.knots()[i], c1.knots()[i]);
    }
    for (std::size_t i = 0; compatible && i < c0.weights().size(); ++i) {
        compatible = same_weight(c0.weights()[i], c1.weights()[i], tol);
    }
    if (!compatible) {
        invalid("ruled_surface needs curves with the same degree, knots and weights");
    }
    const std::size_t n = c0.poles().size();
    std::vector<Point3> poles;
    std::vector<double> weights;
    for (std::size_t i = 0; i < n; ++i) {
        poles.push_back(c0.poles()[i]);
        poles.push_back(c1.poles()[i]);
        if (!c0.weights().empty()) {
            weights.push_back(c0.weights()[i]);
            weights.push_back(c1.weights()[i]);
        }
    }
    return BSplineSurface(c0.degree(), 1, c0.knots(), {0.0, 0.0, 1.0, 1.0}, static_cast<int>(n), 2,
                          std::move(poles), std::move(weights));
}

}  // namespace brepscope
