#pragma once

#include <vector>

#include "brepscope/kernel/topology/builders.hpp"

namespace brepscope::topology {

// Patterns of profile features: copies of a profile loop (a hole, a boss outline) placed
// by rigid motions of the profile plane, for make_extrusion's inner loops. Each copy is
// the original moved exactly (points and arc centres transformed), so copies match by the
// motion up to round-off.

/// `loop` rotated about `center` by k × `angle` (radians, counter-clockwise) for
/// k = 0 .. count − 1; copy 0 is `loop` itself. count >= 1.
std::vector<ProfileLoop> circular_pattern(const ProfileLoop& loop, const Point2& center, int count,
                                          double angle);
/// The same with the copies spread evenly over a full turn (angle = 2π / count).
std::vector<ProfileLoop> circular_pattern(const ProfileLoop& loop, const Point2& center, int count);

/// `loop` translated by i × step_u + j × step_v for i < count_u, j < count_v, in the order
/// j major, i minor (rows of a grid); copy 0 is `loop`. Counts >= 1.
std::vector<ProfileLoop> linear_pattern(const ProfileLoop& loop, const Vector2& step_u, int count_u,
                                        const Vector2& step_v = Vector2::Zero(), int count_v = 1);

/// A full-circle profile loop (one arc segment) of radius r about `center`, starting at
/// the point at `start_angle` radians.
ProfileLoop circle_loop(const Point2& center, double radius, double start_angle = 0.0);

}  // namespace brepscope::topology
