// Assembly structure on hostile files: placements counted before they are expanded, a
// limit past which each B-Rep is placed once, cycles and self-use named by #id, branches
// past the depth limit skipped rather than placed at the origin.

#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "brepscope/step/import.hpp"
#include "step_text.hpp"

using namespace brepscope;
using namespace brepscope::step;
using namespace brepscope::step::test_text;

namespace {

// A tetrahedron part (#1 in representation #2) and two placements: #500 at the origin,
// #503 at x = 10.
std::string part_and_placements() {
    return context(kMillimetre, kRadian) + "#1=MANIFOLD_SOLID_BREP('tet',#100);\n" +
           tetra(100, 1.0, 0.0) +
           "#2=ADVANCED_BREP_SHAPE_REPRESENTATION('part',(#1,#500),#900);\n"
           "#510=CARTESIAN_POINT('',(0.,0.,0.));\n#512=CARTESIAN_POINT('',(10.,0.,0.));\n"
           "#513=DIRECTION('',(0.,0.,1.));\n#514=DIRECTION('',(1.,0.,0.));\n"
           "#500=AXIS2_PLACEMENT_3D('',#510,#513,#514);\n"
           "#503=AXIS2_PLACEMENT_3D('',#512,#513,#514);\n";
}

// `levels` representations #1000, #1010, ...: each places the next `uses` times (the
// first at the origin, the others at x = 10), the last places the part.
std::string nested(int levels, int uses) {
    std::string d = part_and_placements();
    for (int k = 0; k < levels; ++k) {
        const int base = 1000 + 10 * k;
        const int child = k + 1 < levels ? base + 10 : 2;
        const std::string map = "#" + std::to_string(base + 1);
        d += map + "=REPRESENTATION_MAP(#500,#" + std::to_string(child) + ");\n";
        std::string items = "#500";
        for (int u = 0; u < uses; ++u) {
            const std::string item = "#" + std::to_string(base + 2 + u);
            d += item + "=MAPPED_ITEM(''," + map + "," + (u == 0 ? "#500" : "#503") + ");\n";
            items += "," + item;
        }
        d += "#" + std::to_string(base) + "=SHAPE_REPRESENTATION('L" + std::to_string(k) + "',(" +
             items + "),#900);\n";
    }
    return d;
}

const ImportDiagnostic* find_structure(const ImportResult& r, std::string_view text) {
    for (const auto& d : r.diagnostics)
        if (d.kind == ImportDiagnosticKind::structure && d.message.find(text) != std::string::npos)
            return &d;
    return nullptr;
}

// The structure error saying `text`, which must be there.
const ImportDiagnostic& structure_error(const ImportResult& r, std::string_view text) {
    const ImportDiagnostic* d = find_structure(r, text);
    REQUIRE(d != nullptr);
    CHECK(d->severity == Severity::error);
    return *d;
}

bool any_in_place(const ImportResult& r) {
    return find_structure(r, "imported in place") != nullptr;
}

}  // namespace

TEST_CASE("assembly: placements under the limit are all expanded, each where it belongs") {
    const ImportResult r = import_part21(file(nested(10, 2)), "asm10.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() == 0);
    REQUIRE(r.solids.size() == 1024);
    CHECK(r.solid_definitions == 1);
    // Each level adds 0 or 10 to x: eleven distinct offsets, 0 to 100.
    std::set<long> offsets;
    for (const auto& s : r.solids)
        offsets.insert(std::lround(s.placement.translation().x()));
    CHECK(offsets.size() == 11);
    CHECK(*offsets.begin() == 0);
    CHECK(*offsets.rbegin() == 100);
}

TEST_CASE("assembly: 2^30 placements are counted, not expanded, and each B-Rep placed once") {
    for (const auto& [levels, count] : {std::pair<int, std::string>{17, "131072"},
                                        std::pair<int, std::string>{30, "1073741824"}}) {
        const ImportResult r = import_part21(file(nested(levels, 2)), "asm.stp");
        INFO(levels << " levels\n" << diagnostics_text(r));
        const ImportDiagnostic& d = structure_error(r, "would place " + count + " B-Reps");
        CHECK(d.step_id == 1000);  // the root representation
        CHECK(d.message.find("limit of 100000") != std::string::npos);
        // The part at its first placement: every level's first use is at the origin.
        REQUIRE(r.solids.size() == 1);
        CHECK(r.solids[0].placement.translation().norm() == Approx(0.0).margin(1e-12));
        CHECK_FALSE(any_in_place(r));
    }
}

TEST_CASE("assembly: a representation placed inside itself is named and ignored") {
    const std::string data = part_and_placements() +
                             "#3=SHAPE_REPRESENTATION('self',(#500,#20,#22),#900);\n"
                             "#20=MAPPED_ITEM('',#21,#503);\n#21=REPRESENTATION_MAP(#500,#3);\n"
                             "#22=MAPPED_ITEM('',#23,#500);\n#23=REPRESENTATION_MAP(#500,#2);\n";
    const ImportResult r = import_part21(file(data), "self.stp");
    INFO(diagnostics_text(r));
    const ImportDiagnostic& d = structure_error(r, "inside itself");
    CHECK(d.step_id == 20);
    CHECK(d.message.find("#3 SHAPE_REPRESENTATION") != std::string::npos);
    CHECK(r.solids.size() == 1);  // the part, once, through #22
    CHECK_FALSE(any_in_place(r));
}

TEST_CASE("assembly: a cycle A > B > A is named with every member and its closing use") {
    // #3 places the part and #4; #4 places #3 again.
    const std::string data = part_and_placements() +
                             "#3=SHAPE_REPRESENTATION('a',(#500,#30,#32),#900);\n"
                             "#30=MAPPED_ITEM('',#31,#503);\n#31=REPRESENTATION_MAP(#500,#4);\n"
                             "#32=MAPPED_ITEM('',#33,#500);\n#33=REPRESENTATION_MAP(#500,#2);\n"
                             "#4=SHAPE_REPRESENTATION('b',(#500,#40),#900);\n"
                             "#40=MAPPED_ITEM('',#41,#503);\n#41=REPRESENTATION_MAP(#500,#3);\n";
    const ImportResult r = import_part21(file(data), "cycle.stp");
    INFO(diagnostics_text(r));
    const ImportDiagnostic& d = structure_error(r, "placed inside each other");
    CHECK(d.step_id == 40);
    CHECK(d.message.find("#3 SHAPE_REPRESENTATION -> #4 SHAPE_REPRESENTATION -> #3") !=
          std::string::npos);
    // With the closing use dropped, #3 is the root: the part placed once, at the origin.
    REQUIRE(r.solids.size() == 1);
    CHECK(r.solids[0].placement.translation().norm() == Approx(0.0).margin(1e-12));
    CHECK_FALSE(any_in_place(r));
}

TEST_CASE("assembly: a branch past the depth limit is skipped, never placed at the origin") {
    const ImportResult r = import_part21(file(nested(70, 1)), "deep.stp");
    INFO(diagnostics_text(r));
    (void)structure_error(r, "levels deep; that branch is skipped");
    CHECK(r.solids.empty());
    CHECK_FALSE(any_in_place(r));
    // The B-Rep is accounted for as skipped shape, not as an unsupported type.
    CHECK(r.unsupported.empty());
    CHECK(r.skipped_entities > 0);
}
