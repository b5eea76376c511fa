#include <catch2/catch.hpp>

#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "brepscope/analysis/measures/measures.hpp"
#include "measures_support.hpp"

using namespace brepscope;
using namespace brepscope::topology;
using namespace brepscope::analysis::measures;
using namespace measures_test;

namespace {

// A minimal JSON reader for the glTF header (objects, arrays, numbers, strings, literals).
struct Json {
    enum class Kind { null, number, string, array, object, boolean } kind = Kind::null;
    double number = 0.0;
    std::string string;
    std::vector<Json> array;
    std::map<std::string, Json> object;
    const Json& operator[](const std::string& k) const { return object.at(k); }
    const Json& operator[](std::size_t i) const { return array.at(i); }
};

struct Parser {
    const std::string& s;
    std::size_t i = 0;
    void ws() {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) {
            ++i;
        }
    }
    Json value() {
        ws();
        Json j;
        if (s[i] == '{') {
            j.kind = Json::Kind::object;
            ++i;
            ws();
            if (s[i] == '}') {
                ++i;
                return j;
            }
            for (;;) {
                ws();
                const std::string key = value().string;
                ws();
                REQUIRE(s[i] == ':');
                ++i;
                j.object[key] = value();
                ws();
                if (s[i++] == '}') {
                    return j;
                }
            }
        }
        if (s[i] == '[') {
            j.kind = Json::Kind::array;
            ++i;
            ws();
            if (s[i] == ']') {
                ++i;
                return j;
            }
            for (;;) {
                j.array.push_back(value());
                ws();
                if (s[i++] == ']') {
                    return j;
                }
            }
        }
        if (s[i] == '"') {
            j.kind = Json::Kind::string;
            const std::size_t end = s.find('"', i + 1);
            j.string = s.substr(i + 1, end - i - 1);
            i = end + 1;
            return j;
        }
        if (s.compare(i, 4, "true") == 0 || s.compare(i, 5, "false") == 0) {
            j.kind = Json::Kind::boolean;
            i += s[i] == 't' ? 4 : 5;
            return j;
        }
        j.kind = Json::Kind::number;
        std::size_t used = 0;
        j.number = std::stod(s.substr(i, 32), &used);
        i += used;
        return j;
    }
};

std::uint32_t u32(const std::vector<std::uint8_t>& b, std::size_t at) {
    return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
           (static_cast<std::uint32_t>(b[at + 2]) << 16) |
           (static_cast<std::uint32_t>(b[at + 3]) << 24);
}

std::vector<std::pair<const char*, Model>> parts() {
    std::vector<std::pair<const char*, Model>> out;
    auto add = [&](const char* name, auto build) {
        Model m;
        build(m);
        out.emplace_back(name, std::move(m));
    };
    add("box", [](Model& m) { make_box(m, random_frame(1), 1, 2, 3); });
    add("cylinder", [](Model& m) { make_cylinder(m, random_frame(2), 1, 2); });
    add("seamless cylinder", [](Model& m) { make_seamless_cylinder(m, random_frame(3), 1, 2); });
    add("cone", [](Model& m) { make_cone(m, random_frame(4), 1, 0, 2); });
    add("frustum", [](Model& m) { make_cone(m, random_frame(5), 2, 0.5, 1); });
    add("sphere", [](Model& m) { make_sphere(m, random_frame(6), 1.5); });
    add("sphere without pole edges", [](Model& m) {
        BuildOptions o;
        o.degenerate_pole_edges = false;
        make_sphere(m, random_frame(7), 1.5, o);
    });
    add("sphere without pole edges, p-curves on one side", [](Model& m) {
        // Regression: the builder writes both seam uses at the same u; the pole jumps are
        // resolved by orientation, not taken from a collapsed polygon.
        BuildOptions o;
        o.degenerate_pole_edges = false;
        make_sphere(m, random_frame(5), 1.3, o);
    });
    add("torus", [](Model& m) { make_torus(m, random_frame(8), 3, 1); });
    add("plate with holes", [](Model& m) { make_two_hole_plate(m, random_frame(9)); });
    add("L-bracket", [](Model& m) { make_l_bracket(m, random_frame(10), 2, 2, 1, 1); });
    add("spherical cap", [](Model& m) { make_spherical_cap(m, random_frame(11), 2, 0.8); });
    add("slot", [](Model& m) { make_slot(m, random_frame(12)); });
    return out;
}

}  // namespace

