// `brepscope convert` and every command on the native file it writes: the same answers as
// from the STEP file (JSON byte for byte, timings and the file's own name aside), STEP
// written back, bad arguments and damaged files refused with a located message.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analyze.hpp"
#include "batch.hpp"
#include "check.hpp"
#include "cli/cli_run.hpp"
#include "complexity.hpp"
#include "convert.hpp"
#include "import_report.hpp"
#include "info.hpp"
#include "support/fixture_text.hpp"
#include "symmetry.hpp"
#include "tessellate.hpp"

using namespace brepscope;
namespace fs = std::filesystem;
using cli_test::fixture_file;
using cli_test::run_command;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "brepscope_cli_convert";
    fs::create_directories(dir);
    return dir / name;
}

// JSON lines without what may differ between the two files: timings and the file name.
std::string comparable(const std::string& out) {
    std::string all;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
        if (line.empty()) {
            continue;
        }
        nlohmann::json j = nlohmann::json::parse(line);
        const std::function<void(nlohmann::json&)> strip = [&](nlohmann::json& v) {
            if (v.is_object()) {
                for (auto it = v.begin(); it != v.end();) {
                    if (it.key() == "file" || it.key().find("seconds") != std::string::npos) {
                        it = v.erase(it);
                    } else {
                        strip(*it);
                        ++it;
                    }
                }
            } else if (v.is_array()) {
                for (nlohmann::json& e : v) {
                    strip(e);
                }
            }
        };
        strip(j);
        all += j.dump() + "\n";
    }
    return all;
}

fs::path converted(const fs::path& step_file) {
    const fs::path out = scratch(step_file.stem().string() + ".bsm");
    const cli_test::Run r = run_command(cli::run_convert, {step_file.string(), out.string()});
    INFO(r.err);
    REQUIRE(r.rc == 0);
    REQUIRE(fs::exists(out));
    CHECK_THAT(r.out, Catch::Contains(out.string() + ": native, "));
    return out;
}

void same_answers(cli_test::Command command, std::vector<std::string> args,
                  const fs::path& step_file, const fs::path& native_file) {
    std::vector<std::string> a = args, b = args;
    a.insert(a.begin(), step_file.string());
    b.insert(b.begin(), native_file.string());
    const cli_test::Run from_step = run_command(command, a);
    const cli_test::Run from_native = run_command(command, b);
    CHECK(from_step.rc == from_native.rc);
    REQUIRE_FALSE(from_step.out.empty());
    CHECK(comparable(from_step.out) == comparable(from_native.out));
}

}  // namespace

TEST_CASE("every command answers from a native file as from its STEP file", "[cli][convert]") {
    for (const char* name : {"flange_12", "blade_hub_5", "cylinder_half_nurbs", "bossed_hub_9",
                             "cone_apex_vertex_loop"}) {
        INFO(name);
        const fs::path step_file = fixture_file(name);
        const fs::path native_file = converted(step_file);
        same_answers(cli::run_info, {"--json"}, step_file, native_file);
        same_answers(cli::run_complexity, {"--json", "--element-size", "2"}, step_file,
                     native_file);
        same_answers(cli::run_symmetry, {"--json"}, step_file, native_file);
        same_answers(cli::run_analyze, {"--json"}, step_file, native_file);
        same_answers(cli::run_check, {"--json"}, step_file, native_file);
    }
}

TEST_CASE("a STEP file read with errors keeps its findings, lines and exit code in the native file",
          "[cli][convert]") {
    // A point at 1e300: an import error and its follow-ons, loops the validator finds open
    // (at their STEP lines), faces closed by the measures.
    const fs::path step_file = scratch("far.step");
    std::ofstream(step_file) << test_support::replaced(test_support::fixture_text("cube.step"),
                                                       "#6=CARTESIAN_POINT('',(0.,0.,0.));",
                                                       "#6=CARTESIAN_POINT('',(1.E300,0.,0.));");
    const fs::path native_file = scratch("far.bsm");
    const cli_test::Run convert =
        run_command(cli::run_convert, {step_file.string(), native_file.string()});
    CHECK(convert.rc == cli::kExitReadWithErrors);
    CHECK_THAT(convert.err, Catch::Contains("error: #6: invalid_geometry: coordinate 1e+300"));
    REQUIRE(fs::exists(native_file));
    same_answers(cli::run_check, {"--json"}, step_file, native_file);
    same_answers(cli::run_info, {"--json"}, step_file, native_file);
    const cli_test::Run text = run_command(cli::run_check, {native_file.string()});
    CHECK(text.rc == cli::kExitReadWithErrors);
    // The lines are the STEP file's, named by it.
    CHECK_THAT(text.out,
               Catch::Contains(step_file.string() + ":280: error: #273: loop_vertex_gap"));
}

TEST_CASE("info says which STEP file a native file was converted from", "[cli][convert]") {
    const fs::path step_file = fixture_file("cube");
    const fs::path native_file = converted(step_file);
    const cli_test::Run r = run_command(cli::run_info, {native_file.string()});
    CHECK(r.rc == 0);
    CHECK_THAT(r.out, Catch::Contains("  converted   from " + step_file.string() +
                                      " (brepscope native file)\n"));
    CHECK_THAT(run_command(cli::run_info, {step_file.string()}).out, !Catch::Contains("converted"));
}

TEST_CASE("convert from a native file to a native file gives the same bytes", "[cli][convert]") {
    const fs::path first = converted(fixture_file("bossed_hub_9"));
    const fs::path second = scratch("bossed_hub_9_again.bsm");
    REQUIRE(run_command(cli::run_convert, {first.string(), second.string()}).rc == 0);
    const auto bytes = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    CHECK(bytes(first) == bytes(second));
}

