#include <nlohmann/json.hpp>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "brepscope/fixtures/catalog.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/import.hpp"
#include "cli/cli_run.hpp"
#include "sector.hpp"

namespace {

using cli_test::fixture_file;
using cli_test::Run;

Run run(const std::vector<std::string>& args) {
    return cli_test::run_command(brepscope::cli::run_sector, args);
}

std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "brepscope_sector_cli";
    std::filesystem::create_directories(dir);
    return dir / name;
}

}  // namespace

TEST_CASE("brepscope sector: usage errors exit 2, unreadable files 1", "[sector][cli]") {
    CHECK(run({}).rc == 2);
    CHECK(run({fixture_file("flange_7").string()}).rc == 2);  // no -o
    CHECK(run({"--pattern", "x", fixture_file("flange_7").string(), "-o", "a.step"}).rc == 2);
    CHECK(run({"a.step", "b.step", "-o", "c.step"}).rc == 2);
    CHECK(run({"--solid", "3", fixture_file("flange_7").string(), "-o", scratch("x.step").string()})
              .rc == 2);
    CHECK(run({"/nonexistent.step", "-o", scratch("x.step").string()}).rc == 1);
}

TEST_CASE("brepscope sector writes a valid sector that reads back", "[sector][cli]") {
    const auto out = scratch("blade_hub_17.sector.step");
    std::filesystem::remove(out);
    const Run r = run({fixture_file("blade_hub_17").string(), "-o", out.string(), "--json"});
    INFO(r.out << r.err);
    CHECK(r.rc == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["order"] == 17);
    CHECK(j["repeats"] == true);
    CHECK(j["valid"] == true);
    CHECK(j["cut_faces"] == nlohmann::json::array({1, 1}));
    CHECK(std::abs(j["volume"]["copies_relative_error"].get<double>()) < 1e-9);
    CHECK(j["wedge"]["span_deg"].get<double>() == Approx(360.0 / 17));
    CHECK(j["output"] == out.string());
    const brepscope::step::ImportResult back = brepscope::step::import_file(out);
    REQUIRE(back.solids.size() == 1);
    CHECK(back.diagnostics.empty());
    // The text form says the same.
    const Run t = run({fixture_file("blade_hub_17").string(), "-o", out.string()});
    CHECK(t.rc == 0);
    CHECK(t.out.find("(1 of 17)") != std::string::npos);
    CHECK(t.out.find("valid       yes") != std::string::npos);
}

