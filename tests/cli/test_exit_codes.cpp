// Every command that reads files says when a file was read with errors: its import
// diagnostics in the output (text and JSON) and the exit code kExitReadWithErrors.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "analyze.hpp"
#include "cli/cli_run.hpp"
#include "complexity.hpp"
#include "import_report.hpp"
#include "info.hpp"
#include "support/fixture_text.hpp"
#include "symmetry.hpp"
#include "tessellate.hpp"

using namespace brepscope;
namespace fs = std::filesystem;

namespace {

using cli_test::Command;
using cli_test::Run;

Run run(Command command, const std::vector<std::string>& words) {
    return cli_test::run_command(command, words);
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "brepscope_cli_exit_codes";
    fs::create_directories(dir);
    return dir / name;
}

// The cube fixture with `from` replaced by `to`, written to the scratch file `name`.
fs::path mutated_cube(const std::string& from, const std::string& to, const std::string& name) {
    const std::string text =
        test_support::replaced(test_support::fixture_text("cube.step"), from, to);
    const fs::path p = scratch(name);
    std::ofstream(p) << text;
    return p;
}

// The shell's first face reference points at an entity that does not exist (#999999): the
// file reads, the solid keeps five faces.
fs::path cube_missing_a_face() {
    return mutated_cube("#311=CLOSED_SHELL('',(#275,", "#311=CLOSED_SHELL('',(#999999,",
                        "cube_missing_a_face.step");
}

fs::path cube() {
    return fs::path(BREPSCOPE_TEST_SOURCE_DIR) / "fixtures" / "step" / "cube.step";
}

struct Case {
    const char* name;
    Command command;
    std::vector<std::string> extra;
};

std::vector<Case> commands() {
    return {
        {"info", cli::run_info, {}},
        {"complexity", cli::run_complexity, {"--element-size", "1"}},
        {"symmetry", cli::run_symmetry, {}},
        {"analyze", cli::run_analyze, {}},
    };
}

}  // namespace

TEST_CASE("exit codes rank as documented", "[cli][exit-codes]") {
    CHECK(cli::worse_exit_code(0, cli::kExitIncomplete) == cli::kExitIncomplete);
    CHECK(cli::worse_exit_code(cli::kExitIncomplete, cli::kExitReadWithErrors) ==
          cli::kExitReadWithErrors);
    CHECK(cli::worse_exit_code(cli::kExitReadWithErrors, cli::kExitUnreadable) ==
          cli::kExitUnreadable);
    CHECK(cli::worse_exit_code(cli::kExitUsage, cli::kExitUnreadable) == cli::kExitUsage);
    CHECK(cli::worse_exit_code(0, 0) == 0);
}

TEST_CASE("a file read with errors: every command prints its diagnostics and exits 4",
          "[cli][exit-codes]") {
    const std::string broken = cube_missing_a_face().string();
    for (const Case& c : commands()) {
        INFO(c.name);
        std::vector<std::string> words = {broken};
        words.insert(words.end(), c.extra.begin(), c.extra.end());
        const Run text = run(c.command, words);
        CHECK(text.rc == cli::kExitReadWithErrors);
        // file:line:column, severity, the shell's #id and the missing reference.
        CHECK(text.out.find("cube_missing_a_face.step:318:1: error: #311: dangling_reference") !=
              std::string::npos);
        CHECK(text.out.find("#999999") != std::string::npos);
        words.push_back("--json");
        const Run json = run(c.command, words);
        CHECK(json.rc == cli::kExitReadWithErrors);
        CHECK(json.out.find("\"kind\": \"dangling_reference\", \"severity\": \"error\", "
                            "\"line\": 318, \"column\": 1, \"step_id\": 311") != std::string::npos);
        CHECK(json.out.find("\"errors\": 2") != std::string::npos);
    }
    const Run tess = run(cli::run_tessellate, {broken, "-o", scratch("broken.obj").string()});
    CHECK(tess.rc == cli::kExitReadWithErrors);
    CHECK(tess.err.find("#311: dangling_reference") != std::string::npos);
}

TEST_CASE("a clean file: no diagnostics, exit 0", "[cli][exit-codes]") {
    for (const Case& c : commands()) {
        INFO(c.name);
        std::vector<std::string> words = {cube().string(), "--json"};
        words.insert(words.end(), c.extra.begin(), c.extra.end());
        const Run json = run(c.command, words);
        CHECK(json.rc == 0);
        CHECK(json.out.find("\"diagnostics\": [], \"suppressed_diagnostics\": 0, \"errors\": 0") !=
              std::string::npos);
    }
    const Run tess =
        run(cli::run_tessellate, {cube().string(), "-o", scratch("cube.obj").string()});
    CHECK(tess.rc == 0);
    CHECK(tess.err.empty());
}