TEST_CASE("tessellations of closed solids are watertight and consistently oriented") {
    for (const auto& [name, m] : parts()) {
        const Mesh mesh = tessellate(m, Tolerance());
        INFO(name << ": " << mesh.triangles.size() << " triangles");
        CHECK(mesh.failed_faces.empty());
        const MeshEdgeUse use = mesh_edge_use(mesh);
        CHECK(use.used_once == 0);
        CHECK(use.used_more == 0);
        CHECK(use.same_direction == 0);
        CHECK(use.watertight());
        // Every face got triangles.
        std::set<FaceId> seen(mesh.triangle_faces.begin(), mesh.triangle_faces.end());
        CHECK(seen.size() ==
              static_cast<std::size_t>(std::distance(m.faces().begin(), m.faces().end())));
        // Without p-curves too (projected boundaries).
        const Mesh bare = tessellate(without_pcurves(m), Tolerance());
        CHECK(mesh_edge_use(bare).watertight());
    }
}

TEST_CASE("mesh volume converges to the exact volume, triangles lie within the deviation") {
    Model m;
    const double r = 1.5;
    make_sphere(m, Frame(), r);
    double prev = 1.0;
    for (const double dev : {0.01, 0.001}) {
        TessellationOptions o;
        o.chordal_deviation = dev;
        const Mesh mesh = tessellate(m, Tolerance(), o);
        double vol = 0.0;
        double worst = 0.0;
        for (const auto& t : mesh.triangles) {
            const Point3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]],
                         &c = mesh.positions[t[2]];
            vol += a.dot(b.cross(c)) / 6.0;
            worst = std::max(worst, std::abs(((a + b + c) / 3.0).norm() - r));
        }
        const double err =
            std::abs(vol - 4.0 / 3.0 * kPi * r * r * r) / (4.0 / 3.0 * kPi * r * r * r);
        INFO("deviation " << dev << ": mesh volume error " << err << ", worst centroid sag "
                          << worst);
        CHECK(vol > 0.0);  // outward orientation
        CHECK(worst <= dev * 1.01);
        CHECK(err < prev);
        prev = err;
    }
}

TEST_CASE("tessellation output is deterministic, OBJ and glb byte-identical") {
    Model m;
    make_two_hole_plate(m, random_frame(3));
    const Mesh a = tessellate(m, Tolerance());
    const Mesh b = tessellate(m, Tolerance());
    std::ostringstream oa, ob;
    write_obj(oa, a);
    write_obj(ob, b);
    CHECK(oa.str() == ob.str());
    CHECK(glb_bytes(a) == glb_bytes(b));
    // A copy of the model (different addresses) gives the same bytes.
    const Model copy = m;
    CHECK(glb_bytes(tessellate(copy, Tolerance())) == glb_bytes(a));
}

TEST_CASE("OBJ: vertices, face groups, 1-based triangles") {
    Model m;
    make_box(m, Frame(), 1, 1, 1);
    const Mesh mesh = tessellate(m, Tolerance());
    std::ostringstream os;
    write_obj(os, mesh);
    std::istringstream is(os.str());
    std::string line;
    std::size_t v = 0, f = 0, g = 0;
    while (std::getline(is, line)) {
        if (line.rfind("v ", 0) == 0) {
            ++v;
        } else if (line.rfind("f ", 0) == 0) {
            ++f;
            std::istringstream ls(line.substr(2));
            std::size_t i = 0, j = 0, k = 0;
            ls >> i >> j >> k;
            CHECK(i >= 1);
            CHECK(k <= mesh.positions.size());
        } else if (line.rfind("g face_", 0) == 0) {
            ++g;
        }
    }
    CHECK(v == 8);
    CHECK(f == 12);
    CHECK(g == 6);
}

