#pragma once

// What the measures tests share besides their parts (which come from the fixtures
// library): random placements, models stripped of their p-curves, the accuracy analytic
// parts must reach, and the poles of flat test patches.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/fixtures/builders/box_with_bspline_top.hpp"
#include "brepscope/fixtures/builders/bspline_parts.hpp"
#include "brepscope/fixtures/builders/folded_plate.hpp"
#include "brepscope/fixtures/builders/plate_with_hole_near_edge.hpp"
#include "brepscope/fixtures/builders/prisms.hpp"
#include "brepscope/fixtures/builders/revolved.hpp"
#include "brepscope/fixtures/builders/seamless_cylinder.hpp"
#include "brepscope/kernel/topology/topology.hpp"

namespace measures_test {

using namespace brepscope;
using namespace brepscope::topology;
using fixtures::make_box_with_bspline_top;
using fixtures::make_bspline_disk;
using fixtures::make_folded_plate;
using fixtures::make_l_bracket;
using fixtures::make_plate_with_hole_near_edge;
using fixtures::make_seamless_cylinder;
using fixtures::make_slot;
using fixtures::make_spherical_cap;
using fixtures::make_two_hole_plate;
using fixtures::make_wedge;
using fixtures::planar_bspline;

constexpr double kPi = std::numbers::pi;

/// A random rigid placement (deterministic for a seed).
inline Frame random_frame(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Point3 o(5 * u(rng), 5 * u(rng), 5 * u(rng));
    Vector3 z(u(rng), u(rng), u(rng));
    Vector3 x(u(rng), u(rng), u(rng));
    return Frame(o, z, x);
}

/// A copy of the model with every p-curve dropped (as files without PCURVEs read).
inline Model without_pcurves(const Model& m) {
    Model c = m;
    for (const HalfEdgeId h : c.half_edges()) {
        c.set_pcurve(h, PCurveId());
    }
    return c;
}

// Analytic fixtures must come out to this relative accuracy.
inline constexpr double kRel = 1e-9;

inline double rel(double got, double want) {
    return std::abs(got - want) / std::abs(want);
}

// Poles of the patch (u, v) -> (x(u), y(v), z): the tensor product of two control
// polygons, u-major as BSplineSurface stores them.
inline std::vector<Point3> grid_poles(std::span<const double> xs, std::span<const double> ys,
                                      double z) {
    std::vector<Point3> poles;
    for (const double x : xs) {
        for (const double y : ys) {
            poles.emplace_back(x, y, z);
        }
    }
    return poles;
}

// The unit box's area, volume and centroid, to round-off.
inline void check_unit_box_exactly(const analysis::measures::MassProperties& mp) {
    REQUIRE(mp.ok());
    CHECK(rel(mp.area, 6.0) < 1e-13);
    CHECK(rel(mp.volume, 1.0) < 1e-13);
    CHECK((mp.centroid - Point3(0.5, 0.5, 0.5)).norm() < 1e-13);
}

}  // namespace measures_test
