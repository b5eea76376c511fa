#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "brepscope/analysis/measures/measures.hpp"
#include "brepscope/kernel/topology/topology.hpp"

using namespace brepscope;
using namespace brepscope::topology;
using namespace brepscope::analysis::measures;

TEST_CASE("smoke: unit cube") {
    Model m;
    const SolidId s = make_box(m, Frame(), 1, 1, 1);
    const Tolerance tol;
    const MassProperties mp = solid_mass_properties(m, s, tol);
    CHECK(mp.ok());
    CHECK(mp.area == Approx(6.0).epsilon(1e-12));
    CHECK(mp.volume == Approx(1.0).epsilon(1e-12));
}
