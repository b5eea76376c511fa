#pragma once

// Shared helpers for the STEP reader tests.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brepscope/step/reader.hpp"
#include "support/corpus.hpp"

namespace step_test {

using namespace brepscope::step;

/// A minimal valid header: six lines, so the first DATA line is line 8.
inline constexpr std::string_view kHeader =
    "ISO-10303-21;\n"
    "HEADER;\n"
    "FILE_DESCRIPTION(('test'),'2;1');\n"
    "FILE_NAME('t.stp','2024-01-01T00:00:00',('me'),('us'),'pre','sys','');\n"
    "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\n"
    "ENDSEC;\n"
    "DATA;\n";
inline constexpr std::uint64_t kFirstDataLine = 8;

/// `body` (entity lines) wrapped in kHeader and the closing lines.
inline std::string wrap(std::string_view body) {
    return std::string(kHeader) + std::string(body) + "ENDSEC;\nEND-ISO-10303-21;\n";
}

inline ReadResult read_body(std::string_view body, const ReadOptions& options = {}) {
    return read_part21(wrap(body), "test.stp", options);
}

/// The corpus folder `../shared/corpus/step` next to the project, if present.
inline std::optional<std::filesystem::path> corpus_dir() {
    return brepscope::test_support::corpus_step_dir();
}

inline std::vector<std::filesystem::path> corpus_files(const std::filesystem::path& dir) {
    return brepscope::test_support::step_files_in(dir);
}

/// All diagnostics, one per line, for failure messages.
inline std::string dump(const ReadResult& r) {
    std::string s;
    for (const Diagnostic& d : r.diagnostics)
        s += to_string(d) + " [" + std::string(to_string(d.kind)) + "]\n";
    return s;
}

inline std::size_t count_kind(const ReadResult& r, DiagnosticKind k) {
    std::size_t n = 0;
    for (const Diagnostic& d : r.diagnostics)
        n += d.kind == k;
    return n;
}

}  // namespace step_test
