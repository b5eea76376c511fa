// Assemblies in the commands: the structure reported with each node once, each B-Rep
// listed once on request (--definitions) or past the listing limit, with its number of
// placements, and tessellate saying when it cannot write every placement.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analyze.hpp"
#include "cli/cli_run.hpp"
#include "complexity.hpp"
#include "import/step_text.hpp"
#include "import_report.hpp"
#include "info.hpp"
#include "symmetry.hpp"
#include "tessellate.hpp"

using namespace brepscope;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using cli_test::Command;
using cli_test::Run;

// `levels` nested representations, each placing the next twice: 2^levels placements.
fs::path nested_file(int levels) {
    const fs::path dir = fs::temp_directory_path() / "brepscope_cli_assembly";
    fs::create_directories(dir);
    const fs::path p = dir / ("nested_" + std::to_string(levels) + ".step");
    std::ofstream(p) << step::test_text::file(step::test_text::nested(levels, 2));
    return p;
}

Run run(Command command, std::vector<std::string> words) {
    return cli_test::run_command(command, words);
}

json info_json(const fs::path& p, bool definitions) {
    std::vector<std::string> words{p.string(), "--json"};
    if (definitions)
        words.emplace_back("--definitions");
    const Run r = run(cli::run_info, words);
    INFO(r.err);
    REQUIRE(r.rc == 0);
    return json::parse(r.out);
}

}  // namespace

TEST_CASE("info reports the assembly's structure, each shared node once", "[cli][assembly]") {
    const fs::path p = nested_file(6);
    const json every = info_json(p, false);
    CHECK(every["placements"] == 64);
    CHECK(every["every_placement"] == true);
    CHECK(every["solids"].size() == 64);
    CHECK(every["solids"][0]["placements"] == 1);
    const json& a = every["assembly"];
    CHECK(a["placements"] == 64);
    REQUIRE(a["nodes"].size() == 7);          // the part and six levels, however often each is used
    REQUIRE(a["roots"] == json::array({1}));  // #1000, after the part's #2 in file order
    const json& root = a["nodes"][1];
    CHECK(root["step_id"] == 1000);
    CHECK(root["instances"] == 1);
    CHECK(root["placements"] == 64);
    REQUIRE(root["uses"].size() == 2);
    CHECK(root["uses"][0]["node"] == 2);
    CHECK(root["uses"][1]["node"] == 2);
    // [R | t] by rows: the second use is at x = 10.
    CHECK(root["uses"][1]["matrix"] == json::array({1, 0, 0, 10, 0, 1, 0, 0, 0, 0, 1, 0}));
    CHECK(a["nodes"][0]["breps"] == json::array({1}));
    CHECK(a["nodes"][0]["instances"] == 64);

    const json first = info_json(p, true);
    CHECK(first["every_placement"] == false);
    CHECK(first["placements"] == 64);
    REQUIRE(first["solids"].size() == 1);
    CHECK(first["solids"][0]["placements"] == 64);
    CHECK(first["assembly"] == a);  // the same structure however it is listed
    CHECK(first["solids"][0]["volume"] == every["solids"][0]["volume"]);

    const Run text = run(cli::run_info, {p.string(), "--definitions"});
    CHECK(text.rc == 0);
    CHECK_THAT(text.out, Catch::Contains("1 listed, each definition once, of 64 placed B-Reps") &&
                             Catch::Contains("assembly    7 representations (6 placed more than "
                                             "once), 12 uses, 1 root: 64 B-Reps placed") &&
                             Catch::Contains("placed 64 times, listed at the first"));
}

TEST_CASE("complexity, symmetry and analyze list each definition once with its placements",
          "[cli][assembly]") {
    const fs::path p = nested_file(6);
    const Run cx =
        run(cli::run_complexity, {p.string(), "--element-size", "1", "--json", "--definitions"});
    INFO(cx.err);
    REQUIRE(cx.rc == 0);
    const json c = json::parse(cx.out);
    REQUIRE(c["solids"].size() == 1);
    CHECK(c["solids"][0]["placements"] == 64);
    const Run every = run(cli::run_complexity, {p.string(), "--element-size", "1", "--json"});
    REQUIRE(every.rc == 0);
    const json e = json::parse(every.out);
    REQUIRE(e["solids"].size() == 64);
    CHECK(e["solids"][0]["placements"] == 1);
    CHECK(e["solids"][0]["C"] == c["solids"][0]["C"]);
    CHECK(e["solids"][0]["base"] == c["solids"][0]["base"]);

    const Run sy = run(cli::run_symmetry, {p.string(), "--json", "--definitions"});
    REQUIRE(sy.rc == 0);
    const json s = json::parse(sy.out);
    REQUIRE(s["solids"].size() == 1);
    CHECK(s["solids"][0]["placements"] == 64);
    const Run sy_text = run(cli::run_symmetry, {p.string(), "--definitions"});
    CHECK_THAT(sy_text.out, Catch::Contains("(placed 64 times, at the first)"));

    const Run an = run(cli::run_analyze, {p.string(), "--json", "--definitions"});
    REQUIRE(an.rc == 0);
    const json j = json::parse(an.out);
    CHECK(j["info"]["placements"] == 64);
    CHECK(j["info"]["solids"].size() == 1);
}

TEST_CASE(
    "past the listing limit every command answers by definition, tessellate says what "
    "it left out",
    "[cli][assembly]") {
    const fs::path p = nested_file(17);  // 131072 placements, over the 100000 listed
    for (const Command command : {cli::run_info, cli::run_symmetry, cli::run_analyze}) {
        const Run r = run(command, {p.string(), "--json"});
        INFO(r.out << r.err);
        CHECK(r.rc == 0);  // nothing lost: the structure holds every placement
        CHECK_THAT(r.out, Catch::Contains("\"placements\": 131072"));
    }
    const Run info = run(cli::run_info, {p.string()});
    CHECK_THAT(info.out, Catch::Contains("warning: #1000: structure: the assembly places 131072 "
                                         "B-Reps, more than the 100000 listed one by one"));

    const fs::path dir = fs::temp_directory_path() / "brepscope_cli_assembly";
    const Run all = run(cli::run_tessellate, {p.string(), "-o", (dir / "n17.obj").string()});
    CHECK(all.rc == cli::kExitIncomplete);
    CHECK_THAT(all.err, Catch::Contains("the assembly places 131072 B-Reps, more than the 100000 "
                                        "written one by one") &&
                            Catch::Contains("(incomplete;"));
    const Run defs =
        run(cli::run_tessellate, {p.string(), "-o", (dir / "n17d.obj").string(), "--definitions"});
    CHECK(defs.rc == 0);
    CHECK(defs.err.find("incomplete") == std::string::npos);
}
