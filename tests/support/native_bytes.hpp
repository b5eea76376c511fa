#pragma once
// Byte-level access to a native file's header and directory, from the layout that
// docs/native-format.md gives: tests and the fuzz target alter a section's content and
// recompute the checksums, so that the checks behind the checksums are reached.

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "brepscope/kernel/native/crc32c.hpp"
#include "brepscope/kernel/native/native_file.hpp"

namespace brepscope::test_support {

inline std::uint32_t get_u32(std::string_view b, std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}
inline std::uint64_t get_u64(std::string_view b, std::size_t at) {
    std::uint64_t v;
    std::memcpy(&v, b.data() + at, 8);
    return v;
}
inline void put_u32(std::string& b, std::size_t at, std::uint32_t v) {
    std::memcpy(b.data() + at, &v, 4);
}
inline void put_u64(std::string& b, std::size_t at, std::uint64_t v) {
    std::memcpy(b.data() + at, &v, 8);
}

/// Recomputes every checksum the header and directory hold, skipping directory entries
/// that lie outside the bytes. Does nothing to bytes shorter than a header.
inline void reseal(std::string& b) {
    using native::kDirectoryEntryBytes;
    using native::kHeaderBytes;
    if (b.size() < kHeaderBytes) {
        return;
    }
    const std::uint64_t count = get_u32(b, 12);
    const std::uint64_t fits = (b.size() - kHeaderBytes) / kDirectoryEntryBytes;
    const std::uint64_t entries = count < fits ? count : fits;
    for (std::uint64_t i = 0; i < entries; ++i) {
        const std::size_t entry = kHeaderBytes + i * kDirectoryEntryBytes;
        const std::uint64_t offset = get_u64(b, entry + 8), length = get_u64(b, entry + 16);
        if (offset <= b.size() && length <= b.size() - offset) {
            put_u32(b, entry + 24, native::crc32c(std::string_view(b).substr(offset, length)));
        }
    }
    put_u32(
        b, 32,
        native::crc32c(std::string_view(b).substr(kHeaderBytes, entries * kDirectoryEntryBytes)));
    put_u32(b, 36, native::crc32c(std::string_view(b).substr(0, kHeaderBytes - 4)));
}

/// (offset, length) of a section, read from the directory.
inline std::optional<std::pair<std::uint64_t, std::uint64_t>> section_at(std::string_view b,
                                                                         std::string_view tag) {
    using native::kDirectoryEntryBytes;
    using native::kHeaderBytes;
    if (b.size() < kHeaderBytes) {
        return std::nullopt;
    }
    const std::uint64_t count = get_u32(b, 12);
    for (std::uint64_t i = 0;
         i < count && kHeaderBytes + (i + 1) * kDirectoryEntryBytes <= b.size(); ++i) {
        const std::size_t entry = kHeaderBytes + i * kDirectoryEntryBytes;
        if (b.substr(entry, 4) == tag) {
            return std::pair{get_u64(b, entry + 8), get_u64(b, entry + 16)};
        }
    }
    return std::nullopt;
}

}  // namespace brepscope::test_support
