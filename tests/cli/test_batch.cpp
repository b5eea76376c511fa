// `brepscope batch`: every file of a library analysed in its own worker process, so that a
// crash, a hang or a memory blow-up is that file's record; shards, resume and the sorted,
// deterministic results file; the records agree with `analyze --json`.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analyze.hpp"
#include "batch.hpp"
#include "json.hpp"

using namespace brepscope;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kFixtures = fs::path(BREPSCOPE_TEST_SOURCE_DIR) / "fixtures" / "step";

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "brepscope_cli_batch" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

cli::BatchOptions options(std::vector<std::string> inputs, const fs::path& output) {
    cli::BatchOptions o;
    o.inputs = std::move(inputs);
    o.output = output.string();
    o.jobs = 2;
    o.worker = BREPSCOPE_EXE;
    return o;
}

int batch(const cli::BatchOptions& o, std::string* out = nullptr, std::string* err = nullptr) {
    std::ostringstream so, se;
    const int rc = cli::run_batch(o, so, se);
    if (out)
        *out = so.str();
    if (err)
        *err = se.str();
    return rc;
}

std::vector<std::string> lines(const fs::path& p) {
    std::vector<std::string> v;
    std::ifstream in(p);
    for (std::string l; std::getline(in, l);)
        v.push_back(l);
    return v;
}

// The records without the fields that measure the run (time, memory).
std::vector<json> untimed(const fs::path& p) {
    std::vector<json> v;
    for (const std::string& l : lines(p)) {
        json r = json::parse(l);
        for (const char* k : {"seconds", "cpu_seconds", "peak_memory_mb"})
            r.erase(k);
        v.push_back(std::move(r));
    }
    return v;
}

// The keys of an object in the order they were written.
std::vector<std::string> keys(const cli::Json& o) {
    std::vector<std::string> v;
    for (const auto& [k, value] : o.items())
        v.push_back(k);
    return v;
}

// Each line as read in written order, without the run's measurements: checked to be as the
// JSON layer writes it, so that two files compare by their text and not only by value.
std::vector<std::string> untimed_lines(const fs::path& p) {
    std::vector<std::string> v;
    for (const std::string& l : lines(p)) {
        cli::Json r = cli::Json::parse(l);
        CHECK(cli::json_text(r) == l);
        for (const char* k : {"seconds", "cpu_seconds", "peak_memory_mb"})
            r.erase(k);
        v.push_back(cli::json_text(r));
    }
    return v;
}

// A few fixtures copied into a library directory, with one file that is not STEP at all.
fs::path small_library(const std::string& name) {
    const fs::path dir = scratch(name) / "lib";
    fs::create_directories(dir / "sub");
    for (const char* f : {"cube.step", "torus.step", "flange_7.step", "sphere.step"})
        fs::copy_file(kFixtures / f, dir / f);
    fs::copy_file(kFixtures / "l_bracket.step", dir / "sub" / "l_bracket.stp");
    std::ofstream(dir / "sub" / "garbage.step") << "not a STEP file\n";
    std::ofstream(dir / "notes.txt") << "not listed: not a STEP extension\n";
    return dir;
}

struct FaultHook {
    explicit FaultHook(const char* spec) { ::setenv("BREPSCOPE_BATCH_FAULT", spec, 1); }
    ~FaultHook() { ::unsetenv("BREPSCOPE_BATCH_FAULT"); }
};

}  // namespace