TEST_CASE("brepscope sector: mixed orders take the common sector, a broken pattern exits 3",
          "[sector][cli]") {
    const auto out = scratch("s.step");
    const Run mixed = run({fixture_file("two_orders_4_18").string(), "-o", out.string(), "--json"});
    CHECK(mixed.rc == 0);
    const auto j = nlohmann::json::parse(mixed.out);
    CHECK(j["order"] == 2);
    CHECK(j["wedge"]["span_deg"].get<double>() == Approx(180.0));
    // Asking for the 4-fold pattern's sector gives it, said not to stand for the part.
    const Run four = run(
        {fixture_file("two_orders_4_18").string(), "-o", out.string(), "--pattern", "0", "--json"});
    CHECK(four.rc == 3);
    const auto k = nlohmann::json::parse(four.out);
    CHECK(k["repeats"] == false);
    CHECK(k["not_repeating"].get<std::string>().find("18 copies") != std::string::npos);
    const Run notched = run({fixture_file("six_sector_notched").string(), "-o", out.string()});
    CHECK(notched.rc == 3);
    CHECK(notched.out.find("outside the non-axisymmetric feature") != std::string::npos);
    // No cyclic symmetry at all: no sector, exit 3, nothing written.
    std::filesystem::remove(out);
    const Run cube = run({fixture_file("cube").string(), "-o", out.string(), "--json"});
    CHECK(cube.rc == 3);
    CHECK(nlohmann::json::parse(cube.out)["sector"].is_null());
    CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("brepscope sector: the same input writes the same bytes", "[sector][cli]") {
    const auto out = scratch("again.step");
    auto bytes = [&] {
        REQUIRE(run({fixture_file("strut_casing_14").string(), "-o", out.string()}).rc == 0);
        std::ifstream in(out, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string first = bytes();
    CHECK(first.size() > 1000);
    CHECK(bytes() == first);
}

TEST_CASE("brepscope sector on a placed solid: the sector stands where the part does",
          "[sector][cli]") {
    // The 7-hole flange placed by an assembly: turned a quarter about x and moved, so its
    // axis is the world's -y through (50, 0, 20).
    brepscope::topology::Model m = brepscope::fixtures::fixture("flange_7").build_as_imported();
    REQUIRE(std::distance(m.instances().begin(), m.instances().end()) == 0);
    const brepscope::topology::SolidId s = *m.solids().begin();
    brepscope::Transform place = brepscope::Transform::Identity();
    place.translate(brepscope::Vector3(50, 0, 20));
    place.rotate(Eigen::AngleAxisd(0.5 * 3.14159265358979323846, brepscope::Vector3::UnitX()));
    m.add_instance(s, place, "placed flange");
    const auto placed = scratch("placed_flange.step");
    brepscope::step::write(m, placed, brepscope::step::Schema::ap214);
    const auto out = scratch("placed_flange.sector.step");
    const Run r = run({placed.string(), "-o", out.string(), "--json"});
    INFO(r.out << r.err);
    REQUIRE(r.rc == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["order"] == 7);
    // The axis found is the placed one: along y, through (50, *, 20).
    const auto& d = j["axis"]["direction"];
    CHECK(std::abs(d[1].get<double>()) == Approx(1.0));
    CHECK(j["axis"]["origin"][0].get<double>() == Approx(50.0));
    CHECK(j["axis"]["origin"][2].get<double>() == Approx(20.0));
    // The sector read back is placed the same way: every vertex within the flange's outer
    // radius about that axis, some on it; and a seventh of its volume.
    const brepscope::step::ImportResult back = brepscope::step::import_file(out);
    REQUIRE(back.solids.size() == 1);
    const brepscope::Transform& p = back.solids[0].placement;
    double outer = 0.0;  // the flange's outer radius, from its own vertices about z
    for (const brepscope::topology::VertexId v : m.vertices())
        outer = std::max(outer, m.vertex(v).point.head<2>().norm());
    double widest = 0.0;
    for (const brepscope::topology::VertexId v : back.model.vertices()) {
        const brepscope::Point3 w = p * back.model.vertex(v).point;
        const double radius = std::hypot(w.x() - 50.0, w.z() - 20.0);
        CHECK(radius <= outer + 1e-6);
        widest = std::max(widest, radius);
    }
    CHECK(widest == Approx(outer));
    CHECK(j["volume"]["sector"].get<double>() * 7.0 ==
          Approx(j["volume"]["part"].get<double>()).epsilon(1e-9));
}

TEST_CASE("a repeating sector whose copies do not make up the part is flagged, not sound",
          "[sector][cli]") {
    brepscope::cli::SectorOutcome o;
    o.plan = brepscope::analysis::SectorPlan{};
    o.plan->order = 2;
    o.sector = brepscope::analysis::Sector{};
    o.part_volume = 1.0;
    o.sector_volume = 0.5 * (1.0 + 1e-9);
    CHECK_FALSE(o.volume_mismatch());
    o.sector_volume = 0.476;  // 4.8 % short, as a KiCad crystal's sector was
    CHECK(o.volume_mismatch());
    o.sector_volume = std::nan("");  // unknown is not sound either
    CHECK(o.volume_mismatch());
    // A sector said not to repeat the part is not expected to make it up.
    o.sector_volume = 0.476;
    o.plan->not_repeating = "a keyway";
    CHECK_FALSE(o.volume_mismatch());
}
