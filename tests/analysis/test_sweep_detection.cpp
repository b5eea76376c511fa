#include <catch2/catch.hpp>

#include <numbers>
#include <sstream>

#include "brepscope/analysis/base_metrics.hpp"
#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/fixtures/builders/countersunk_washer.hpp"
#include "brepscope/fixtures/builders/prisms.hpp"
#include "brepscope/fixtures/builders/revolved.hpp"
#include "brepscope/fixtures/builders/tetrahedron.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "complexity/sweep_detection.hpp"

using namespace brepscope;
using namespace brepscope::analysis;
using namespace brepscope::topology;
using fixtures::make_countersunk_washer;
using fixtures::make_domed_cylinder;
using fixtures::make_half_sphere;
using fixtures::make_l_bracket;
using fixtures::make_plate_with_hole_row;
using fixtures::make_tetrahedron;

namespace {

const Tolerance kTol;

}  // namespace

namespace {

std::string describe(const SweepResult& r) {
    std::ostringstream s;
    s << "value " << r.value << " reason '" << r.reason << "' sources";
    for (const FaceId f : r.source_faces) {
        s << ' ' << f.value();
    }
    s << " targets";
    for (const FaceId f : r.target_faces) {
        s << ' ' << f.value();
    }
    s << " schemes";
    for (const FaceScheme x : r.schemes) {
        s << ' ' << to_string(x);
    }
    s << " chains " << r.chains.size();
    return s.str();
}

const char* kind_name(const Model& m, FaceId f) {
    return std::visit(
        [](const auto& s) -> const char* {
            using S = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<S, Plane>) {
                return "plane";
            } else if constexpr (std::is_same_v<S, CylindricalSurface>) {
                return "cylinder";
            } else {
                return "other";
            }
        },
        m.face_surface(f));
}

// The outward normal of a planar face.
Vector3 plane_normal(const Model& m, FaceId f) {
    const Plane& p = std::get<Plane>(m.face_surface(f));
    return m.face(f).same_sense ? p.normal() : Vector3(-p.normal());
}

void require_single_caps(const SweepResult& r) {
    INFO(describe(r));
    REQUIRE(r.sweepable);
    REQUIRE(r.source_faces.size() == 1);
    REQUIRE(r.target_faces.size() == 1);
}

}  // namespace

TEST_CASE("sweep: a cube sweeps between two opposite faces", "[analysis][sweep]") {
    Model m;
    const SolidId s = make_box(m, Frame(), 2, 3, 4);
    const SweepResult r = detect_sweep(m, s, kTol);
    require_single_caps(r);
    CHECK(r.value == kSweepableValue);
    CHECK(r.linking_faces.size() == 4);
    for (const FaceScheme x : r.schemes) {
        CHECK(x == FaceScheme::submappable);
    }
    // Three rings of four faces (x, y, z), none self-intersecting.
    CHECK(r.chains.size() == 3);
    for (const SweepChain& c : r.chains) {
        CHECK(c.faces.size() == 4);
        CHECK(c.complete);
    }
    const Vector3 ns = plane_normal(m, r.source_faces[0]);
    const Vector3 nt = plane_normal(m, r.target_faces[0]);
    CHECK(ns.dot(nt) == Approx(-1.0));
    REQUIRE(r.direction.has_value());
    CHECK(r.direction->dot(nt) == Approx(1.0));
}

TEST_CASE("sweep: an extruded L-bracket sweeps between its two L faces", "[analysis][sweep]") {
    Model m;
    const SolidId s = make_l_bracket(m, Frame(), 5, 4, 1, 3);
    const SweepResult r = detect_sweep(m, s, kTol);
    require_single_caps(r);
    CHECK(r.linking_faces.size() == 6);
    // The caps are the L faces, perpendicular to the extrusion (z).
    CHECK(std::abs(plane_normal(m, r.source_faces[0]).z()) == Approx(1.0));
    CHECK(std::abs(plane_normal(m, r.target_faces[0]).z()) == Approx(1.0));
    CHECK(face_edges(m, r.source_faces[0]).size() == 6);
    REQUIRE(r.direction.has_value());
    CHECK(std::abs(r.direction->z()) == Approx(1.0));
}

TEST_CASE("sweep: a plate with through holes sweeps through its thickness", "[analysis][sweep]") {
    Model m;
    const SolidId s = make_plate_with_hole_row(m, Frame(), 10, 6, 1, 2);
    const SweepResult r = detect_sweep(m, s, kTol);
    require_single_caps(r);
    CHECK(face_loops(m, r.source_faces[0]).size() == 3);
    CHECK(face_loops(m, r.target_faces[0]).size() == 3);
    std::size_t bands = 0, holes = 0;
    for (std::size_t k = 0; k < r.faces.size(); ++k) {
        bands += r.schemes[k] == FaceScheme::band;
    }
    for (const SweepChain& c : r.chains) {
        holes += c.cylinder_hole;
    }
    CHECK(bands == 2);
    CHECK(holes == 2);
    CHECK(r.linking_faces.size() == 6);
}

TEST_CASE("sweep: a cylinder and a frustum sweep between their caps", "[analysis][sweep]") {
    Model m;
    const SolidId cyl = make_cylinder(m, Frame(), 1.0, 3.0);
    const SolidId fru = make_cone(m, Frame(), 2.0, 1.0, 1.5);
    for (const SolidId s : {cyl, fru}) {
        const SweepResult r = detect_sweep(m, s, kTol);
        require_single_caps(r);
        CHECK(r.linking_faces.size() == 1);
        CHECK(std::string(kind_name(m, r.source_faces[0])) == "plane");
        CHECK(std::string(kind_name(m, r.target_faces[0])) == "plane");
        REQUIRE(r.direction.has_value());
        CHECK(std::abs(r.direction->z()) == Approx(1.0));
    }
}

