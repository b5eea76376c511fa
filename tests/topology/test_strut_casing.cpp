#include <numbers>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/same_geometry.hpp"
#include "brepscope/kernel/topology/strut_casing.hpp"
#include "support.hpp"

using namespace topo_test;

TEST_CASE("strut casing: counts, valid, genus, struts are exact rotated copies",
          "[topology][builders]") {
    const Tolerance tol = test_tolerance();
    for (const int n : {3, 14}) {
        INFO(n << " struts");
        Model m;
        BuildOptions o;
        o.tolerance = tol;
        StrutCasingSpec spec;
        spec.struts = n;
        make_strut_casing(m, tilted_frame(), spec, o);
        const auto sn = static_cast<std::size_t>(n);
        const TopologyCounts c = counts(m);
        CHECK(c.faces == 8 + 9 * sn);
        CHECK(c.model_edges == 8 + 24 * sn);
        CHECK(c.seam_edges == 4);
        CHECK(c.vertices == 8 + 16 * sn);
        REQUIRE_VALID(m, tol);
        // The bore and the n windows between the struts are handles; the blind voids not.
        CHECK(shell_euler(m, *m.shells().begin()).genus == n + 1);
        // Faces 8 + 9k .. are strut k: strut 0's surfaces turned by 2πk/n.
        std::vector<FaceId> faces(m.faces().begin(), m.faces().end());
        const Frame f = tilted_frame();
        for (int k = 1; k < n; ++k) {
            const Transform rot = turn_about(f, 2 * std::numbers::pi * k / n);
            for (std::size_t i = 0; i < 9; ++i) {
                const FaceId a = faces[8 + i], b = faces[8 + 9 * static_cast<std::size_t>(k) + i];
                CHECK(same_surface(transformed(m.face_surface(a), rot), m.face_surface(b), tol));
            }
        }
    }
    Model m;
    StrutCasingSpec wide;
    wide.struts = 40;  // roots 13 degrees wide, sectors 9
    CHECK_THROWS_AS(make_strut_casing(m, Frame(), wide), GeometryError);
    StrutCasingSpec rings;
    rings.r2 = rings.r1;  // no gap between the rings
    CHECK_THROWS_AS(make_strut_casing(m, Frame(), rings), GeometryError);
    StrutCasingSpec hollow;
    hollow.void_half_width = hollow.strut_half_width;  // no wall left
    CHECK_THROWS_AS(make_strut_casing(m, Frame(), hollow), GeometryError);
}
