// The three-step face test's edge and orientation rules: edges whose curves are written
// differently but are the same intersection of the same surface pair, and faces written on
// reversed surfaces with opposite senses.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/fixtures/builders/finned_blade_ring.hpp"
#include "brepscope/fixtures/builders/prisms.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/kernel/topology/validator.hpp"
#include "symmetry/cyclic_faces.hpp"
#include "symmetry/pattern.hpp"

using namespace brepscope;
using namespace brepscope::analysis;
using namespace brepscope::topology;
using fixtures::hole_circle;
using fixtures::make_finned_blade_ring;
using fixtures::make_flange;
using fixtures::make_star_prism;
constexpr double kPi = std::numbers::pi;

namespace {

const Tolerance kTol;
const Axis kZ{Point3::Zero(), Vector3::UnitZ()};

SolidSymmetry run(const Model& m, SolidId s) {
    const std::vector<PlacedSolid> solids{{s, Transform::Identity()}};
    SymmetryOptions o;
    o.axis = kZ;
    return analyze_symmetry(m, solids, o, kTol).solids.at(0);
}

std::vector<std::size_t> group_sizes(const SolidSymmetry& s) {
    std::vector<std::size_t> out;
    for (const CyclicGroup& g : s.groups)
        out.push_back(g.n);
    std::sort(out.begin(), out.end());
    return out;
}

// Rewrites `face` on its plane reversed (normal flipped, u and v swapped) with the opposite
// sense: the same face, written the other way, with p-curves recomputed on the new plane.
void rewrite_reversed(Model& m, FaceId face) {
    const Plane& p = std::get<Plane>(m.face_surface(face));
    const Plane reversed(Frame(p.frame().origin(), -p.frame().z(), p.frame().y()));
    const SurfaceId sid = m.add_surface(reversed);
    for (const LoopId l : topology::face_loops(m, face)) {
        for (const HalfEdgeId h : topology::loop_half_edges(m, l)) {
            const topology::Edge& e = m.edge(m.half_edge(h).edge);
            const auto pc = pcurve_on_surface(reversed, m.curve(e.curve), e.range, kTol);
            REQUIRE(pc);
            m.set_pcurve(h, m.add_pcurve(*pc));
        }
    }
    m.set_face_surface(face, sid, !m.face(face).same_sense);
}

// The flank faces of a star (planes not normal to z), by id.
std::vector<FaceId> flanks(const Model& m, SolidId s) {
    std::vector<FaceId> out;
    for (const auto sh : topology::solid_shells(m, s)) {
        for (const FaceId f : topology::shell_faces(m, sh)) {
            const auto* p = std::get_if<Plane>(&m.face_surface(f));
            if (p && !kTol.parallel(p->normal(), Vector3::UnitZ()))
                out.push_back(f);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST_CASE("a face written on the reversed plane with the opposite sense is still its copy",
          "[symmetry][orientation]") {
    Model m;
    const SolidId s = make_star_prism(m, Frame(), 6);
    const std::vector<FaceId> fl = flanks(m, s);
    REQUIRE(fl.size() == 12);
    const FaceId first = fl[0];
    // A flank two teeth on: the same flank rotated by 120 degrees.
    CyclicMatcher before(m, kZ, kTol);
    FaceId copy;
    for (const FaceId f : fl) {
        const auto a = before.rotations(first, f);
        if (a.size() == 1 && kTol.same_angle(a[0], 2 * kPi / 3))
            copy = f;
    }
    REQUIRE(copy.valid());

    rewrite_reversed(m, copy);
    CHECK(topology::check(m, kTol).empty());  // still a valid solid
    CyclicMatcher after(m, kZ, kTol);
    const auto angles = after.rotations(first, copy);
    REQUIRE(angles.size() == 1);
    CHECK(kTol.same_angle(angles[0], 2 * kPi / 3));
    CHECK(after.rotates_onto(first, copy, 2 * kPi / 3));
    const SolidSymmetry sym = run(m, s);
    CHECK(group_sizes(sym) == std::vector<std::size_t>{6, 6, 6, 6});  // flanks twice, two ends
    for (const FaceSymmetry& f : sym.faces)
        CHECK(f.face_class != FaceClass::non_axisymmetric);

    // Only the sense flipped: read by its flag, the face now points into the material, and
    // is no copy.
    m.set_face_sense(copy, !m.face(copy).same_sense);
    const measures::FaceSides as_written;
    CyclicMatcher flipped(m, kZ, kTol, as_written);
    CHECK(flipped.rotations(first, copy).empty());
    CHECK_FALSE(flipped.rotates_onto(first, copy, 2 * kPi / 3));
    // The same test through the signature key alone would have let it through: the key no
    // longer holds the sense, the normals decide.
    CHECK(flipped.same_signature(first, copy));
    // But its loops, shared with its neighbours, still run counter-clockwise about the
    // outward normal: read by them (as an exporter's flag written against the loops is read),
    // it is still the copy, and the groups are whole.
    CyclicMatcher by_loops(m, kZ, kTol);
    const auto again = by_loops.rotations(first, copy);
    REQUIRE(again.size() == 1);
    CHECK(kTol.same_angle(again[0], 2 * kPi / 3));
    CHECK(group_sizes(run(m, s)) == std::vector<std::size_t>{6, 6, 6, 6});
}

TEST_CASE("an intersection edge written with another knot vector matches by its surface pair",
          "[symmetry][intersection]") {
    const int n = 17;
    {
        Model m;
        const SolidId s = make_finned_blade_ring(m, n, {});
        const SolidSymmetry sym = run(m, s);
        CHECK(group_sizes(sym) == std::vector<std::size_t>{17, 17});
        REQUIRE(sym.patterns.size() == 1);
        CHECK(sym.patterns[0].instances.size() == 17);
        CHECK(sym.patterns[0].shared_edges == 1);
    }
    {
        // Copy 5's blade-fin edge has an inserted knot: by definition its curve differs
        // from the others', but it is the same intersection of the same two surfaces.
        Model m;
        const SolidId s = make_finned_blade_ring(m, n, {.rewritten_copy = 5});
        const SolidSymmetry sym = run(m, s);
        CHECK(group_sizes(sym) == std::vector<std::size_t>{17, 17});
        for (const CyclicGroup& g : sym.groups)
            CHECK(g.full_circle);
        REQUIRE(sym.patterns.size() == 1);
        CHECK(sym.patterns[0].instances.size() == 17);
    }
    {
        // The same rewritten edge, but the fin beside it is not a rotated copy (a pole off
        // the edge moved by 100 tolerances): the surface pair does not map, so neither face
        // of copy 5 is a copy.
        Model m;
        const SolidId s = make_finned_blade_ring(m, n, {.rewritten_copy = 5, .perturbed_fin = 5});
        const SolidSymmetry sym = run(m, s);
        CHECK(group_sizes(sym) == std::vector<std::size_t>{16, 16});
        std::size_t loose = 0;
        for (const FaceSymmetry& f : sym.faces)
            loose += f.face_class == FaceClass::non_axisymmetric;
        CHECK(loose == 2);
    }
    {
        // The fin alone perturbed, the edge written like the others: the blade still
        // matches by its curves, only the fin is left out.
        Model m;
        const SolidId s = make_finned_blade_ring(m, n, {.perturbed_fin = 5});
        CHECK(group_sizes(run(m, s)) == std::vector<std::size_t>{16, 17});
    }
}

namespace {

// Members of a group at the given angles (degrees), faces numbered in that order.
std::vector<std::pair<double, FaceId>> at_degrees(const std::vector<double>& angles) {
    std::vector<std::pair<double, FaceId>> out;
    for (std::size_t i = 0; i < angles.size(); ++i)
        out.emplace_back(angles[i] * kPi / 180.0, FaceId(static_cast<std::uint32_t>(i)));
    return out;
}

std::vector<double> in_degrees(const std::vector<double>& radians) {
    std::vector<double> out;
    for (const double r : radians)
        out.push_back(r * 180.0 / kPi);
    return out;
}

}  // namespace

TEST_CASE("groups are fitted to the circle of positions their angles fall on",
          "[symmetry][group]") {
    // Angles known to 1e-4 rad, as a hole 1e-3 off at radius 10 would give them.
    const Tolerance at = kTol.with_angular(1e-4);
    const double jitter = 0.003;  // degrees, 5e-5 rad: inside the tolerance
    {
        // 10 of 12 holes, the ones at 150 and 330 degrees left out (as on NIST CTC 05).
        const CyclicGroup g = make_group(
            at_degrees({0, 30 + jitter, 60, 90 - jitter, 120, 180, 210 + jitter, 240, 270, 300}),
            at);
        CHECK(g.n == 10);
        CHECK(g.order == 12);
        CHECK(g.step * 180.0 / kPi == Approx(30.0).margin(1e-12));  // the circle's, not a gap
        CHECK_FALSE(g.full_circle);
        CHECK_FALSE(g.regular);  // two gaps: no single arc
        REQUIRE(g.missing.size() == 2);
        CHECK(in_degrees(g.missing)[0] == Approx(150.0));
        CHECK(in_degrees(g.missing)[1] == Approx(330.0));
        CHECK(g.faces.front() == FaceId(0u));
    }
    {
        // 11 of 12: a regular arc starting after the gap, the missing one at its far end.
        const CyclicGroup g =
            make_group(at_degrees({0, 30, 60, 90, 120, 150, 210, 240, 270, 300, 330}), at);
        CHECK(g.order == 12);
        CHECK(g.regular);
        CHECK_FALSE(g.full_circle);
        CHECK(g.faces.front() == FaceId(6u));  // the face at 210 degrees
        REQUIRE(g.missing.size() == 1);
        CHECK(in_degrees(g.missing)[0] == Approx(330.0));
    }
    {
        // Two faces 120.003 degrees apart: two of three positions, step exactly 120.
        const CyclicGroup g = make_group(at_degrees({0, 120 + jitter}), at);
        CHECK(g.order == 3);
        CHECK(g.regular);
        CHECK(g.step * 180.0 / kPi == Approx(120.0).margin(1e-12));
        REQUIRE(g.missing.size() == 1);
        CHECK(in_degrees(g.missing)[0] == Approx(240.0));
    }
    {
        // Steps of 50 degrees fit no circle: a regular arc of its own step, no order.
        const CyclicGroup g = make_group(at_degrees({0, 50, 100}), at);
        CHECK(g.order == 0);
        CHECK(g.regular);
        CHECK(g.step * 180.0 / kPi == Approx(50.0));
        CHECK(g.missing.empty());
    }
    {
        // Beyond the tolerance the jitter breaks the circle: 30.06 is not 30.
        const CyclicGroup g = make_group(at_degrees({0, 30.06, 60, 90, 120, 180}), at);
        CHECK(g.order == 0);
        CHECK_FALSE(g.regular);
    }
    {
        // The first face itself off by +j, others by 0 or -j: offsets from it reach 2j,
        // beyond the tolerance, but one turned circle holds every face within j of it.
        const double j = 0.004;  // degrees, 7e-5 rad
        const CyclicGroup arc =
            make_group(at_degrees({0, 30 - 2 * j, 60 - j, 90 - 2 * j, 120 - j, 180 - j, 210 - 2 * j,
                                   240 - j, 270, 300 - j}),
                       at);
        CHECK(arc.order == 12);
        CHECK(arc.missing.size() == 2);
        const CyclicGroup full = make_group(at_degrees({0, 90 - 2 * j, 180 - j, 270 - 2 * j}), at);
        CHECK(full.full_circle);
        CHECK(full.order == 4);
        CHECK(full.step * 180.0 / kPi == Approx(90.0).margin(1e-12));
        // Twice as far off, no circle holds them.
        CHECK(make_group(at_degrees({0, 90 - 4 * j, 180 - 2 * j, 270 - 4 * j}), at).order == 0);
    }
    {
        const CyclicGroup g = make_group(at_degrees({0, 90, 180, 270}), at);
        CHECK(g.full_circle);
        CHECK(g.order == 4);
        CHECK(g.missing.empty());
    }
}

TEST_CASE("a bolt circle with two holes left out is 10 of 12 positions, a broken pattern",
          "[symmetry][group]") {
    Model m;
    auto holes = hole_circle(12, 6.0, 0.5);
    holes.erase(holes.begin() + 11);
    holes.erase(holes.begin() + 5);
    const SolidId s = make_flange(m, Frame(), holes);
    const SolidSymmetry sym = run(m, s);
    REQUIRE(sym.groups.size() == 1);
    const CyclicGroup& g = sym.groups[0];
    CHECK(g.n == 10);
    CHECK(g.order == 12);
    CHECK(g.step * 180.0 / kPi == Approx(30.0));
    CHECK_FALSE(g.regular);
    CHECK(g.missing.size() == 2);
    CHECK(sym.patterns.empty());  // no single sector repeats over the gaps
    REQUIRE(sym.interactions.size() == 1);
    CHECK(sym.interactions[0].kind == Interaction::Kind::broken_pattern);
}

TEST_CASE("the optimisation loop swaps a face for one sharing more edges with the sector",
          "[symmetry][pattern]") {
    // Hand-made groups of n = 2 over the ring of a star's flanks, so that the front from the
    // seed f1 takes the neighbour n1 first while n2 (same group) also meets f3, the seed's
    // pick in the third group: only the swap n1 -> n2 makes the instance connected.
    Model m;
    const SolidId s = make_star_prism(m, Frame(), 6);
    const std::vector<FaceId> fl = flanks(m, s);
    auto flank_neighbours = [&](FaceId f) {
        std::vector<FaceId> out;
        for (const FaceId g : topology::adjacent_faces(m, f))
            if (std::binary_search(fl.begin(), fl.end(), g))
                out.push_back(g);
        return out;
    };
    // The ring of 12 flanks, in order.
    std::vector<FaceId> ring{fl[0]};
    while (ring.size() < fl.size()) {
        for (const FaceId g : flank_neighbours(ring.back())) {
            if (std::find(ring.begin(), ring.end(), g) == ring.end()) {
                ring.push_back(g);
                break;
            }
        }
    }
    REQUIRE(ring.size() == 12);
    auto at_ring = [&](std::size_t i) { return ring[i % ring.size()]; };
    // A seed f1 whose second flank neighbour n2 has a larger id (so f1 wins the tie on
    // cardinality); n1 is the one the front reaches first.
    std::size_t i1 = 0;
    FaceId n1, n2;
    for (; i1 < ring.size(); ++i1) {
        const auto nb = flank_neighbours(at_ring(i1));
        REQUIRE(nb.size() == 2);
        if (at_ring(i1) < nb[1]) {
            n1 = nb[0];
            n2 = nb[1];
            break;
        }
    }
    REQUIRE(i1 < ring.size());
    const bool n2_after = n2 == at_ring(i1 + 1);
    const FaceId f1 = at_ring(i1);
    const FaceId f3 = n2_after ? at_ring(i1 + 2) : at_ring(i1 + ring.size() - 2);
    const FaceId x = at_ring(i1 + 6), y = n2_after ? at_ring(i1 + 8) : at_ring(i1 + 4);
    auto pair_group = [](FaceId a, FaceId b) {
        CyclicGroup g;
        g.faces = {a, b};
        g.angles = {0.0, kPi};
        g.n = g.order = 2;
        g.step = kPi;
        g.full_circle = g.regular = true;
        g.angle_tolerance = kTol.angular();
        return g;
    };
    const std::vector<CyclicGroup> groups{pair_group(f1, x), pair_group(n1, n2), pair_group(f3, y)};
    const std::vector<Pattern> p = find_patterns(m, groups, AxisFrame::about(kZ), kTol);
    REQUIRE(p.size() == 1);
    REQUIRE(p[0].groups == std::vector<std::size_t>{0, 1, 2});
    REQUIRE(p[0].instances.size() == 2);
    CHECK(p[0].instances[0] == std::vector<FaceId>{f1, n2, f3});
    CHECK(p[0].shared_edges == 2);
}
