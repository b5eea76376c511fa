// What several benchmark programs share: where the corpus is, its STEP files, the median.
#pragma once

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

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

/// The median of `v` (the mean of the middle two for an even count); NaN when empty.
inline double median(std::vector<double> v) {
    if (v.empty())
        return std::nan("");
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace brepscope::bench
