#include "brepscope/kernel/topology/patterns.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope::topology {

namespace {

void require_count(int count, const char* what) {
    if (count < 1) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            std::string(what) + " needs a count >= 1");
    }
}

template <class Map>
ProfileLoop moved(const ProfileLoop& loop, const Map& map) {
    ProfileLoop out;
    out.reserve(loop.size());
    for (const ProfileSegment& s : loop) {
        ProfileSegment t = s;
        t.start = map(s.start);
        if (s.arc_center) {
            t.arc_center = map(*s.arc_center);
        }
        out.push_back(t);
    }
    return out;
}

}  // namespace

std::vector<ProfileLoop> circular_pattern(const ProfileLoop& loop, const Point2& center, int count,
                                          double angle) {
    require_count(count, "circular pattern");
    std::vector<ProfileLoop> out;
    out.reserve(static_cast<std::size_t>(count));
    out.push_back(loop);
    for (int k = 1; k < count; ++k) {
        const double a = k * angle;
        const double c = std::cos(a), s = std::sin(a);
        out.push_back(moved(loop, [&](const Point2& p) {
            const Point2 d = p - center;
            return Point2(center.x() + c * d.x() - s * d.y(), center.y() + s * d.x() + c * d.y());
        }));
    }
    return out;
}

std::vector<ProfileLoop> circular_pattern(const ProfileLoop& loop, const Point2& center,
                                          int count) {
    require_count(count, "circular pattern");
    return circular_pattern(loop, center, count, 2.0 * std::numbers::pi / count);
}

std::vector<ProfileLoop> linear_pattern(const ProfileLoop& loop, const Vector2& step_u, int count_u,
                                        const Vector2& step_v, int count_v) {
    require_count(count_u, "linear pattern");
    require_count(count_v, "linear pattern");
    std::vector<ProfileLoop> out;
    out.reserve(static_cast<std::size_t>(count_u) * static_cast<std::size_t>(count_v));
    for (int j = 0; j < count_v; ++j) {
        for (int i = 0; i < count_u; ++i) {
            const Vector2 d = i * step_u + j * step_v;
            out.push_back(moved(loop, [&](const Point2& p) { return Point2(p + d); }));
        }
    }
    return out;
}

ProfileLoop circle_loop(const Point2& center, double radius, double start_angle) {
    if (!(radius > 0.0)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter, "circle radius must be positive");
    }
    return {
        arc_from(center + radius * Point2(std::cos(start_angle), std::sin(start_angle)), center)};
}

}  // namespace brepscope::topology
