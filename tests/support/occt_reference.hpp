#pragma once
// ../shared/corpus/reference-occt.jsonl as the corpus tests read it: per file, whether
// Open CASCADE read it, and per solid its counts and measures.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace brepscope::test_support {

struct OcctSolid {
    long faces = 0, edges = 0, seams = 0, vertices = 0;
    double area = 0.0, volume = 0.0;
};
struct OcctFile {
    std::string file;  ///< relative to the corpus folder, e.g. "step/as1-oc-214.stp"
    bool ok = false;
    std::vector<OcctSolid> solids;
    std::vector<double> bbox;  ///< xmin, ymin, zmin, xmax, ymax, zmax of the file; empty if absent
};

/// The number after `"key":` in a flat JSON object's text, NaN when absent.
inline double json_number_after(const std::string& s, const std::string& key) {
    const std::size_t k = s.find("\"" + key + "\":");
    if (k == std::string::npos)
        return std::nan("");
    return std::strtod(s.c_str() + k + key.size() + 3, nullptr);
}

inline std::vector<OcctFile> read_occt_reference(const std::filesystem::path& p) {
    const auto count = [](const std::string& obj, const char* key) {
        const double v = json_number_after(obj, key);
        return std::isnan(v) ? -1L : static_cast<long>(v);
    };
    std::vector<OcctFile> out;
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) {
        OcctFile f;
        const std::size_t a = line.find("\"file\": \"") + 9;
        f.file = line.substr(a, line.find('"', a) - a);
        f.ok = line.find("\"occt_ok\": true") != std::string::npos;
        if (const std::size_t b = line.find("\"bbox\": ["); b != std::string::npos) {
            const char* c = line.c_str() + b + 9;
            for (int k = 0; k < 6; ++k) {
                char* end = nullptr;
                f.bbox.push_back(std::strtod(c, &end));
                c = end + 1;  // past the comma
            }
        }
        std::size_t pos = line.find("\"per_solid\": [");
        while (pos != std::string::npos) {
            pos = line.find('{', pos);
            if (pos == std::string::npos)
                break;
            const std::size_t end = line.find('}', pos);
            const std::string obj = line.substr(pos, end - pos);
            f.solids.push_back({count(obj, "faces"), count(obj, "edges"), count(obj, "seam_edges"),
                                count(obj, "vertices"), json_number_after(obj, "area"),
                                json_number_after(obj, "volume")});
            pos = end;
        }
        out.push_back(std::move(f));
    }
    return out;
}

}  // namespace brepscope::test_support
