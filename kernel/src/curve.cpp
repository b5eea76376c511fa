#include "brepscope/kernel/curve.hpp"

namespace brepscope {

Point3 point(const Curve& c, double t) {
    return std::visit([t](const auto& k) { return k.point(t); }, c);
}

CurveDerivatives derivatives(const Curve& c, double t) {
    return std::visit([t](const auto& k) { return k.derivatives(t); }, c);
}

Interval range(const Curve& c) {
    return std::visit([](const auto& k) { return k.range(); }, c);
}

bool is_periodic(const Curve& c) {
    return std::visit([](const auto& k) { return k.is_periodic(); }, c);
}

double period(const Curve& c) {
    return std::visit([](const auto& k) { return k.period(); }, c);
}

Curve transformed(const Curve& c, const Transform& t) {
    return std::visit([&t](const auto& k) -> Curve { return k.transformed(t); }, c);
}

namespace {
struct CurveKindName {
    std::string_view operator()(const Line&) const { return "line"; }
    std::string_view operator()(const Circle&) const { return "circle"; }
    std::string_view operator()(const Ellipse&) const { return "ellipse"; }
    std::string_view operator()(const Parabola&) const { return "parabola"; }
    std::string_view operator()(const Hyperbola&) const { return "hyperbola"; }
    std::string_view operator()(const BSplineCurve&) const { return "bspline"; }
};
}  // namespace

std::string_view kind_name(const Curve& c) {
    return std::visit(CurveKindName{}, c);
}

}  // namespace brepscope