TEST_CASE("glb: structure parsed back reproduces the mesh") {
    Model m;
    make_cylinder(m, Frame(), 1, 2);
    const Mesh mesh = tessellate(m, Tolerance());
    const std::vector<std::uint8_t> glb = glb_bytes(mesh);
    REQUIRE(glb.size() > 28);
    CHECK(u32(glb, 0) == 0x46546C67U);
    CHECK(u32(glb, 4) == 2U);
    CHECK(u32(glb, 8) == glb.size());
    const std::uint32_t json_len = u32(glb, 12);
    CHECK(u32(glb, 16) == 0x4E4F534AU);
    CHECK(json_len % 4 == 0);
    const std::string text(glb.begin() + 20, glb.begin() + 20 + json_len);
    Parser p{text};
    const Json j = p.value();
    const std::size_t bin_at = 20 + json_len;
    const std::uint32_t bin_len = u32(glb, bin_at);
    CHECK(u32(glb, bin_at + 4) == 0x004E4942U);
    CHECK(bin_at + 8 + bin_len == glb.size());
    CHECK(j["asset"]["version"].string == "2.0");
    CHECK(static_cast<std::uint32_t>(j["buffers"][0]["byteLength"].number) <= bin_len);
    const Json& pos = j["accessors"][0];
    CHECK(static_cast<std::size_t>(pos["count"].number) == mesh.positions.size());
    CHECK(pos["type"].string == "VEC3");
    const auto& prims = j["meshes"][0]["primitives"].array;
    CHECK(prims.size() == 3);  // one per face
    const std::uint8_t* bin = glb.data() + bin_at + 8;
    const std::size_t idx_view = static_cast<std::size_t>(j["bufferViews"][1]["byteOffset"].number);
    std::vector<std::array<std::uint32_t, 3>> tris;
    std::vector<FaceId> faces;
    for (const Json& pr : prims) {
        CHECK(pr["attributes"]["POSITION"].number == 0);
        CHECK(pr["mode"].number == 4);
        const Json& acc = j["accessors"][static_cast<std::size_t>(pr["indices"].number)];
        const std::size_t off = idx_view + static_cast<std::size_t>(acc["byteOffset"].number);
        const auto count = static_cast<std::size_t>(acc["count"].number);
        CHECK(count % 3 == 0);
        for (std::size_t i = 0; i < count; i += 3) {
            std::array<std::uint32_t, 3> t{};
            for (std::size_t k = 0; k < 3; ++k) {
                std::uint32_t v = 0;
                std::memcpy(&v, bin + off + 4 * (i + k), 4);
                t[k] = v;
            }
            tris.push_back(t);
            faces.push_back(FaceId(static_cast<std::uint32_t>(pr["extras"]["face_id"].number)));
        }
    }
    CHECK(tris == mesh.triangles);
    CHECK(faces == mesh.triangle_faces);
    // Positions round-trip as float32 and lie within min/max.
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        float xyz[3];
        std::memcpy(xyz, bin + 12 * i, 12);
        for (std::size_t k = 0; k < 3; ++k) {
            CHECK(xyz[k] == static_cast<float>(mesh.positions[i][static_cast<Eigen::Index>(k)]));
            CHECK(xyz[k] >= static_cast<float>(pos["min"][k].number));
            CHECK(xyz[k] <= static_cast<float>(pos["max"][k].number));
        }
    }
}

TEST_CASE("face domains: outer loops counter-clockwise about the face normal") {
    for (const auto& [name, m] : parts()) {
        const ModelSampling smp = sample_edges(m, Tolerance());
        for (const FaceId f : m.faces()) {
            const FaceDomain d = face_domain(m, f, smp, Tolerance());
            INFO(name << " face " << f.value() << ": " << d.problem);
            REQUIRE(d.ok());
            double total = 0.0;
            for (const DomainLoop& l : d.loops) {
                total += l.signed_area;
            }
            // Net (u, v) area carries the face sense.
            CHECK((total > 0.0) == m.face(f).same_sense);
        }
    }
}
