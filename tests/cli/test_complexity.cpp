// The `complexity` and `analyze` commands: JSON keys as the README documents them, item
// contents, text output, determinism and bad arguments.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "analyze.hpp"
#include "brepscope/kernel/topology/builders.hpp"
#include "brepscope/step/export.hpp"
#include "complexity.hpp"

using namespace brepscope;

namespace {

// A minimal JSON reader, enough to check the command's output structurally.
struct Json;
using JsonObject = std::map<std::string, Json>;
using JsonArray = std::vector<Json>;
struct Json {
    std::variant<std::nullptr_t, bool, double, std::string, std::shared_ptr<JsonArray>,
                 std::shared_ptr<JsonObject>>
        v;
    bool is_null() const { return std::holds_alternative<std::nullptr_t>(v); }
    bool is_number() const { return std::holds_alternative<double>(v); }
    bool is_bool() const { return std::holds_alternative<bool>(v); }
    bool is_string() const { return std::holds_alternative<std::string>(v); }
    bool is_array() const { return std::holds_alternative<std::shared_ptr<JsonArray>>(v); }
    bool is_object() const { return std::holds_alternative<std::shared_ptr<JsonObject>>(v); }
    double number() const { return std::get<double>(v); }
    const JsonArray& array() const { return *std::get<std::shared_ptr<JsonArray>>(v); }
    const JsonObject& object() const { return *std::get<std::shared_ptr<JsonObject>>(v); }
    const Json& operator[](const std::string& k) const { return object().at(k); }
    bool has(const std::string& k) const { return is_object() && object().count(k) > 0; }
};

class JsonParser {
  public:
    explicit JsonParser(std::string_view s) : s_(s) {}
    Json parse() {
        Json j = value();
        ws();
        if (i_ != s_.size())
            throw std::runtime_error("trailing characters at " + std::to_string(i_));
        return j;
    }

