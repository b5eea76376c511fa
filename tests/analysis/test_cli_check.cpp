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
    CHECK(text.out.find("far.step:282: warning: #275: face_not_measured: face 0: loop does not "
                        "return to its first vertex") != std::string::npos);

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
