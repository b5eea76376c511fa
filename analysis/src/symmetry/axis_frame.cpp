#include "axis_frame.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::analysis {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Points inside a curved edge for angular extents. A conic's parameter is its angle: one
// sample per degree puts the sampled extent of a bolt hole within 1e-5 rad of the true
// one. Other curves get a fixed count (a B-spline boundary of a blade is gently curved).
// A line needs only its ends: its angle about an axis it does not cross is monotonic.
constexpr double kConicSampleTurn = std::numbers::pi / 180.0;
constexpr int kCurveInteriorSamples = 31;
}  // namespace

Axis canonical_axis(const Axis& axis) {
    Vector3 d = axis.direction.normalized();
    int big = 0;
    for (int i = 1; i < 3; ++i) {
        if (std::abs(d[i]) > std::abs(d[big]))
            big = i;
    }
    if (d[big] < 0.0)
        d = -d;
    const Point3 foot = axis.origin - axis.origin.dot(d) * d;
    // Adding +0 turns a negative zero into a positive one, so equal axes print the same.
    return {foot + Vector3::Zero(), d + Vector3::Zero()};
}

AxisFrame AxisFrame::about(const Axis& axis) {
    AxisFrame f;
    f.axis = {axis.origin, axis.direction.normalized()};
    const Vector3& z = f.axis.direction;
    Vector3 x = Vector3::UnitX() - Vector3::UnitX().dot(z) * z;
    // World x nearly along the axis: use world y (any fixed choice keeps output stable).
    constexpr double kMinProjected = 0.5;
    if (x.norm() < kMinProjected)
        x = Vector3::UnitY() - Vector3::UnitY().dot(z) * z;
    f.x = x.normalized();
    f.y = z.cross(f.x);
    return f;
}

double AxisFrame::radius(const Point3& p) const {
    const Vector3 d = p - axis.origin;
    return (d - d.dot(axis.direction) * axis.direction).norm();
}

double AxisFrame::height(const Point3& p) const {
    return (p - axis.origin).dot(axis.direction);
}

double AxisFrame::polar_angle(const Point3& p) const {
    const Vector3 d = p - axis.origin;
    double a = std::atan2(d.dot(y), d.dot(x));
    if (a < 0.0)
        a += kTwoPi;
    return a >= kTwoPi ? a - kTwoPi : a;
}

AngularArc covering_arc(std::vector<double> angles) {
    if (angles.empty())
        return {};
    std::sort(angles.begin(), angles.end());
    double best_gap = angles.front() + kTwoPi - angles.back();
    double start = angles.front();
    for (std::size_t i = 1; i < angles.size(); ++i) {
        const double gap = angles[i] - angles[i - 1];
        if (gap > best_gap) {
            best_gap = gap;
            start = angles[i];
        }
    }
    return {start, kTwoPi - best_gap};
}

bool arc_contains(const AngularArc& arc, double angle, const Tolerance& tol) {
    double d = std::fmod(angle - arc.start, kTwoPi);
    if (d < 0.0)
        d += kTwoPi;
    return d <= arc.span + tol.angular() || tol.same_angle_mod_2pi(angle, arc.start);
}

Tolerance angle_tolerance_at(const Tolerance& tol, double radius) {
    if (!(radius > tol.linear()))
        return tol;
    return tol.with_angular(std::max(tol.angular(), tol.linear() / radius));
}

void edge_samples(const topology::Model& model, topology::EdgeId e, std::vector<Point3>& out) {
    const topology::Edge& ed = model.edge(e);
    out.push_back(model.vertex(ed.start).point);
    if (ed.curve.valid() && ed.range.is_bounded()) {
        const Curve& c = model.curve(ed.curve);
        int samples = kCurveInteriorSamples;
        if (std::holds_alternative<Line>(c))
            samples = 0;
        else if (std::holds_alternative<Circle>(c) || std::holds_alternative<Ellipse>(c))
            samples = static_cast<int>(std::ceil(ed.range.length() / kConicSampleTurn));
        for (int i = 1; i <= samples; ++i) {
            const double t = ed.range.lo + ed.range.length() * i / (samples + 1.0);
            out.push_back(point(c, t));
        }
    }
    out.push_back(model.vertex(ed.end).point);
}

std::vector<Point3> boundary_samples(const topology::Model& model,
                                     std::span<const topology::FaceId> faces) {
    std::vector<Point3> out;
    for (const topology::FaceId f : faces) {
        for (const topology::EdgeId e : topology::face_edges(model, f))
            edge_samples(model, e, out);
    }
    return out;
}

AngularArc angular_extent(const topology::Model& model, std::span<const topology::FaceId> faces,
                          const AxisFrame& frame, const Tolerance& tol) {
    std::vector<double> angles;
    for (const Point3& p : boundary_samples(model, faces)) {
        if (!tol.is_zero(frame.radius(p)))
            angles.push_back(frame.polar_angle(p));
    }
    return covering_arc(std::move(angles));
}

}  // namespace brepscope::analysis
