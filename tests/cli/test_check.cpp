// `brepscope check`: every finding about a file, from the reader and importer, the
// validator and the measures, each with its line, #id, kind and a hint, a summary, and the
// exit code the worst finding decides.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "brepscope/fixtures/builders/folded_plate.hpp"
#include "brepscope/step/export.hpp"
#include "check.hpp"
#include "import_report.hpp"
#include "info.hpp"
#include "support/fixture_text.hpp"

using namespace brepscope;
namespace fs = std::filesystem;

namespace {

struct Run {
    int rc = 0;
    std::string out, err;
};

Run check(const std::vector<std::string>& words) {
    const std::vector<std::string_view> args(words.begin(), words.end());
    std::ostringstream o, e;
    Run r;
    r.rc = cli::run_check(args, o, e);
    r.out = o.str();
    r.err = e.str();
    return r;
}

fs::path fixture(const char* name) {
    return fs::path(BREPSCOPE_TEST_SOURCE_DIR) / "fixtures" / "step" / name;
}

// The cube fixture with `from` replaced by `to`, as a scratch file.
std::string mutated_cube(const std::string& from, const std::string& to, const char* name) {
    const std::string text =
        test_support::replaced(test_support::fixture_text("cube.step"), from, to);
    const fs::path dir = fs::temp_directory_path() / "brepscope_cli_check";
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return (dir / name).string();
}

}  // namespace

TEST_CASE("check: a clean fixture has no findings and exits 0", "[cli][check]") {
    const Run r = check({fixture("cube.step").string()});
    CHECK(r.rc == 0);
    CHECK(r.out.find("0 findings, 0 errors, 0 warnings; 1 placed solids; exit 0") !=
          std::string::npos);
}

TEST_CASE(
    "check: a point at 1e300 is named at import, its loops by the validator, its faces "
    "by the measures",
    "[cli][check]") {
    const std::string p = mutated_cube("#6=CARTESIAN_POINT('',(0.,0.,0.));",
                                       "#6=CARTESIAN_POINT('',(1.E300,0.,0.));", "far.step");
    const Run text = check({p});
    CHECK(text.rc == cli::kExitReadWithErrors);
    // file:line: severity: #id: kind: message, then a hint.
    CHECK(text.out.find("far.step:13: error: #6: invalid_geometry: coordinate 1e+300") !=
          std::string::npos);
    CHECK(text.out.find("far.step:280: error: #273: loop_vertex_gap: loop 0: ") !=
          std::string::npos);
    CHECK(text.out.find("    hint: the loop's edges do not join end to start") !=
          std::string::npos);
    // The edge that failed with the point leaves two loops open; each closes along the
    // other face's plane, where the edge ran.
    CHECK(text.out.find("far.step:282: warning: #275: face_loop_closed: face 0: an edge of a "
                        "loop is missing across a gap of 10; closed along the surfaces' "
                        "intersection with face 4 #303") != std::string::npos);

    const Run json = check({p, "--json"});
    CHECK(json.rc == cli::kExitReadWithErrors);
    CHECK(json.out.find("{\"source\": \"validator\", \"kind\": \"loop_vertex_gap\", \"severity\": "
                        "\"error\", \"line\": 280, \"column\": null, \"step_id\": 273, "
                        "\"entity\": \"loop 0\"") != std::string::npos);
    CHECK(json.out.find("\"by_source\": {\"import\": 4, \"measures\": 2, \"validator\": 2}") !=
          std::string::npos);
    CHECK(json.out.find("\"exit_code\": 4") != std::string::npos);
    // The line through the point fails because of it: a follow-on, without a hint of its own.
    CHECK(json.out.find("\"step_id\": 9, \"entity\": null, \"related_step_ids\": [], "
                        "\"deviation\": null, \"message\": \"uses failed point #6 (follow-on "
                        "of #6)\", \"root_cause\": 6, \"hint\": null}") != std::string::npos);
}

TEST_CASE("the other commands tell an import error's follow-ons under it, by #id", "[cli][check]") {
    const std::string p = mutated_cube("#6=CARTESIAN_POINT('',(0.,0.,0.));",
                                       "#6=CARTESIAN_POINT('',(1.E300,0.,0.));", "far2.step");
    std::ostringstream o, e;
    const std::vector<std::string_view> args = {p};
    CHECK(cli::run_info(args, o, e) == cli::kExitReadWithErrors);
    const std::string out = o.str();
    CHECK(out.find("error: #6: invalid_geometry: coordinate 1e+300") != std::string::npos);
    CHECK(out.find("    and 3 follow-on errors (failed because of it): #9 #113 #114\n") !=
          std::string::npos);
    CHECK(out.find("uses failed point #6") == std::string::npos);
}

