#pragma once
// Where the tests find the shared corpus: `../shared/corpus` beside the project's source
// folder. Tests that use it skip (saying so) when it is absent, so CI without the corpus
// stays green; the data is never copied into the project.

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace brepscope::test_support {

/// The project's source folder: BREPSCOPE_SOURCE_DIR (CTest sets it) or, when the test
/// executable runs by hand, the folder it was configured from.
inline std::filesystem::path source_dir() {
    if (const char* src = std::getenv("BREPSCOPE_SOURCE_DIR"))
        return src;
#ifdef BREPSCOPE_TEST_SOURCE_DIR
    return BREPSCOPE_TEST_SOURCE_DIR;
#else
    return ".";
#endif
}

/// `../shared/corpus` (with reference-occt.jsonl and step/), if present.
inline std::optional<std::filesystem::path> corpus_root() {
    const auto dir = (source_dir() / ".." / "shared" / "corpus").lexically_normal();
    std::error_code ec;
    if (std::filesystem::is_directory(dir / "step", ec))
        return dir;
    return std::nullopt;
}

/// `../shared/corpus/step`, if present.
inline std::optional<std::filesystem::path> corpus_step_dir() {
    if (const auto root = corpus_root())
        return *root / "step";
    return std::nullopt;
}

/// The STEP files of a folder (.stp / .step, any case), sorted by name so every test walks
/// them in the same order.
inline std::vector<std::filesystem::path> step_files_in(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (e.is_regular_file() && (ext == ".stp" || ext == ".step"))
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

/// The corpus STEP files, sorted; empty when the corpus is absent.
inline std::vector<std::filesystem::path> corpus_step_files() {
    if (const auto dir = corpus_step_dir())
        return step_files_in(*dir);
    return {};
}

}  // namespace brepscope::test_support