TEST_CASE("sweep: primitives score 0.95", "[analysis][sweep]") {
    Model m;
    const Frame f;
    const std::pair<SolidId, Primitive> parts[] = {
        {make_sphere(m, f, 2.0), Primitive::sphere},
        {make_torus(m, f, 3.0, 1.0), Primitive::torus},
        {make_cone(m, f, 2.0, 0.0, 3.0), Primitive::cone},
        {make_half_sphere(m, f, 2.0), Primitive::half_sphere},
        {make_tetrahedron(m, {Point3(0, 0, 0), Point3(1, 0, 0), Point3(0, 1, 0), Point3(0, 0, 1)}),
         Primitive::tetrahedron},
    };
    for (const auto& [s, p] : parts) {
        const SweepResult r = detect_sweep(m, s, kTol);
        INFO(to_string(p) << ": " << describe(r));
        CHECK_FALSE(r.sweepable);
        CHECK(r.primitive == p);
        CHECK(r.value == kPrimitiveValue);
    }
    // Without degenerate pole edges too.
    BuildOptions no_poles;
    no_poles.degenerate_pole_edges = false;
    const SolidId cone = make_cone(m, f, 2.0, 0.0, 3.0, no_poles);
    CHECK(detect_sweep(m, cone, kTol).primitive == Primitive::cone);
    CHECK(detect_sweep(m, make_sphere(m, f, 1.0, no_poles), kTol).primitive == Primitive::sphere);
}

TEST_CASE("sweep: a cylinder with a spherical end is a partial sweep", "[analysis][sweep]") {
    Model m;
    const double r0 = 1.0, h = 2.0;
    const SolidId s = make_domed_cylinder(m, Frame(), r0, h);
    const SweepResult r = detect_sweep(m, s, kTol);
    INFO(describe(r));
    CHECK_FALSE(r.sweepable);
    CHECK(r.primitive == Primitive::none);
    REQUIRE(r.partial);
    // One chain: the side band round its period. It spans the box in x and y, not z.
    REQUIRE(r.chains.size() == 1);
    CHECK_FALSE(r.chains[0].cylinder_hole);
    CHECK(r.chain_faces == 1);
    CHECK(r.face_fraction == Approx(1.0 / 3.0));
    const double pi = std::numbers::pi;
    const double band = 2 * pi * r0 * h, disk = pi * r0 * r0, dome = 2 * pi * r0 * r0;
    CHECK(r.area_fraction == Approx(band / (band + disk + dome)).epsilon(1e-6));
    CHECK(r.box_axes_equal == 2);
    CHECK(r.mb == 2.0);
    CHECK(r.mh == 1.0);
    CHECK(r.mc == 1.0);
    CHECK(r.unclamped == Approx(2.0 * band / (band + disk + dome)).epsilon(1e-6));
    CHECK(r.value == kPartialSweepCap);  // clamped (docs/complexity.md#partial-sweep)
}

TEST_CASE("sweep: loops declared without an outer bound are read by their turning",
          "[analysis][sweep]") {
    // Some exporters write every loop as FACE_BOUND: the vertex-type sums (4 outer, −4
    // inner) still tell the outer boundary from the holes.
    Model m;
    const SolidId s = make_plate_with_hole_row(m, Frame(), 10, 6, 1, 0);
    const SweepResult ref = detect_sweep(m, s, kTol);
    for (const LoopId l : std::vector<LoopId>(m.loops().begin(), m.loops().end())) {
        m.set_loop_outer(l, false);
    }
    const SweepResult r = detect_sweep(m, s, kTol);
    require_single_caps(r);
    CHECK(r.source_faces == ref.source_faces);
    CHECK(r.target_faces == ref.target_faces);
    CHECK(r.schemes == ref.schemes);
}

TEST_CASE("sweep: an edge within the angular tolerance of 135 degrees takes either type",
          "[analysis][sweep]") {
    // A 45-degree countersink's edges sit at exactly 135 degrees, halfway between the
    // Cartesian types 1 (90) and 0 (180); which side round-off puts them on depends on how
    // the exporter wrote the cone. Both readings within the tolerance must sweep alike.
    for (const double kink : {0.0, 2e-11, -2e-11}) {
        Model m;
        const SolidId s = make_countersunk_washer(m, Frame(), kink);
        INFO("kink " << kink);
        if (kink != 0.0) {
            // Both countersink edges on one side of 135 (their angles add to 270 only
            // when the chamfer is one straight cone).
            std::size_t near_135 = 0, above = 0;
            const measures::FaceSides outward(m, kTol);
            for (const EdgeId e : m.edges()) {
                const auto a = measures::dihedral_angle(m, e, kTol, outward);
                if (a && std::abs(*a - 135.0) < 1e-6) {
                    ++near_135;
                    above += *a > 135.0;
                }
            }
            CHECK(near_135 == 2);
            CHECK(above == (kink > 0 ? 2 : 0));
        }
        const SweepResult r = detect_sweep(m, s, kTol);
        require_single_caps(r);
        // The washer's two flat faces are the caps, the countersink links them.
        CHECK(std::string(kind_name(m, r.source_faces[0])) == "plane");
        CHECK(std::string(kind_name(m, r.target_faces[0])) == "plane");
        CHECK(r.linking_faces.size() == (kink == 0.0 ? 3 : 4));
    }
    // A kink the tolerance does see is the paper's rounding: both edges type 0, the cone
    // pieces a cap with the top face, and the hole cannot link them to the bottom.
    Model m;
    const SolidId s = make_countersunk_washer(m, Frame(), 1e-6);
    const SweepResult r = detect_sweep(m, s, kTol);
    INFO(describe(r));
    CHECK_FALSE(r.sweepable);
}