TEST_CASE("a shell that encloses no region has no volume, and says why", "[cli][exit-codes]") {
    const std::string broken = cube_missing_a_face().string();
    const Run json = run(cli::run_info, {broken, "--json"});
    CHECK(json.rc == cli::kExitReadWithErrors);
    // Five faces of a cube: their area is sound, a volume is not.
    CHECK(json.out.find("\"area\": 500") != std::string::npos);
    CHECK(json.out.find("\"volume\": null, \"volume_unknown\": \"shell #311 does not enclose a "
                        "region: edge #") != std::string::npos);
    CHECK(json.out.find("\"measures_complete\": false") != std::string::npos);
    const Run text = run(cli::run_info, {broken});
    CHECK(text.out.find("volume unknown: shell #311") != std::string::npos);
    CHECK(text.out.find("volume 1000") == std::string::npos);
    // The complexity and the symmetry of the solid say so too.
    for (const Case& c : commands()) {
        INFO(c.name);
        if (std::string(c.name) == "info")
            continue;  // its volume_unknown, above
        std::vector<std::string> words = {broken, "--json"};
        words.insert(words.end(), c.extra.begin(), c.extra.end());
        const Run j = run(c.command, words);
        CHECK(j.out.find("\"enclosure_problem\": \"shell #311 does not enclose a region") !=
              std::string::npos);
    }
    const Run cx = run(cli::run_complexity, {broken, "--element-size", "1"});
    CHECK(cx.out.find("no volume   shell #311 does not enclose a region") != std::string::npos);
    const Run sym = run(cli::run_symmetry, {broken});
    CHECK(sym.out.find("no volume: shell #311 does not enclose a region") != std::string::npos);
    const Run whole = run(cli::run_complexity, {cube().string(), "--element-size", "1", "--json"});
    CHECK(whole.out.find("\"encloses_region\": true") != std::string::npos);
}

TEST_CASE("a face that cannot be measured: incomplete answers say so and exit 3",
          "[cli][exit-codes]") {
    // The cube's first face loses two edges of its loop: the file reads without error, the
    // face's boundary no longer closes, and no other face has both ends of the gap (a
    // diagonal of the face), so nothing says where the boundary runs: its area is unknown.
    const fs::path p = mutated_cube("#273=EDGE_LOOP('',(#269,#270,#271,#272));",
                                    "#273=EDGE_LOOP('',(#269,#270));", "cube_open_loop.step");
    const Run info = run(cli::run_info, {p.string(), "--json"});
    CHECK(info.rc == cli::kExitIncomplete);
    CHECK(info.out.find("\"area\": null") != std::string::npos);
    CHECK(info.out.find("loop does not return to its first vertex") != std::string::npos);
    // How far it stops short: the face's diagonal.
    CHECK(info.out.find("(it ends 14.1 away)") != std::string::npos);
    const Run cx = run(cli::run_complexity, {p.string(), "--element-size", "1"});
    CHECK(cx.rc == cli::kExitIncomplete);
    CHECK(cx.out.find("area not measured: loop does not return to its first vertex") !=
          std::string::npos);
    const Run sym = run(cli::run_symmetry, {p.string()});
    CHECK(sym.rc == cli::kExitIncomplete);
    CHECK(
        sym.out.find("100 % non-axisymmetric of the measured area; 1 face(s) not measured ([0])") !=
        std::string::npos);
}

TEST_CASE("a loop missing one edge closes along its neighbour's surface, and says so",
          "[cli][exit-codes]") {
    // One edge left out of the first face's loop: the face beside it, which still has that
    // edge, has both ends of the gap, and the two planes meet along it. The area is the
    // cube's, the face named with how it was closed; the shell as written uses that edge
    // once, so it encloses no region and the volume stays unknown (a topological verdict
    // the measures do not overrule).
    const fs::path p = mutated_cube("#273=EDGE_LOOP('',(#269,#270,#271,#272));",
                                    "#273=EDGE_LOOP('',(#269,#270,#271));", "cube_one_edge.step");
    const Run info = run(cli::run_info, {p.string(), "--json"});
    CHECK(info.rc == cli::kExitIncomplete);
    CHECK(info.out.find("\"volume\": null, \"volume_unknown\": \"shell #311 does not enclose a "
                        "region: edge #156 is traversed 1 time(s)") != std::string::npos);
    // The number after a JSON key's first occurrence.
    const auto number = [&](const std::string& key) {
        const std::size_t at = info.out.find("\"" + key + "\": ");
        REQUIRE(at != std::string::npos);
        return std::stod(info.out.substr(at + key.size() + 4));
    };
    CHECK(number("area") == Approx(600.0).epsilon(1e-12));
    CHECK(number("area_uncertainty") < 1e-9);
    CHECK(info.out.find("\"face_remarks\": [{\"face\": 0, \"step_id\": 275, \"remark\": \"an "
                        "edge of a loop is missing across a gap of 10; closed along the "
                        "surfaces' intersection with face") != std::string::npos);
    const Run text = run(cli::run_info, {p.string()});
    CHECK(text.out.find("area 600") != std::string::npos);
    CHECK(text.out.find("face 0 #275: an edge of a loop is missing") != std::string::npos);
}