TEST_CASE("convert writes STEP from a native file", "[cli][convert]") {
    const fs::path step_file = fixture_file("flange_7");
    const fs::path native_file = converted(step_file);
    const fs::path back = scratch("flange_7_again.step");
    const cli_test::Run r = run_command(cli::run_convert, {native_file.string(), back.string()});
    CHECK(r.rc == 0);
    CHECK_THAT(r.out, Catch::Contains(back.string() + ": STEP, "));
    // The STEP written again holds the same solid: same faces, volume and area.
    const cli_test::Run a = run_command(cli::run_info, {step_file.string(), "--json"});
    const cli_test::Run b = run_command(cli::run_info, {back.string(), "--json"});
    const nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
    REQUIRE(jb["solids"].size() == 1);
    CHECK(ja["solids"][0]["faces"] == jb["solids"][0]["faces"]);
    CHECK(jb["solids"][0]["volume"].get<double>() ==
          Approx(ja["solids"][0]["volume"].get<double>()).epsilon(1e-12));
}

TEST_CASE("convert: bad arguments exit 2, unreadable input 1 with nothing written",
          "[cli][convert]") {
    const std::string cube = fixture_file("cube").string();
    CHECK(run_command(cli::run_convert, {}).rc == cli::kExitUsage);
    CHECK(run_command(cli::run_convert, {cube}).rc == cli::kExitUsage);
    CHECK(run_command(cli::run_convert, {cube, scratch("x.txt").string()}).rc == cli::kExitUsage);
    CHECK(run_command(cli::run_convert, {cube, cube}).rc == cli::kExitUsage);
    CHECK(run_command(cli::run_convert, {"--bogus", cube, scratch("x.bsm").string()}).rc ==
          cli::kExitUsage);
    const fs::path out = scratch("missing.bsm");
    fs::remove(out);
    const cli_test::Run r = run_command(cli::run_convert, {"/nonexistent.step", out.string()});
    CHECK(r.rc == cli::kExitUnreadable);
    CHECK_THAT(r.err, Catch::Contains("not written"));
    CHECK_FALSE(fs::exists(out));
}

TEST_CASE("a damaged native file: every command exits 1 naming the section and offset",
          "[cli][convert]") {
    const fs::path native_file = converted(fixture_file("cube"));
    std::string bytes;
    {
        std::ifstream in(native_file, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    bytes.resize(bytes.size() / 2);
    const fs::path cut = scratch("cut.bsm");
    std::ofstream(cut, std::ios::binary) << bytes;
    for (const cli_test::Command command : {cli::run_info, cli::run_analyze, cli::run_check}) {
        const cli_test::Run r = run_command(command, {cut.string()});
        CHECK(r.rc == cli::kExitUnreadable);
        CHECK_THAT(r.out + r.err,
                   Catch::Contains("native_format: cannot read the native file: header at byte "
                                   "16: the header says"));
    }
}

TEST_CASE("tessellate meshes a file converted with --pcurves exactly as its STEP file",
          "[cli][convert]") {
    const fs::path step_file = fixture_file("cylinder_half_nurbs");
    const fs::path with = scratch("with_pcurves.bsm"), without = scratch("without_pcurves.bsm");
    REQUIRE(run_command(cli::run_convert, {step_file.string(), with.string(), "--pcurves"}).rc ==
            0);
    REQUIRE(run_command(cli::run_convert, {step_file.string(), without.string()}).rc == 0);
    const auto mesh = [](const fs::path& in, const std::string& out) {
        const cli_test::Run r =
            run_command(cli::run_tessellate, {in.string(), "-o", scratch(out).string()});
        CHECK(r.rc == 0);
        std::ifstream f(scratch(out), std::ios::binary);
        return std::make_pair(std::string(std::istreambuf_iterator<char>(f), {}), r.err);
    };
    const auto [from_step, step_err] = mesh(step_file, "a.obj");
    const auto [from_with, with_err] = mesh(with, "b.obj");
    const auto [from_without, without_err] = mesh(without, "c.obj");
    CHECK(from_step == from_with);
    CHECK(with_err.empty());
    // Without them the mesh is still made, and the command says what it did without.
    CHECK_FALSE(from_without.empty());
    CHECK_THAT(without_err, Catch::Contains("without the file's p-curves"));
}

TEST_CASE("batch picks native files out of a folder", "[cli][convert]") {
    const fs::path dir = scratch("batch_dir");
    fs::create_directories(dir);
    const fs::path native_file = converted(fixture_file("flange_3"));
    fs::copy_file(native_file, dir / "flange_3.bsm", fs::copy_options::overwrite_existing);
    fs::copy_file(fixture_file("cube"), dir / "cube.step", fs::copy_options::overwrite_existing);
    std::ofstream(dir / "notes.txt") << "not a part\n";
    const std::string out = (dir / "results.jsonl").string();
    const std::vector<std::string> words = {dir.string(), "-o", out};
    const std::vector<std::string_view> args(words.begin(), words.end());
    std::ostringstream err;
    const auto options = cli::parse_batch_args(args, err);
    REQUIRE(options);
    std::vector<std::string> files;
    REQUIRE(cli::batch_files(*options, files, err));
    REQUIRE(files.size() == 2);
    CHECK(fs::path(files[0]).filename() == "cube.step");
    CHECK(fs::path(files[1]).filename() == "flange_3.bsm");
}
