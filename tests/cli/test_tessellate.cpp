// The `tessellate` command: a watertight mesh of a fixture written as glTF and as OBJ, with
// one face group per B-Rep face, and clear errors for bad arguments and bad input.

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/fixture_text.hpp"
#include "tessellate.hpp"

using namespace brepscope;
namespace fs = std::filesystem;

namespace {

fs::path fixture_file(const char* name) {
    return fs::path(BREPSCOPE_TEST_SOURCE_DIR) / "fixtures" / "step" / name;
}

int run(const std::vector<std::string>& words, std::string& out, std::string& err) {
    std::vector<std::string_view> args(words.begin(), words.end());
    std::ostringstream o, e;
    const int rc = cli::run_tessellate(args, o, e);
    out = o.str();
    err = e.str();
    return rc;
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "brepscope_cli_tessellate";
    fs::create_directories(dir);
    return dir / name;
}

}  // namespace

TEST_CASE("tessellate: a fixture as OBJ has one group per face and a watertight mesh") {
    const fs::path obj = scratch("holed_plate.obj");
    std::string out, err;
    REQUIRE(run({fixture_file("holed_plate_6.step").string(), "-o", obj.string()}, out, err) == 0);
    CHECK(out.find("watertight") != std::string::npos);
    CHECK(out.find("not watertight") == std::string::npos);
    std::ifstream f(obj);
    std::string line;
    std::size_t vertices = 0, triangles = 0;
    std::set<std::string> groups;
    while (std::getline(f, line)) {
        if (line.rfind("v ", 0) == 0)
            ++vertices;
        else if (line.rfind("f ", 0) == 0)
            ++triangles;
        else if (line.rfind("g ", 0) == 0)
            groups.insert(line);
    }
    // The plate: 2 caps, 4 sides and 6 hole walls.
    CHECK(groups.size() == 12);
    CHECK(vertices > 0);
    CHECK(triangles >= 12);
    CHECK(out.find(std::to_string(triangles) + " triangles") != std::string::npos);
}

TEST_CASE("tessellate: glTF binary output starts with the glTF header and its length") {
    const fs::path glb = scratch("sphere.glb");
    std::string out, err;
    REQUIRE(run({fixture_file("sphere.step").string(), "-o", glb.string()}, out, err) == 0);
    std::ifstream f(glb, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(f)),
                                  std::istreambuf_iterator<char>());
    REQUIRE(bytes.size() > 20);
    CHECK(std::string(bytes.data(), 4) == "glTF");
    std::uint32_t length = 0;
    for (int i = 0; i < 4; ++i)
        length |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    CHECK(length == bytes.size());
    CHECK(out.find("not watertight") == std::string::npos);
}

TEST_CASE("tessellate: bad arguments exit 2, unreadable input exits 1") {
    std::string out, err;
    CHECK(run({}, out, err) == 2);
    CHECK(run({fixture_file("cube.step").string()}, out, err) == 2);
    CHECK(err.find("-o") != std::string::npos);
    CHECK(run({fixture_file("cube.step").string(), "-o"}, out, err) == 2);
    CHECK(run({fixture_file("cube.step").string(), "-o", "mesh.stl"}, out, err) == 2);
    CHECK(err.find(".glb or .obj") != std::string::npos);
    CHECK(run({fixture_file("cube.step").string(), "--fast", "-o", "m.obj"}, out, err) == 2);
    CHECK(run({"/nonexistent/part.step", "-o", scratch("x.obj").string()}, out, err) == 1);
    CHECK(err.find("/nonexistent/part.step") != std::string::npos);
    CHECK(run({fixture_file("cube.step").string(), "-o", "/nonexistent/dir/m.obj"}, out, err) == 1);
    CHECK(err.find("cannot write") != std::string::npos);
}

namespace {

// The cube fixture placed twice, at x = 0 and x = 20, by a representation that maps its
// shape (the product's own shape definition left out, so that the assembly is the root).
std::string two_placed_cubes() {
    std::ifstream f(fixture_file("cube.step"));
    std::string text, line;
    while (std::getline(f, line)) {
        if (line.rfind("#327=", 0) == 0 || line == "END-ISO-10303-21;")
            continue;
        text += line + "\n";
    }
    text.erase(text.rfind("ENDSEC;"));
    text +=
        "#1990=CARTESIAN_POINT('',(0.,0.,0.));\n#1991=CARTESIAN_POINT('',(20.,0.,0.));\n"
        "#1992=DIRECTION('',(0.,0.,1.));\n#1993=DIRECTION('',(1.,0.,0.));\n"
        "#1994=AXIS2_PLACEMENT_3D('',#1990,#1992,#1993);\n"
        "#1995=AXIS2_PLACEMENT_3D('',#1991,#1992,#1993);\n"
        "#2000=REPRESENTATION_MAP(#1994,#317);\n#2001=MAPPED_ITEM('',#2000,#1994);\n"
        "#2002=MAPPED_ITEM('',#2000,#1995);\n"
        "#2003=SHAPE_REPRESENTATION('pair',(#1994,#2001,#2002),#5);\n"
        "ENDSEC;\nEND-ISO-10303-21;\n";
    return text;
}

// OBJ vertex positions.
std::vector<std::array<double, 3>> obj_vertices(const fs::path& obj) {
    std::ifstream f(obj);
    std::string line;
    std::vector<std::array<double, 3>> out;
    while (std::getline(f, line))
        if (line.rfind("v ", 0) == 0) {
            std::istringstream in(line.substr(2));
            std::array<double, 3> p{};
            in >> p[0] >> p[1] >> p[2];
            out.push_back(p);
        }
    return out;
}

}  // namespace

TEST_CASE("tessellate: an assembly writes every placed instance, --definitions each part once") {
    const fs::path step = scratch("two_cubes.step");
    {
        std::ofstream f(step);
        f << two_placed_cubes();
    }
    const fs::path obj = scratch("two_cubes.obj");
    std::string out, err;
    REQUIRE(run({step.string(), "-o", obj.string()}, out, err) == 0);
    INFO(out << err);
    CHECK(out.find("(watertight); 2 placed solids") != std::string::npos);
    const auto placed = obj_vertices(obj);
    REQUIRE(placed.size() == 16);
    std::size_t far = 0;
    for (const auto& p : placed)
        far += p[0] >= 20.0 - 1e-9 ? 1 : 0;  // the second cube spans x 20..30
    CHECK(far == 8);

    REQUIRE(run({step.string(), "-o", obj.string(), "--definitions"}, out, err) == 0);
    CHECK(out.find("1 solid definitions") != std::string::npos);
    const auto defined = obj_vertices(obj);
    REQUIRE(defined.size() == 8);
    for (const auto& p : defined)
        CHECK(p[0] <= 10.0 + 1e-9);
}

TEST_CASE("tessellate: a part none of whose faces could be triangulated is no watertight mesh") {
    // The torus fixture with its radii swapped: its one face's boundary lies off the surface.
    const fs::path step = scratch("torus_swapped.step");
    std::ofstream(step) << test_support::replaced(test_support::fixture_text("torus.step"),
                                                  "#20=TOROIDAL_SURFACE('',#19,20.,5.);",
                                                  "#20=TOROIDAL_SURFACE('',#19,5.,20.);");
    std::string out, err;
    CHECK(run({step.string(), "-o", scratch("torus_swapped.obj").string()}, out, err) == 3);
    CHECK(out.find("0 triangles") != std::string::npos);
    CHECK(out.find("an empty mesh") != std::string::npos);
    CHECK(out.find("watertight") == std::string::npos);
    CHECK(err.find("face 0 not triangulated") != std::string::npos);
}