TEST_CASE("a solid with no faces has no area fractions, volume or complexity, and says so",
          "[cli][exit-codes]") {
    const std::string empty = mutated_cube("#311=CLOSED_SHELL('',(#275,#282,#289,#296,#303,#310));",
                                           "#311=CLOSED_SHELL('',());", "cube_empty_shell.step")
                                  .string();
    for (const Case& c : commands()) {
        INFO(c.name);
        std::vector<std::string> words = {empty, "--json"};
        words.insert(words.end(), c.extra.begin(), c.extra.end());
        const Run j = run(c.command, words);
        // The import names the shell; the file was read with an error.
        CHECK(j.rc == cli::kExitReadWithErrors);
        CHECK(j.out.find("\"step_id\": 311, \"message\": \"#311 CLOSED_SHELL lists no faces") !=
              std::string::npos);
        CHECK(j.out.find("\"C\":") == std::string::npos);
    }
    const Run info = run(cli::run_info, {empty, "--json"});
    CHECK(info.out.find("\"volume\": null, \"volume_unknown\": \"shell #311 has no faces") !=
          std::string::npos);
    const Run cx = run(cli::run_complexity, {empty, "--element-size", "1"});
    CHECK(cx.out.find("no complexity: the solid has no faces") != std::string::npos);
    CHECK(cx.out.find("easy") == std::string::npos);
    const Run cxj = run(cli::run_complexity, {empty, "--element-size", "1", "--json"});
    CHECK(cxj.out.find("\"complete\": false, \"error\": \"no complexity: the solid has no "
                       "faces\"") != std::string::npos);
    const Run sym = run(cli::run_symmetry, {empty, "--json"});
    CHECK(sym.out.find("\"encloses_region\": false, \"enclosure_problem\": \"shell #311 has "
                       "no faces: it bounds nothing\"") != std::string::npos);
    CHECK(sym.out.find("\"complete\": false") != std::string::npos);
    CHECK(sym.out.find("\"area_fraction\": null, \"area_fraction_unknown\": \"the solid has no "
                       "faces\"") != std::string::npos);
}

TEST_CASE("a face whose boundary lies far off its surface is not measured, nor its symmetry",
          "[cli][exit-codes]") {
    // The torus fixture with its radii swapped: the seam circles no longer lie on the
    // surface, which now passes through itself.
    const std::string text = test_support::replaced(test_support::fixture_text("torus.step"),
                                                    "#20=TOROIDAL_SURFACE('',#19,20.,5.);",
                                                    "#20=TOROIDAL_SURFACE('',#19,5.,20.);");
    const fs::path p = scratch("torus_swapped_radii.step");
    std::ofstream(p) << text;

    const Run info = run(cli::run_info, {p.string(), "--json"});
    CHECK(info.rc == cli::kExitIncomplete);
    CHECK(info.out.find("\"area\": null") != std::string::npos);
    CHECK(info.out.find("off the face's surface (edge #") != std::string::npos);
    CHECK(info.out.find("\"kind\": \"invalid_geometry\", \"severity\": \"warning\", \"line\": 27, "
                        "\"column\": null, \"step_id\": 20, \"message\": \"torus minor radius "
                        "20 exceeds its major radius 5") != std::string::npos);
    const Run sym = run(cli::run_symmetry, {p.string()});
    CHECK(sym.rc == cli::kExitIncomplete);
    CHECK(sym.out.find("100 % axisymmetric") == std::string::npos);
    CHECK(sym.out.find("area fractions unknown") != std::string::npos);
}

TEST_CASE("faces that do not close leave the volume uncertain, and info says by how much",
          "[cli][exit-codes]") {
    // The cube's top plane tilted by 1e-5 rad: its edges lie up to 5e-5 off it (within
    // what the measures accept), the faces no longer close, and the volume depends on the
    // point it is taken about: |sum of n dA| = 100 sin(1e-5), the uncertainty that times
    // the box diagonal (10 sqrt 3) over 3.
    const Run plain = run(cli::run_info, {cube().string(), "--json"});
    CHECK(plain.out.find("\"closure\": 0, \"volume_uncertainty\": 0") != std::string::npos);
    const fs::path p = mutated_cube("#60=DIRECTION('',(0.,0.,1.));",
                                    "#60=DIRECTION('',(1.E-05,0.,1.));", "cube_tilted_top.step");
    const Run text = run(cli::run_info, {p.string()});
    CHECK(text.out.find("volume known only to +-0.00577") != std::string::npos);
    CHECK(text.out.find("the faces do not close (|sum of n dA| 0.000999") != std::string::npos);
    const Run json = run(cli::run_info, {p.string(), "--json"});
    const auto at = json.out.find("\"volume_uncertainty\": ");
    REQUIRE(at != std::string::npos);
    const double u = std::stod(json.out.substr(at + 22));
    CHECK(u == Approx(100.0 * std::sin(1e-5) * 10.0 * std::sqrt(3.0) / 3.0).epsilon(1e-3));
}
