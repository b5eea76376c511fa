// The `query` command: containment, distance and rays on a fixture, from arguments and from
// a points file, as text and JSON, with clear errors for bad arguments.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "import_report.hpp"
#include "query.hpp"

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

cli_test::Run run(const std::vector<std::string>& words) {
    return cli_test::run_command(brepscope::cli::run_query, words);
}

}  // namespace

TEST_CASE("query: the cube's containment, distance and ray hits", "[cli][query]") {
    const std::string cube = cli_test::fixture_file("cube").string();
    const auto r = run({cube, "--classify", "5,5,5", "--classify", "0,0,0", "--classify", "20,5,5",
                        "--distance", "15,5,5", "--ray", "-5,5,5,1,0,0", "--all", "--json"});
    INFO(r.err);
    REQUIRE(r.rc == 0);
    const json j = json::parse(r.out);
    const json& q = j["queries"];
    REQUIRE(q.size() == 5);
    CHECK(q[0]["containment"] == "inside");
    CHECK(q[0]["solid"] == 0);
    CHECK(q[1]["containment"] == "on");
    CHECK(q[1]["entity"] == "vertex");
    CHECK(q[1]["step_id"].is_number());
    CHECK(q[2]["containment"] == "outside");
    CHECK(q[3]["distance"] == 5);
    CHECK(q[3]["entity"] == "face");
    CHECK(q[3]["closest"] == json::array({10, 5, 5}));
    REQUIRE(q[4]["hits"].size() == 2);
    CHECK(q[4]["hits"][0]["t"] == 5);
    CHECK(q[4]["hits"][0]["normal"] == json::array({-1, 0, 0}));
    CHECK(q[4]["hits"][1]["t"] == 15);
    // Without --all, the first hit only.
    const auto first = run({cube, "--ray", "-5,5,5,1,0,0", "--json"});
    CHECK(json::parse(first.out)["queries"][0]["hits"].size() == 1);
    const auto text = run({cube, "--classify", "5,5,5", "--distance", "15,5,5"});
    CHECK_THAT(text.out, Catch::Contains("classify (5, 5, 5): inside solid [0]") &&
                             Catch::Contains("distance (15, 5, 5): 5 to solid [0]"));
}

TEST_CASE("query: points read from a file, the same answers at any thread count", "[cli][query]") {
    const std::string cube = cli_test::fixture_file("cube").string();
    const fs::path points = fs::temp_directory_path() / "brepscope_query_points.txt";
    {
        std::ofstream f(points);
        f << "# x y z\n";
        for (int i = 0; i < 50; ++i)
            f << (i * 0.37 - 3) << " " << (i * 0.21) << "," << (10 - i * 0.29) << "\n";
        f << "\n";
    }
    const auto one =
        run({cube, "--points", points.string(), "--as", "classify", "--threads", "1", "--json"});
    const auto two =
        run({cube, "--points", points.string(), "--as", "classify", "--threads", "2", "--json"});
    REQUIRE(one.rc == 0);
    CHECK(one.out == two.out);
    CHECK(json::parse(one.out)["queries"].size() == 50);
    std::ofstream(points) << "1 2\n";
    const auto bad = run({cube, "--points", points.string(), "--as", "distance"});
    CHECK(bad.rc == brepscope::cli::kExitUsage);
    CHECK_THAT(bad.err, Catch::Contains(":1: expected three numbers"));
}

TEST_CASE("query: bad arguments and unreadable files are named", "[cli][query]") {
    const std::string cube = cli_test::fixture_file("cube").string();
    CHECK(run({cube}).rc == brepscope::cli::kExitUsage);
    CHECK(run({cube, "--classify", "1,2"}).rc == brepscope::cli::kExitUsage);
    CHECK(run({cube, "--ray", "0,0,0,0,0,0"}).rc == brepscope::cli::kExitUsage);
    CHECK(run({cube, "--classify", "1,2,nan"}).rc == brepscope::cli::kExitUsage);
    CHECK(run({cube, "--points", "x.txt"}).rc == brepscope::cli::kExitUsage);
    const auto missing = run({"no/such/file.step", "--classify", "0,0,0"});
    CHECK(missing.rc == brepscope::cli::kExitUnreadable);
    CHECK_THAT(missing.err, Catch::Contains("no B-Rep solid could be read"));
}
