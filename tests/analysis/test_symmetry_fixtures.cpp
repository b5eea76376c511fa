#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <set>
#include <string>

#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/fixtures/catalog.hpp"
#include "brepscope/step/import.hpp"

using namespace brepscope;
using namespace brepscope::analysis;

namespace {

std::filesystem::path source_dir() {
    const char* src = std::getenv("BREPSCOPE_SOURCE_DIR");
    return src ? std::filesystem::path(src) : std::filesystem::path(BREPSCOPE_TEST_SOURCE_DIR);
}

// Compares the analysis of one solid with what the fixture states, in file-view face ids.
void check_against(const fixtures::Fixture& f, const topology::Model& model,
                   topology::SolidId solid, const Tolerance& tol) {
    const fixtures::Expected& e = f.expected;
    const std::vector<PlacedSolid> solids{{solid, Transform::Identity()}};
    SymmetryOptions o;
    o.axis = *e.axis;
    const ModelSymmetry r = analyze_symmetry(model, solids, o, tol);
    const SolidSymmetry& s = r.solids.at(0);
    auto file_id = [&](topology::FaceId vf) {
        return r.view->face_origins.at(vf.index()).front().index();
    };
    // A class holds for every file face a maximal face stands for.
    auto add_file_ids = [&](std::vector<std::size_t>& to, topology::FaceId vf) {
        for (const topology::FaceId origin : r.view->face_origins.at(vf.index()))
            to.push_back(origin.index());
    };
    std::vector<std::size_t> axi, pseudo, non;
    for (const FaceSymmetry& fs : s.faces) {
        if (fs.face_class == FaceClass::axisymmetric)
            add_file_ids(axi, fs.face);
        else if (fs.face_class == FaceClass::pseudo_axisymmetric)
            add_file_ids(pseudo, fs.face);
        else if (fs.face_class == FaceClass::non_axisymmetric)
            add_file_ids(non, fs.face);
    }
    for (auto* v : {&axi, &pseudo, &non})
        std::sort(v->begin(), v->end());
    CHECK(axi == e.axisymmetric_faces);
    CHECK(pseudo == e.pseudo_axisymmetric_faces);
    CHECK(non == e.non_axisymmetric_faces);
    // A stated cyclic entry of m sector faces is m of our groups, one per sector face i,
    // made of faces[k·m + i] for k = 0..n-1; and ours are no more.
    std::size_t pattern_groups = 0;
    for (const CyclicGroup& g : s.groups)
        pattern_groups += g.self_symmetric ? 0 : 1;
    std::size_t stated_groups = 0;
    for (const fixtures::CyclicGroup& want : e.cyclic)
        stated_groups += want.sector_faces.size();
    CHECK(pattern_groups == stated_groups);
    for (const fixtures::CyclicGroup& want : e.cyclic) {
        const std::size_t m = want.sector_faces.size();
        const auto copies = static_cast<std::size_t>(want.repetitions());
        REQUIRE(want.faces.size() == m * copies);
        for (std::size_t i = 0; i < m; ++i) {
            std::vector<std::size_t> wanted;
            for (std::size_t k = 0; k < copies; ++k)
                wanted.push_back(want.faces[k * m + i]);
            std::sort(wanted.begin(), wanted.end());
            const auto found =
                std::find_if(s.groups.begin(), s.groups.end(), [&](const CyclicGroup& g) {
                    std::vector<std::size_t> ids;
                    for (const topology::FaceId vf : g.faces)
                        ids.push_back(file_id(vf));
                    std::sort(ids.begin(), ids.end());
                    return ids == wanted;
                });
            REQUIRE(found != s.groups.end());
            // n counts the copies present; a partial arc keeps the step of order want.n.
            CHECK(found->n == copies);
            CHECK(found->full_circle == want.full_circle());
            CHECK(found->regular);
            CHECK(found->step == Approx(2.0 * std::numbers::pi / want.n));
        }
        // A sector of several faces is one pattern of n instances.
        if (m > 1)
            CHECK(std::any_of(s.patterns.begin(), s.patterns.end(), [&](const Pattern& p) {
                return p.n == copies && p.groups.size() == m;
            }));
    }
    // Patterns are connected sectors: each instance is a set of faces sharing edges when it
    // has several, and the instances partition the groups' faces.
    for (const Pattern& p : s.patterns) {
        CHECK(p.instances.size() == p.n);
        std::set<topology::FaceId> all;
        for (const auto& inst : p.instances)
            all.insert(inst.begin(), inst.end());
        CHECK(all.size() == p.n * p.groups.size());
        if (p.groups.size() > 1)
            CHECK(p.shared_edges >= p.groups.size() - 1);
    }
    // Interactions: the kinds stated; a broken pattern names exactly the non-axisymmetric
    // faces, mixed orders the distinct orders of the stated groups.
    std::vector<std::string> kinds;
    std::set<std::size_t> breakers;
    for (const Interaction& in : s.interactions) {
        kinds.emplace_back(to_string(in.kind));
        if (in.kind == Interaction::Kind::broken_pattern) {
            for (const topology::FaceId vf : in.faces)
                breakers.insert(file_id(vf));
        } else if (in.kind == Interaction::Kind::non_axisymmetric_feature) {
            // The feature is the fixture's non-axisymmetric faces, and (each fixture's
            // feature lies within one sector) every other sector of a full pattern is whole.
            std::vector<std::size_t> feature;
            for (const topology::FaceId vf : in.faces)
                feature.push_back(file_id(vf));
            std::sort(feature.begin(), feature.end());
            CHECK(feature == e.non_axisymmetric_faces);
            CHECK(in.extent.span > 0.0);
            for (const auto& fit : in.outside)
                CHECK(fit.starts.size() == s.patterns[fit.pattern].n - 1);
        } else {
            std::set<std::size_t> orders;
            for (const fixtures::CyclicGroup& want : e.cyclic)
                orders.insert(static_cast<std::size_t>(want.n));
            CHECK(in.orders == std::vector<std::size_t>(orders.begin(), orders.end()));
        }
    }
    std::sort(kinds.begin(), kinds.end());
    kinds.erase(std::unique(kinds.begin(), kinds.end()), kinds.end());
    CHECK(kinds == e.interactions);
    CHECK(std::vector<std::size_t>(breakers.begin(), breakers.end()) == e.non_axisymmetric_faces);
    const auto& a = s.area_fraction;
    CHECK(a.axisymmetric + a.pseudo_axisymmetric + a.cyclic + a.non_axisymmetric ==
          Approx(1.0).epsilon(1e-9));
}

}  // namespace

TEST_CASE("every symmetry fixture: classes, groups and patterns as built", "[symmetry][fixtures]") {
    std::size_t checked = 0;
    for (const fixtures::Fixture& f : fixtures::catalog()) {
        if (!f.expected.axis)
            continue;
        INFO(f.name);
        const topology::Model m = f.build_as_imported();
        const topology::SolidId solid = *m.solids().begin();
        check_against(f, m, solid, Tolerance{});
        ++checked;
    }
    CHECK(checked > 0);
}

TEST_CASE("every symmetry fixture read back from its STEP file", "[symmetry][fixtures]") {
    const std::filesystem::path dir = source_dir() / "fixtures" / "step";
    for (const fixtures::Fixture& f : fixtures::catalog()) {
        if (!f.expected.axis)
            continue;
        const std::filesystem::path file = dir / (f.name + ".step");
        if (!std::filesystem::exists(file)) {
            WARN(file.string() + " not generated: skipped");
            continue;
        }
        INFO(f.name);
        const step::ImportResult r = step::import_file(file);
        REQUIRE(r.solids.size() == 1);
        check_against(f, r.model, r.solids[0].solid, r.tolerance);
    }
}
