#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brepscope/kernel/native/format_error.hpp"
#include "brepscope/kernel/native/section_io.hpp"

namespace brepscope::native {

// The container of a brepscope native file (docs/native-format.md): a 40-byte header, a
// directory of sections, then the sections, each 8-byte aligned, with its length and a
// CRC-32C. What the sections hold is the business of their writers (the model codec, the
// STEP document); the container only frames and checks them.

/// The first eight bytes: non-ASCII first byte, the name, CR LF, EOF, LF (as PNG's
/// signature: a text-mode transfer or a truncation to 7 bits is seen at once).
inline constexpr char kMagic[8] = {'\x89', 'B', 'S', 'M', '\r', '\n', '\x1a', '\n'};
/// The format version this build writes. A reader reads every major version up to its own
/// (older files stay readable) and refuses newer majors; minors add sections that older
/// readers skip.
inline constexpr std::uint16_t kMajorVersion = 1;
inline constexpr std::uint16_t kMinorVersion = 1;
inline constexpr std::size_t kHeaderBytes = 40;
inline constexpr std::size_t kDirectoryEntryBytes = 32;
/// The conventional file extension.
inline constexpr std::string_view kExtension = ".bsm";

/// Whether bytes start with the native file's magic.
bool is_native(std::string_view bytes);

/// A section's four-letter tag, e.g. "VERT".
using Tag = std::string;

/// Collects sections and lays out the file.
class FileWriter {
  public:
    /// Adds a section (a tag of four printable ASCII letters, unique in the file).
    void add(std::string_view tag, std::string payload);
    /// The whole file: header, directory, sections in the order added.
    std::string finish() const;

  private:
    std::vector<std::pair<Tag, std::string>> sections_;
};

/// One section as found in the directory.
struct SectionEntry {
    Tag tag;
    std::uint64_t offset = 0;
    std::uint64_t length = 0;
    std::uint32_t crc = 0;
};

/// Checks a file's header, directory and every section's bounds and checksum before any
/// section is handed out. Throws FormatError ("header", "directory" or the section's tag,
/// and the offset) on a bad magic, a newer major version, a truncated file, overlapping or
/// out-of-range sections, a duplicated tag or a checksum mismatch. The bytes must outlive
/// the reader.
class FileReader {
  public:
    explicit FileReader(std::string_view bytes);

    std::uint16_t major_version() const { return major_; }
    std::uint16_t minor_version() const { return minor_; }
    const std::vector<SectionEntry>& sections() const { return sections_; }
    bool has(std::string_view tag) const;
    /// A reader over the section's payload; FormatError when the file has no such section.
    SectionReader section(std::string_view tag) const;
    /// The section's payload bytes (checked); FormatError when there is no such section.
    std::string_view payload(std::string_view tag) const;

  private:
    std::string_view bytes_;
    std::uint16_t major_ = 0, minor_ = 0;
    std::vector<SectionEntry> sections_;
};

}  // namespace brepscope::native
