#include "brepscope/analysis/measures/mesh_io.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace brepscope::analysis::measures {

namespace {

// glTF 2.0 constants (the specification's enumerations).
constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kGlbVersion = 2;
constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr int kComponentFloat = 5126;
constexpr int kComponentUnsignedInt = 5125;
constexpr int kTargetArrayBuffer = 34962;
constexpr int kTargetElementArrayBuffer = 34963;
constexpr int kModeTriangles = 4;

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        out.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xffU));
    }
}

void put_f32(std::vector<std::uint8_t>& out, float f) {
    std::uint32_t v = 0;
    static_assert(sizeof v == sizeof f);
    std::memcpy(&v, &f, sizeof v);
    put_u32(out, v);
}

struct Run {
    topology::FaceId face;
    std::size_t first = 0, count = 0;  // triangles
};

std::vector<Run> face_runs(const Mesh& mesh) {
    std::vector<Run> runs;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const topology::FaceId f =
            i < mesh.triangle_faces.size() ? mesh.triangle_faces[i] : topology::FaceId();
        if (runs.empty() || runs.back().face != f) {
            runs.push_back({f, i, 0});
        }
        ++runs.back().count;
    }
    return runs;
}

std::string face_label(topology::FaceId f) {
    return f.valid() ? std::to_string(f.value()) : std::string("-1");
}

}  // namespace

void write_obj(std::ostream& out, const Mesh& mesh) {
    out << "# brepscope tessellation: " << mesh.positions.size() << " vertices, "
        << mesh.triangles.size() << " triangles\n";
    for (const Point3& p : mesh.positions) {
        out << "v " << format("%.17g", p.x()) << ' ' << format("%.17g", p.y()) << ' '
            << format("%.17g", p.z()) << '\n';
    }
    for (const Run& r : face_runs(mesh)) {
        out << "g face_" << face_label(r.face) << '\n';
        for (std::size_t i = r.first; i < r.first + r.count; ++i) {
            const auto& t = mesh.triangles[i];
            out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
        }
    }
}

std::vector<std::uint8_t> glb_bytes(const Mesh& mesh) {
    std::vector<std::uint8_t> bin;
    float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                   std::numeric_limits<float>::max()};
    float hi[3] = {std::numeric_limits<float>::lowest(), std::numeric_limits<float>::lowest(),
                   std::numeric_limits<float>::lowest()};
    for (const Point3& p : mesh.positions) {
        for (int k = 0; k < 3; ++k) {
            const auto f = static_cast<float>(p[k]);
            put_f32(bin, f);
            lo[k] = std::min(lo[k], f);
            hi[k] = std::max(hi[k], f);
        }
    }
    const std::size_t positions_bytes = bin.size();
    for (const auto& t : mesh.triangles) {
        for (const std::uint32_t v : t) {
            put_u32(bin, v);
        }
    }
    const std::size_t indices_bytes = bin.size() - positions_bytes;
    const std::vector<Run> runs = face_runs(mesh);

    std::string json = R"({"asset":{"version":"2.0","generator":"brepscope"},"scene":0,)";
    if (runs.empty()) {
        json += R"("scenes":[{}]})";
    } else {
        json += R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"meshes":[{"primitives":[)";
        for (std::size_t i = 0; i < runs.size(); ++i) {
            json += i ? "," : "";
            json += R"({"attributes":{"POSITION":0},"indices":)" + std::to_string(i + 1) +
                    R"(,"mode":)" + std::to_string(kModeTriangles) + R"(,"extras":{"face_id":)" +
                    face_label(runs[i].face) + "}}";
        }
        json += R"(]}],"accessors":[{"bufferView":0,"componentType":)" +
                std::to_string(kComponentFloat) + R"(,"count":)" +
                std::to_string(mesh.positions.size()) + R"(,"type":"VEC3","min":[)";
        for (int k = 0; k < 3; ++k) {
            json += (k ? "," : "") + format("%.9g", static_cast<double>(lo[k]));
        }
        json += R"(],"max":[)";
        for (int k = 0; k < 3; ++k) {
            json += (k ? "," : "") + format("%.9g", static_cast<double>(hi[k]));
        }
        json += "]}";
        for (const Run& r : runs) {
            json += R"(,{"bufferView":1,"byteOffset":)" + std::to_string(r.first * 12) +
                    R"(,"componentType":)" + std::to_string(kComponentUnsignedInt) +
                    R"(,"count":)" + std::to_string(r.count * 3) + R"(,"type":"SCALAR"})";
        }
        json += R"(],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" +
                std::to_string(positions_bytes) + R"(,"target":)" +
                std::to_string(kTargetArrayBuffer) + R"(},{"buffer":0,"byteOffset":)" +
                std::to_string(positions_bytes) + R"(,"byteLength":)" +
                std::to_string(indices_bytes) + R"(,"target":)" +
                std::to_string(kTargetElementArrayBuffer) + R"(}],"buffers":[{"byteLength":)" +
                std::to_string(bin.size()) + "}]}";
    }
    while (json.size() % 4 != 0) {
        json += ' ';
    }
    while (bin.size() % 4 != 0) {
        bin.push_back(0);
    }
    std::vector<std::uint8_t> out;
    const std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
    put_u32(out, kGlbMagic);
    put_u32(out, kGlbVersion);
    put_u32(out, static_cast<std::uint32_t>(total));
    put_u32(out, static_cast<std::uint32_t>(json.size()));
    put_u32(out, kChunkJson);
    out.insert(out.end(), json.begin(), json.end());
    if (!bin.empty()) {
        put_u32(out, static_cast<std::uint32_t>(bin.size()));
        put_u32(out, kChunkBin);
        out.insert(out.end(), bin.begin(), bin.end());
    }
    return out;
}

void write_glb(std::ostream& out, const Mesh& mesh) {
    const std::vector<std::uint8_t> bytes = glb_bytes(mesh);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

}  // namespace brepscope::analysis::measures
