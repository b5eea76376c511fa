#pragma once

// What the measures tests share besides their parts (which come from the fixtures
// library): random placements, and models stripped of their p-curves.

#include <cmath>
#include <numbers>
#include <random>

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

}  // namespace measures_test
