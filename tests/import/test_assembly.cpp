// Assembly structure: placements counted before they are expanded, shared sub-assemblies
// kept once in the structure, a limit past which each B-Rep is listed once, cycles and
// self-use named by #id, branches past the depth limit skipped rather than placed at the
// origin.

#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "brepscope/step/import.hpp"
#include "step_text.hpp"

using namespace brepscope;
using namespace brepscope::step;
using namespace brepscope::step::test_text;

namespace {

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

TEST_CASE("assembly: 2^30 placements are counted, not expanded, and each B-Rep listed once") {
    for (const auto& [levels, count] : {std::pair<int, std::uint64_t>{17, 131072},
                                        std::pair<int, std::uint64_t>{30, 1073741824}}) {
        const ImportResult r = import_part21(file(nested(levels, 2)), "asm.stp");
        INFO(levels << " levels\n" << diagnostics_text(r));
        // Nothing is lost, so it is no error: the listing is by definition, and says so.
        CHECK(r.error_count() == 0);
        const ImportDiagnostic* d =
            find_structure(r, "places " + std::to_string(count) + " B-Reps");
        REQUIRE(d != nullptr);
        CHECK(d->severity == Severity::warning);
        CHECK(d->step_id == 1000);  // the root representation
        CHECK(d->message.find("more than the 100000 listed") != std::string::npos);
        CHECK_FALSE(r.every_placement);
        // The part at its first placement (every level's first use is at the origin),
        // standing for all of them.
        REQUIRE(r.solids.size() == 1);
        CHECK(r.solids[0].placement.translation().norm() == Approx(0.0).margin(1e-12));
        CHECK(r.solids[0].placements == count);
        CHECK(r.placements_total() == count);
        // The structure as written: one node per level and the part, each level's node used
        // twice by the one above, so placed 2^k times.
        REQUIRE(r.assembly.nodes.size() == static_cast<std::size_t>(levels) + 1);
        CHECK(r.assembly.placements == count);
        CHECK(r.assembly.placements_of(1) == count);
        CHECK(r.assembly.shares_nodes());
        REQUIRE(r.assembly.roots.size() == 1);
        const AssemblyNode& root = r.assembly.nodes[r.assembly.roots[0]];
        CHECK(root.step_id == 1000);
        CHECK(root.instances == 1);
        CHECK(root.placements == count);
        REQUIRE(root.uses.size() == 2);
        CHECK(root.uses[0].node == root.uses[1].node);  // one sub-assembly, used twice
        CHECK(root.uses[0].via == 1002);
        CHECK(root.uses[1].via == 1003);
        CHECK(root.uses[1].placement.translation().x() == Approx(10.0));
        CHECK(r.assembly.nodes[root.uses[0].node].instances == 2);
        CHECK_FALSE(any_in_place(r));
    }
}

TEST_CASE("assembly: the structure is kept beside the listing, and can replace it") {
    const std::string data = file(nested(10, 2));
    const ImportResult every = import_part21(data, "asm10.stp");
    ImportOptions first_only;
    first_only.placements = PlacementListing::first;
    const ImportResult first = import_part21(data, "asm10.stp", first_only);
    INFO(diagnostics_text(first));
    CHECK(first.diagnostics.empty());  // asked for: no warning
    CHECK(every.every_placement);
    CHECK_FALSE(first.every_placement);
    REQUIRE(every.solids.size() == 1024);
    REQUIRE(first.solids.size() == 1);
    CHECK(first.solids[0].placements == 1024);
    CHECK(every.solids[0].placements == 1);
    CHECK(every.placements_total() == 1024);
    CHECK(first.placements_total() == 1024);
    // One kernel instance per listed entry: the first listing holds one, not 1024.
    CHECK(every.model.instance_capacity() == 1024);
    CHECK(first.model.instance_capacity() == 1);
    // The same structure either way: 11 nodes (the part's representation last in file
    // order is #2, first), 2^k instances of level k.
    for (const ImportResult* r : {&every, &first}) {
        REQUIRE(r->assembly.nodes.size() == 11);
        CHECK(r->assembly.nodes[0].step_id == 2);
        CHECK(r->assembly.nodes[0].breps == std::vector<EntityId>{1});
        CHECK(r->assembly.nodes[0].instances == 1024);
        CHECK(r->assembly.nodes[0].placements == 1);
        for (int k = 0; k < 10; ++k) {
            const AssemblyNode& level = r->assembly.nodes[1 + k];
            CHECK(level.step_id == static_cast<EntityId>(1000 + 10 * k));
            CHECK(level.name.empty());
            CHECK(level.instances == (std::uint64_t{1} << k));
            CHECK(level.placements == (std::uint64_t{1} << (10 - k)));
        }
        CHECK(r->assembly.placements == 1024);
    }
}

TEST_CASE("assembly: a part used by two sub-assemblies is one node, placed by both") {
    // #3 places the part twice, #4 once; the root #5 places #3 and #4.
    const std::string data =
        part_and_placements() +
        "#3=SHAPE_REPRESENTATION('a',(#500,#30,#31),#900);\n"
        "#30=MAPPED_ITEM('',#39,#500);\n#31=MAPPED_ITEM('',#39,#503);\n"
        "#39=REPRESENTATION_MAP(#500,#2);\n"
        "#4=SHAPE_REPRESENTATION('b',(#500,#40),#900);\n#40=MAPPED_ITEM('',#39,#503);\n"
        "#5=SHAPE_REPRESENTATION('top',(#500,#50,#51),#900);\n"
        "#50=MAPPED_ITEM('',#58,#500);\n#58=REPRESENTATION_MAP(#500,#3);\n"
        "#51=MAPPED_ITEM('',#59,#503);\n#59=REPRESENTATION_MAP(#500,#4);\n";
    const ImportResult r = import_part21(file(data), "shared.stp");
    INFO(diagnostics_text(r));
    CHECK(r.error_count() == 0);
    REQUIRE(r.solids.size() == 3);
    REQUIRE(r.assembly.nodes.size() == 4);  // #2, #3, #4, #5
    CHECK(r.assembly.nodes[0].step_id == 2);
    CHECK(r.assembly.nodes[0].instances == 3);
    CHECK(r.assembly.placements_of(1) == 3);
    REQUIRE(r.assembly.roots == std::vector<std::uint32_t>{3});
    CHECK(r.assembly.nodes[1].uses.size() == 2);
    CHECK(r.assembly.nodes[2].uses.size() == 1);
    // Placed at x = 0 and 10 (through #3 at the origin) and 20 (#4's 10 inside #5's 10).
    std::set<long> xs;
    for (const auto& s : r.solids)
        xs.insert(std::lround(s.placement.translation().x()));
    CHECK(xs == std::set<long>{0, 10, 20});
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
    // Nor is the closing use in the structure: #4 is used by #3, and uses nothing.
    for (const AssemblyNode& node : r.assembly.nodes)
        for (const AssemblyUse& u : node.uses)
            CHECK(u.via != 40);
    CHECK(r.assembly.placements == 1);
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
