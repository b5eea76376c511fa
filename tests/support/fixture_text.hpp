#pragma once
// A fixture's STEP text and one-line edits of it: the hand-made mutants the tests of bad
// input are built from.

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "support/corpus.hpp"

namespace brepscope::test_support {

/// The text of fixtures/step/`name`.
inline std::string fixture_text(std::string_view name) {
    const auto path = source_dir() / "fixtures" / "step" / std::string(name);
    std::ifstream in(path, std::ios::binary);
    REQUIRE(in);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// `text` with its first `from` replaced by `to` (which must be there).
inline std::string replaced(std::string text, std::string_view from, std::string_view to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    return text;
}

}  // namespace brepscope::test_support