TEST_CASE("batch: a crash, a hang and a memory blow-up are their files' records") {
    const fs::path lib = small_library("faults");
    const fs::path out = lib.parent_path() / "results.jsonl";
    cli::BatchOptions o = options({lib.string()}, out);
    o.timeout_seconds = 2.0;
#if defined(__SANITIZE_ADDRESS__)
    // ASan's shadow memory is address space: under a limit every allocation would fail.
    const bool memory_limit = false;
    const char* faults = "crash:cube.step;hang:torus.step";
#else
    const bool memory_limit = true;
    o.max_memory_mb = 400;
    const char* faults = "crash:cube.step;hang:torus.step;alloc:sphere.step";
#endif
    std::string text;
    int rc = 0;
    {
        const FaultHook hook(faults);
        rc = batch(o, &text);
    }
    CHECK(rc == 1);  // some file failed
    const std::vector<json> records = untimed(out);
    std::map<std::string, std::string> status;
    std::vector<std::string> paths;
    for (const json& r : records) {
        paths.push_back(r["path"]);
        status[fs::path(r["path"].get<std::string>()).filename().string()] = r["status"];
    }
    CHECK(std::is_sorted(paths.begin(), paths.end()));
    REQUIRE(records.size() == 6);  // notes.txt is not a STEP file
    CHECK(status["cube.step"] == "crashed");
    CHECK(status["torus.step"] == "timeout");
    CHECK(status["sphere.step"] == (memory_limit ? "out_of_memory" : "ok"));
    CHECK(status["garbage.step"] == "unreadable");
    CHECK(status["flange_7.step"] == "ok");
    CHECK(status["l_bracket.stp"] == "ok");
    for (const json& r : records) {
        if (r["status"] == "crashed")
            CHECK(r["message"].get<std::string>().find("SIGABRT") != std::string::npos);
        if (r["status"] == "timeout")
            CHECK(r["message"].get<std::string>().find("timeout of 2 s") != std::string::npos);
        if (r["status"] == "out_of_memory")
            CHECK(r["message"].get<std::string>().find("400 MB") != std::string::npos);
    }
    // The timings the batch adds to every record, failed ones too, after what the worker
    // wrote (a failed worker: only how it ended).
    for (const std::string& l : lines(out)) {
        const cli::Json r = cli::Json::parse(l);
        CHECK(r["seconds"].get<double>() >= 0.0);
        CHECK(r.contains("peak_memory_mb"));
        if (r["status"] == "crashed" || r["status"] == "timeout")
            CHECK(keys(r) == std::vector<std::string>{"path", "status", "exit_code", "message",
                                                      "solids", "seconds", "cpu_seconds",
                                                      "peak_memory_mb"});
    }
    CHECK(text.find("crashed 1") != std::string::npos);
    CHECK(text.find("timeout 1") != std::string::npos);
    CHECK(text.find(memory_limit ? "out_of_memory 1" : "ok 3") != std::string::npos);
    if (memory_limit)
        CHECK(text.find("ok 2") != std::string::npos);
    // The histogram beside the results: one bar per quarter decade, a title naming the count.
    std::ifstream svg(lib.parent_path() / "results.svg");
    const std::string s((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    CHECK(s.rfind("<svg", 0) == 0);
    CHECK(s.find(memory_limit ? "(2 solids)" : "(3 solids)") != std::string::npos);
}

TEST_CASE("batch: records agree with analyze --json, and two runs give the same file") {
    const fs::path dir = scratch("agree");
    const fs::path a = dir / "a.jsonl", b = dir / "b.jsonl";
    const std::vector<std::string> files = {(kFixtures / "flange_12.step").string(),
                                            (kFixtures / "brick_two_blends.step").string(),
                                            (kFixtures / "two_orders_4_18.step").string()};
    REQUIRE(batch(options(files, a)) == 0);
    cli::BatchOptions ob = options(files, b);
    ob.jobs = 1;
    REQUIRE(batch(ob) == 0);
    CHECK(untimed(a) == untimed(b));
    for (const json& r : untimed(a)) {
        const std::string path = r["path"];
        const std::vector<std::string_view> args = {path, "--json"};
        std::ostringstream out, err;
        REQUIRE(cli::run_analyze(args, out, err) == 0);
        const json full = json::parse(out.str());
        CHECK(r["status"] == "ok");
        CHECK(r["element_size"] == full["complexity"]["element_size"]);
        REQUIRE(r["solids"].size() == full["complexity"]["solids"].size());
        for (std::size_t i = 0; i < r["solids"].size(); ++i) {
            const json& s = r["solids"][i];
            CHECK(s["complexity"]["C"] == full["complexity"]["solids"][i]["C"]);
            CHECK(s["complexity"]["verdict"] == full["complexity"]["solids"][i]["verdict"]);
            CHECK(s["volume"] == full["info"]["solids"][i]["volume"]);
            CHECK(s["symmetry"]["groups"].size() == full["symmetry"]["solids"][i]["groups"].size());
        }
    }
    // Keys in the order docs/json.md lists: the file and how it ended, then analyze's parts.
    for (const std::string& l : lines(a)) {
        const cli::Json r = cli::Json::parse(l);
        CHECK(keys(r) == std::vector<std::string>{"path", "status", "exit_code", "message", "info",
                                                  "element_size", "axis", "solids", "seconds",
                                                  "cpu_seconds", "peak_memory_mb"});
        CHECK(keys(r["info"]) == std::vector<std::string>{
                                     "schema", "length_unit", "tolerance", "entities",
                                     "brep_entities", "skipped_entities", "diagnostics",
                                     "suppressed_diagnostics", "solid_definitions", "free_shells"});
        for (const cli::Json& s : r["solids"]) {
            CHECK(keys(s) == std::vector<std::string>{
                                 "index", "step_id", "name", "faces", "edges", "vertices", "area",
                                 "volume", "measures_complete", "complexity", "symmetry"});
            CHECK(keys(s["complexity"]) ==
                  std::vector<std::string>{"complete", "C", "log10_C", "verdict"});
            CHECK(keys(s["symmetry"]) ==
                  std::vector<std::string>{"complete", "groups", "patterns", "area_fraction"});
        }
    }
    CHECK(untimed_lines(a) == untimed_lines(b));
    // two_orders_4_18: groups of 4 and 18 about z.
    const json two = untimed(a)[2];
    REQUIRE(two["path"].get<std::string>().find("two_orders") != std::string::npos);
    std::multiset<int> orders;
    for (const json& n : two["solids"][0]["symmetry"]["groups"])
        orders.insert(n.get<int>());
    CHECK(orders.count(4) >= 1);
    CHECK(orders.count(18) >= 1);
}

TEST_CASE("batch: shards 1/2 and 2/2 together are the unsharded run") {
    const fs::path dir = scratch("shards");
    const fs::path whole = dir / "whole.jsonl", s1 = dir / "s1.jsonl", s2 = dir / "s2.jsonl";
    const std::string lib = kFixtures.string();
    REQUIRE(batch(options({lib}, whole)) == 0);
    cli::BatchOptions o1 = options({lib}, s1), o2 = options({lib}, s2);
    o1.shard = 1;
    o2.shard = 2;
    o1.shards = o2.shards = 2;
    REQUIRE(batch(o1) == 0);
    REQUIRE(batch(o2) == 0);
    std::vector<json> both = untimed(s1), second = untimed(s2);
    CHECK(!both.empty());
    CHECK(!second.empty());
    both.insert(both.end(), second.begin(), second.end());
    std::sort(both.begin(), both.end(),
              [](const json& x, const json& y) { return x["path"] < y["path"]; });
    CHECK(both == untimed(whole));
    CHECK(untimed(whole).size() == 35);
}

TEST_CASE("batch: --resume after a kill runs only what is missing and ends with the same file") {
    const fs::path lib = small_library("resume");
    const fs::path dir = lib.parent_path();
    const fs::path whole = dir / "whole.jsonl", resumed = dir / "resumed.jsonl";
    REQUIRE(batch(options({lib.string()}, whole)) == 1);  // garbage.step is unreadable
    // What a killed run leaves: the records it finished in the order they ended, and the
    // one it was writing cut short.
    const std::vector<std::string> done = lines(whole);
    {
        std::ofstream f(resumed);
        f << done[3] << "\n" << done[0] << "\n" << done[4].substr(0, done[4].size() / 2);
    }
    cli::BatchOptions o = options({lib.string()}, resumed);
    o.resume = true;
    std::string err;
    CHECK(batch(o, nullptr, &err) == 1);
    CHECK(err.find("2 of 6 files already in") != std::string::npos);
    CHECK(untimed(resumed) == untimed(whole));
    CHECK(untimed_lines(resumed) ==
          untimed_lines(whole));  // the records read back kept their order
}

TEST_CASE("batch: lists, usage errors and missing inputs") {
    const fs::path dir = scratch("usage");
    {
        std::ofstream list(dir / "list.txt");
        list << "# two fixtures\n"
             << (kFixtures / "cube.step").string() << "\n\n"
             << (kFixtures / "cylinder.step").string() << "\n";
    }
    const fs::path out = dir / "r.jsonl";
    REQUIRE(batch(options({"@" + (dir / "list.txt").string()}, out)) == 0);
    CHECK(lines(out).size() == 2);
    std::ostringstream o, e;
    using Args = std::vector<std::string_view>;
    CHECK(cli::run_batch(Args{"--shard", "3/2", kFixtures.string(), "-o", out.string()}, o, e) ==
          2);
    CHECK(e.str().find("--shard needs I/N") != std::string::npos);
    CHECK(cli::run_batch(Args{kFixtures.string()}, o, e) == 2);
    CHECK(e.str().find("-o RESULTS.jsonl is required") != std::string::npos);
    CHECK(cli::run_batch(Args{kFixtures.string(), "-o", out.string(), "--element-size", "-1"}, o,
                         e) == 2);
    std::string err;
    CHECK(batch(options({(dir / "no_such_dir").string()}, out), nullptr, &err) == 2);
    CHECK(err.find("no such file or directory") != std::string::npos);
}
