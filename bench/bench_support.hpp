// What several benchmark programs share: the corpus file list and the parts generated at
// run time (until the fixtures library provides them).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "brepscope/kernel/topology/builders.hpp"

namespace brepscope::bench {

/// The folder of real STEP files: BREPSCOPE_CORPUS_DIR, else ../shared/corpus/step next to
/// the source tree (`source_dir` is the project root).
inline std::filesystem::path corpus_dir(const std::filesystem::path& source_dir) {
    if (const char* env = std::getenv("BREPSCOPE_CORPUS_DIR"))
        return env;
    return (source_dir / ".." / "shared" / "corpus" / "step").lexically_normal();
}

struct InputFile {
    std::string name;  ///< file name, the row label
    std::filesystem::path path;
    std::size_t bytes = 0;
};

/// The STEP files (.stp / .step, any case) of `dir`, sorted by name; empty (with a message on
/// stderr) when the folder is absent.
inline std::vector<InputFile> step_files(const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    std::vector<InputFile> files;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        std::fprintf(stderr, "corpus %s not found: no corpus files\n", dir.c_str());
        return files;
    }
    for (const auto& e : fs::directory_iterator(dir)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (e.is_regular_file() && (ext == ".stp" || ext == ".step"))
            files.push_back(
                {e.path().filename().string(), e.path(), static_cast<std::size_t>(e.file_size())});
    }
    std::sort(files.begin(), files.end(),
              [](const InputFile& a, const InputFile& b) { return a.name < b.name; });
    return files;
}

/// A plate with `holes` through holes of radius 1 on a square grid of pitch 4 (the last row
/// may be short), thickness 2: an extrusion of one outer rectangle and `holes` circles, so
/// 6 + holes faces.
inline topology::SolidId hole_plate(topology::Model& m, int holes) {
    using topology::ProfileLoop;
    constexpr double pitch = 4.0, radius = 1.0, thickness = 2.0;
    const int cols =
        std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(holes)))));
    const int rows = std::max(1, (holes + cols - 1) / cols);
    std::vector<ProfileLoop> loops;
    loops.push_back({topology::line_from({0, 0}), topology::line_from({cols * pitch, 0}),
                     topology::line_from({cols * pitch, rows * pitch}),
                     topology::line_from({0, rows * pitch})});
    for (int i = 0; i < holes; ++i) {
        const Point2 c((i % cols + 0.5) * pitch, (i / cols + 0.5) * pitch);
        loops.push_back({topology::arc_from(c + Point2(radius, 0), c)});
    }
    return topology::make_extrusion(m, Frame(), loops, thickness);
}

}  // namespace brepscope::bench