  private:
    void ws() {
        while (i_ < s_.size() &&
               (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r'))
            ++i_;
    }
    void expect(char c) {
        ws();
        if (i_ >= s_.size() || s_[i_] != c)
            throw std::runtime_error(std::string("expected ") + c + " at " + std::to_string(i_));
        ++i_;
    }
    std::string string() {
        expect('"');
        std::string o;
        while (i_ < s_.size() && s_[i_] != '"') {
            if (s_[i_] == '\\') {
                ++i_;
                const char c = s_.at(i_);
                if (c == 'u') {
                    o += '?';
                    i_ += 4;
                } else {
                    o += c == 'n' ? '\n' : c == 't' ? '\t' : c == 'r' ? '\r' : c;
                }
                ++i_;
            } else {
                o += s_[i_++];
            }
        }
        expect('"');
        return o;
    }
    Json value() {
        ws();
        if (i_ >= s_.size())
            throw std::runtime_error("unexpected end");
        const char c = s_[i_];
        if (c == '{') {
            ++i_;
            auto obj = std::make_shared<JsonObject>();
            ws();
            if (s_[i_] == '}') {
                ++i_;
                return {obj};
            }
            for (;;) {
                const std::string k = string();
                expect(':');
                if (obj->count(k))
                    throw std::runtime_error("duplicate key " + k);
                (*obj)[k] = value();
                ws();
                if (s_[i_] == ',') {
                    ++i_;
                    continue;
                }
                expect('}');
                return {obj};
            }
        }
        if (c == '[') {
            ++i_;
            auto arr = std::make_shared<JsonArray>();
            ws();
            if (s_[i_] == ']') {
                ++i_;
                return {arr};
            }
            for (;;) {
                arr->push_back(value());
                ws();
                if (s_[i_] == ',') {
                    ++i_;
                    continue;
                }
                expect(']');
                return {arr};
            }
        }
        if (c == '"')
            return {string()};
        for (const auto& [word, val] : {std::pair<std::string_view, Json>{"null", {nullptr}},
                                        {"true", {true}},
                                        {"false", {false}}}) {
            if (s_.substr(i_, word.size()) == word) {
                i_ += word.size();
                return val;
            }
        }
        std::size_t end = i_;
        while (end < s_.size() &&
               std::string_view("+-0123456789.eE").find(s_[end]) != std::string_view::npos)
            ++end;
        if (end == i_)
            throw std::runtime_error("bad value at " + std::to_string(i_));
        const double d = std::stod(std::string(s_.substr(i_, end - i_)));
        i_ = end;
        return {d};
    }
    std::string_view s_;
    std::size_t i_ = 0;
};

std::filesystem::path temp_dir() {
    const auto d = std::filesystem::temp_directory_path() / "brepscope_cli_complexity_test";
    std::filesystem::create_directories(d);
    return d;
}

// A 10 × 8 × 0.3 plate with one rounded corner and a 15-degree notch, written as STEP.
// Each test case writes its own file: CTest runs test cases in parallel.
std::filesystem::path plate_file(const std::string& name) {
    using namespace brepscope::topology;
    Model m;
    // (0,0) -> (8,0), a quarter round about (8, 2) to (10, 2), up to (10, 8), back to (0, 8).
    const ProfileLoop outer = {line_from({0, 0}), arc_from({8, 0}, {8, 2}), line_from({10, 2}),
                               line_from({10, 8}), line_from({0, 8})};
    // A triangular notch with a 15-degree corner at (6, 3): 3 tan(15°) = 0.8038...
    const ProfileLoop notch = {line_from({3, 3}), line_from({6, 3}),
                               line_from({3, 3.8038475772933680})};
    const ProfileLoop loops[] = {outer, notch};
    make_extrusion(m, Frame(), loops, 0.3);
    const auto p = temp_dir() / (name + ".stp");
    step::write(m, p);
    return p;
}

struct Run {
    int rc = 0;
    std::string out, err;
};
Run run(std::vector<std::string> args, bool analyze = false) {
    std::vector<std::string_view> a(args.begin(), args.end());
    std::ostringstream out, err;
    Run r;
    r.rc = analyze ? cli::run_analyze(a, out, err) : cli::run_complexity(a, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
}

void require_keys(const Json& j, std::initializer_list<const char*> keys) {
    REQUIRE(j.is_object());
    for (const char* k : keys) {
        INFO("key " << k);
        CHECK(j.has(k));
    }
}

}  // namespace

TEST_CASE("complexity --json has the documented keys and explained items", "[cli][complexity]") {
    const auto file = plate_file("plate_json").string();
    // Size 1.5: the 0.3 edges are small (limit 0.3).
    const Run r = run({file, "--element-size", "1.5", "--json"});
    INFO(r.err);
    REQUIRE(r.rc == 0);
    const Json j = JsonParser(r.out).parse();
    require_keys(j, {"file", "element_size", "view", "solids"});
    CHECK(j["element_size"].number() == 1.5);
    CHECK(std::get<std::string>(j["view"].v) == "maximal");
    REQUIRE(j["solids"].array().size() == 1);
    const Json& s = j["solids"].array()[0];
    require_keys(s, {"index", "C", "log10_C", "base", "sweep", "negative", "items"});
    require_keys(s["base"], {"inverse_topology", "sweep_detection", "cartesian_edges", "weights"});
    require_keys(s["base"]["weights"], {"inverse_topology", "sweep_detection", "cartesian_edges"});
    CHECK(s["base"]["weights"]["inverse_topology"].number() == 0.1);
    CHECK(s["base"]["weights"]["sweep_detection"].number() == 0.5);
    require_keys(s["sweep"], {"sweepable", "primitive", "source_faces", "target_faces", "chains"});
    const std::vector<std::string> metrics = {"small_edges",
                                              "small_faces",
                                              "close_loops",
                                              "bad_angles",
                                              "bad_definitions",
                                              "blend_groups",
                                              "tangential_intersections"};
    for (const auto& k : metrics) {
        INFO(k);
        REQUIRE(s["negative"].has(k));
        REQUIRE(s["items"].has(k));
        CHECK(s["negative"][k].number() == static_cast<double>(s["items"][k].array().size()));
        for (const Json& it : s["items"][k].array()) {
            require_keys(it, {"step_ids", "value", "at"});
            CHECK(it["at"].array().size() == 3);
        }
    }
    // The 0.3 edges: 5 outer corners and 3 notch corners; the 15-degree notch corner gives a
    // large vertex angle on both caps and a large dihedral; the round is one blend group.
    CHECK(s["negative"]["small_edges"].number() == 8);
    CHECK(s["negative"]["bad_angles"].number() == 3);
    CHECK(s["negative"]["blend_groups"].number() == 1);
    CHECK(s["negative"]["bad_definitions"].number() == 0);
    const Json& edge = s["items"]["small_edges"].array()[0];
    REQUIRE(edge.has("edges"));
    CHECK(edge["edges"].array().size() == 1);
    CHECK(edge["step_ids"].array().size() == 1);  // the EDGE_CURVE's #id
    CHECK(edge["value"].number() == Approx(0.3).epsilon(1e-9));
    // C is the ratio of the weighted base sum to (1 + N)^2.
    double n = 0.0;
    for (const auto& k : metrics)
        n += s["negative"][k].number();
    if (!std::get<bool>(s["sweep"]["sweepable"].v)) {
        const double w = 0.1 * s["base"]["inverse_topology"].number() +
                         0.5 * s["base"]["sweep_detection"].number() +
                         s["base"]["weights"]["cartesian_edges"].number() *
                             s["base"]["cartesian_edges"].number();
        CHECK(s["C"].number() == Approx(w / ((1 + n) * (1 + n))).epsilon(1e-12));
    }
    // Same bytes on a second run; the file view is another valid document.
    CHECK(run({file, "--element-size", "1.5", "--json"}).out == r.out);
    const Run f = run({file, "--element-size", "1.5", "--json", "--view", "file"});
    REQUIRE(f.rc == 0);
    CHECK(std::get<std::string>(JsonParser(f.out).parse()["view"].v) == "file");
    // Above the size, the small edges go away.
    const Json fine = JsonParser(run({file, "--element-size", "1.4", "--json"}).out).parse();
    CHECK(fine["solids"].array()[0]["negative"]["small_edges"].number() == 0);
}

TEST_CASE("complexity text output and analyze", "[cli][complexity]") {
    const auto file = plate_file("plate_text").string();
    const Run r = run({file, "--element-size", "1.5"});
    REQUIRE(r.rc == 0);
    CHECK(r.out.find("C           ") != std::string::npos);
    CHECK(r.out.find("small edges (8)") != std::string::npos);
    CHECK(r.out.find("... 5 more (--all)") != std::string::npos);
    const Run all = run({file, "--element-size", "1.5", "--all"});
    CHECK(all.out.find("more (--all)") == std::string::npos);
    const Run a = run({file}, true);
    INFO(a.err);
    REQUIRE(a.rc == 0);
    CHECK(a.out.find("schema") != std::string::npos);  // the info part
    CHECK(a.out.find("complexity  element size") != std::string::npos);
    const Run aj = run({file, "--json", "--element-size", "2"}, true);
    REQUIRE(aj.rc == 0);
    const Json j = JsonParser(aj.out).parse();
    require_keys(j, {"info", "complexity"});
    CHECK(j["complexity"]["solids"].array().size() == 1);
}

TEST_CASE("complexity rejects bad arguments with a message and exit code", "[cli][complexity]") {
    const auto file = plate_file("plate_args").string();
    struct Case {
        std::vector<std::string> args;
        int rc;
        std::string says;
    };
    const auto junk = temp_dir() / "not_step.stp";
    std::ofstream(junk) << "this is not an exchange file\n";
    const std::vector<Case> cases = {
        {{file, "--element-size", "-2"}, 2, "positive number"},
        {{file, "--element-size", "0"}, 2, "positive number"},
        {{file, "--element-size", "abc"}, 2, "positive number"},
        {{file, "--element-size"}, 2, "needs a value"},
        {{file}, 2, "--element-size is required"},
        {{file, "--element-size", "2", "--view", "exact"}, 2, "unknown view"},
        {{file, "--element-size", "2", "--bogus"}, 2, "unknown option"},
        {{"--element-size", "2"}, 2, "no input file"},
        {{(temp_dir() / "missing.stp").string(), "--element-size", "2"}, 1, "no B-Rep solid"},
        {{junk.string(), "--element-size", "2"}, 1, "no B-Rep solid"},
    };
    for (const Case& c : cases) {
        const Run r = run(c.args);
        INFO(c.args.front() << " ... -> " << r.err);
        CHECK(r.rc == c.rc);
        CHECK(r.err.find(c.says) != std::string::npos);
    }
    // A missing file in JSON mode still yields a document saying why.
    const Run j = run({(temp_dir() / "missing.stp").string(), "--element-size", "2", "--json"});
    CHECK(j.rc == 1);
    const Json doc = JsonParser(j.out).parse();
    CHECK(doc.has("error"));
    CHECK(doc["solids"].array().empty());
}
