#pragma once

#include <filesystem>
#include <string_view>

namespace brepscope::step::detail {

/// Writes `bytes` as the file `path`: into a file beside it, then renamed over it. A reader
/// never sees the file half written, and one that has the old file mapped keeps it whole
/// (truncating a mapped file in place faults its reader). Throws std::runtime_error naming
/// the path when it cannot be written.
void replace_file(const std::filesystem::path& path, std::string_view bytes);

}  // namespace brepscope::step::detail