TEST_CASE("check: a face listed twice in a shell is caught by the validator, with the shell",
          "[cli][check]") {
    const std::string p =
        mutated_cube("#311=CLOSED_SHELL('',(#275,#282,#289,#296,#303,#310));",
                     "#311=CLOSED_SHELL('',(#275,#282,#289,#296,#303,#310,#310));", "twice.step");
    const Run json = check({p, "--json"});
    CHECK(json.rc == cli::kExitReadWithErrors);
    CHECK(json.out.find("\"kind\": \"shell_not_closed\"") != std::string::npos);
    CHECK(json.out.find("\"related_step_ids\": [311]") != std::string::npos);
    CHECK(json.out.find("\"by_kind\": {\"shell_not_closed\": 4, \"structure\": 1}") !=
          std::string::npos);
}

TEST_CASE("check: bad arguments exit 2, a file without a B-Rep exits 1", "[cli][check]") {
    CHECK(check({}).rc == cli::kExitUsage);
    CHECK(check({"--frobnicate", fixture("cube.step").string()}).rc == cli::kExitUsage);
    const fs::path missing = fs::temp_directory_path() / "brepscope_cli_check_missing.step";
    const Run r = check({missing.string()});
    CHECK(r.rc == cli::kExitUnreadable);
    CHECK(r.out.find("io_error") != std::string::npos);
}

TEST_CASE("check: a solid whose faces do not close is a measures warning with the uncertainty",
          "[cli][check]") {
    // The cube's top plane tilted 1e-5 rad: the validator sees the edges off it; the measures
    // see what that does to the volume.
    const std::string p = mutated_cube("#60=DIRECTION('',(0.,0.,1.));",
                                       "#60=DIRECTION('',(1.E-05,0.,1.));", "cube_tilted_top.step");
    const Run r = check({p});
    CHECK(r.out.find("warning: #312: faces_do_not_close: solid 0: the sum of n dA over its faces "
                     "is 0.000999") != std::string::npos);
    CHECK(r.out.find("is known only to +-0.00577") != std::string::npos);
    CHECK(r.rc == cli::kExitReadWithErrors);  // the validator's errors, not the warning
    const Run j = check({p, "--json"});
    CHECK(j.out.find("\"kind\": \"faces_do_not_close\"") != std::string::npos);
    // The clean cube has no such finding.
    CHECK(check({fixture("cube.step").string()}).out.find("faces_do_not_close") ==
          std::string::npos);
}

TEST_CASE(
    "info and check: a face whose loops the file writes across themselves is measured "
    "with its doubt, and said so",
    "[cli][check]") {
    // A 6 x 4 x 1 plate whose top and bottom loops fold their corners back by 0.05 (a KiCad
    // SO package's top face): each cap's ears leave 4 x 0.05^2 / 2 of area either side, far
    // beyond the tolerance band; the caps are measured, the area and volume with that doubt.
    using namespace brepscope::topology;
    const double w = 3, h = 2, e = 0.05;
    Model m;
    fixtures::make_folded_plate(m, Frame(), w, h, e, 1.0);
    const fs::path dir = fs::temp_directory_path() / "brepscope_cli_check";
    fs::create_directories(dir);
    const fs::path p = dir / "folded_plate.step";
    step::write(m, p);
    const std::string path = p.string();
    std::ostringstream o, err;
    const std::vector<std::string_view> text_args = {path};
    CHECK(cli::run_info(text_args, o, err) == 0);
    INFO(o.str());
    CHECK(o.str().find("        area known only to +-") != std::string::npos);
    CHECK(o.str().find(": its loops as the file writes them cross") != std::string::npos);
    std::ostringstream oj, errj;
    const std::vector<std::string_view> json_args = {path, "--json"};
    CHECK(cli::run_info(json_args, oj, errj) == 0);
    const std::string j = oj.str();
    const std::size_t at = j.find("\"area_uncertainty\": ");
    REQUIRE(at != std::string::npos);
    const double u = std::stod(j.substr(at + 20));
    CHECK(u >= 2 * 2 * e * e);  // both caps' ears, at least once each
    CHECK(u < 2 * 10 * e * e);
    CHECK(j.find("\"face_remarks\": [{\"face\": ") != std::string::npos);
    // The validator calls the crossing an error; the measures' finding is a warning (the
    // values stand), not an incomplete answer.
    const Run c = check({path});
    CHECK(c.rc == cli::kExitReadWithErrors);
    CHECK(c.out.find(": error: #529: loop_self_intersection: loop 0") != std::string::npos);
    CHECK(c.out.find(": warning: #531: face_area_uncertain: face 0: its loops as the file "
                     "writes them cross") != std::string::npos);
    CHECK(c.out.find("2 errors, 2 warnings (measures 2, validator 2)") != std::string::npos);
}
