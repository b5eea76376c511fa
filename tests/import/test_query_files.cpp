// Geometric queries on imported files: B-spline halves of a cylinder against the cylinder's
// closed form, and the share of random points found inside a free-form part (a bladed hub)
// against its volume measured by quadrature, a second method; on the corpus, containment
// checked against the side of the closest boundary point.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/query_index.hpp"
#include "brepscope/step/import.hpp"
#include "support/corpus.hpp"
#include "support/random_points.hpp"

using namespace brepscope;
using namespace brepscope::topology;

namespace {

std::filesystem::path fixture(const std::string& name) {
    return test_support::source_dir() / "fixtures" / "step" / (name + ".step");
}

using test_support::random_points;

}  // namespace

TEST_CASE("queries: a cylinder written as NURBS halves is the cylinder's closed form",
          "[queries][import]") {
    for (const char* name : {"cylinder_half_nurbs", "cylinder_nurbs_halves", "cylinder"}) {
        INFO(name);
        const step::ImportResult r = step::import_file(fixture(name));
        REQUIRE(r.solids.size() == 1);
        const QueryIndex q(r.model, r.tolerance);
        const SolidId s = r.solids[0].solid;
        // Radius 10 about z, from z = 0 to 20.
        for (const Point3& p : random_points(600, Vector3(-13, -13, -3), Vector3(13, 13, 23), 4)) {
            const double rho = std::hypot(p.x(), p.y());
            const bool inside = rho < 10 && p.z() > 0 && p.z() < 20;
            const double dz = std::max({-p.z(), p.z() - 20, 0.0});
            const double distance = inside      ? std::min({10 - rho, p.z(), 20 - p.z()})
                                    : rho <= 10 ? dz
                                                : std::hypot(rho - 10, dz);
            INFO(p.transpose());
            CHECK((q.classify(s, p).containment == Containment::inside) == inside);
            const auto cp = q.closest(s, p);
            REQUIRE(cp);
            CHECK(cp->distance == Approx(distance).margin(1e-7));
        }
    }
}

TEST_CASE("queries: the share of points inside a bladed hub is its measured volume",
          "[queries][import]") {
    const step::ImportResult r = step::import_file(fixture("blade_hub_5"));
    REQUIRE(r.solids.size() == 1);
    const QueryIndex q(r.model, r.tolerance);
    // Around the hub's box (info: [-40, -40, 0] to [40, 40, 25]); its volume is 53375.725
    // by quadrature; 20,000 points give the share to about 2 %.
    const Vector3 lo(-41, -41, -1), hi(41, 41, 26);
    const int n = 20000;
    const auto pts = random_points(n, lo, hi, 9);
    const auto c = q.classify(r.solids[0].solid, pts, 2);
    int inside = 0;
    for (const Classification& x : c) {
        REQUIRE(x.containment != Containment::unknown);
        inside += x.containment == Containment::inside ? 1 : 0;
    }
    const double box = (hi - lo).prod();
    const double share = static_cast<double>(inside) / n;
    const double sigma = box * std::sqrt(share * (1 - share) / n);
    INFO("Monte Carlo " << box * share << " +- " << sigma);
    CHECK(std::abs(box * share - 53375.725) < 4 * sigma);
}

TEST_CASE("queries: on the corpus, containment agrees with the side of the closest point",
          "[queries][import][corpus]") {
    const auto dir = test_support::corpus_step_dir();
    if (!dir) {
        WARN("../shared/corpus not found: corpus query checks skipped");
        return;
    }
    for (const char* name : {"nist_ctc_01_asme1_ap203.stp", "nist_ctc_02_asme1_ap242-e1.stp",
                             "nist_ftc_10_asme1_rb.stp", "nist_ftc_11_asme1_rb.stp"}) {
        INFO(name);
        const step::ImportResult r = step::import_file(*dir / name);
        REQUIRE(!r.solids.empty());
        const SolidId s = r.solids[0].solid;
        const QueryIndex q(r.model, r.tolerance);
        Vector3 lo = Vector3::Constant(1e300), hi = Vector3::Constant(-1e300);
        for (const VertexId v : r.model.vertices()) {
            lo = lo.cwiseMin(r.model.vertex(v).point);
            hi = hi.cwiseMax(r.model.vertex(v).point);
        }
        std::size_t checked = 0;
        for (const Point3& p : random_points(400, lo, hi, 12)) {
            const Classification c = q.classify(s, p);
            if (c.containment == Containment::on)
                continue;
            REQUIRE(c.containment != Containment::unknown);
            const auto cp = q.closest(s, p);
            REQUIRE(cp);
            if (cp->entity.kind != EntityKind::face)
                continue;  // at an edge or vertex the side needs both faces
            // The closest point in a face's interior: p lies along its outward normal when
            // outside. (A band whose loops run against its sense has its normal turned round
            // by the index, as by the measures; the raw normal would then disagree.)
            const auto ray = q.ray_cast(s, p, Vector3(cp->point - p).normalized(), false);
            REQUIRE(!ray.empty());
            const bool outside = ray[0].normal.dot(cp->point - p) < 0.0;
            CHECK(outside == (c.containment == Containment::outside));
            ++checked;
        }
        CHECK(checked > 100);
    }
}
