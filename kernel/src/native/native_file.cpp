#include "brepscope/kernel/native/native_file.hpp"

#include <algorithm>
#include <cstring>

#include "brepscope/kernel/native/crc32c.hpp"

namespace brepscope::native {

namespace {

// Header layout (little-endian):
//   0  magic[8]
//   8  u16 major, u16 minor
//  12  u32 section count
//  16  u64 file length
//  24  u64 directory offset (40)
//  32  u32 CRC-32C of the directory
//  36  u32 CRC-32C of bytes 0..35
// Directory entry (32 bytes): tag[4], u32 zero, u64 offset, u64 length, u32 CRC-32C,
// u32 zero.
constexpr std::size_t kAlignment = 8;

bool valid_tag(std::string_view tag) {
    return tag.size() == 4 && std::all_of(tag.begin(), tag.end(), [](char c) {
               return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
           });
}

std::uint64_t padded(std::uint64_t n) {
    return (n + kAlignment - 1) / kAlignment * kAlignment;
}

std::string printable(std::string_view tag) {
    std::string s;
    for (const char c : tag) {
        if (c >= 0x20 && c < 0x7f) {
            s += c;
        } else {
            s += '?';
        }
    }
    return s;
}

}  // namespace

bool is_native(std::string_view bytes) {
    return bytes.size() >= sizeof(kMagic) && std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) == 0;
}

void FileWriter::add(std::string_view tag, std::string payload) {
    if (!valid_tag(tag)) {
        throw std::invalid_argument("native section tag '" + std::string(tag) +
                                    "' is not four upper-case letters or digits");
    }
    for (const auto& [t, p] : sections_) {
        if (t == tag) {
            throw std::invalid_argument("native section '" + std::string(tag) + "' added twice");
        }
    }
    sections_.emplace_back(std::string(tag), std::move(payload));
}

std::string FileWriter::finish() const {
    SectionWriter directory;
    std::uint64_t at = padded(kHeaderBytes + kDirectoryEntryBytes * sections_.size());
    for (const auto& [tag, payload] : sections_) {
        for (const char c : tag) {
            directory.u8(static_cast<std::uint8_t>(c));
        }
        directory.u32(0);
        directory.u64(at);
        directory.u64(payload.size());
        directory.u32(crc32c(payload));
        directory.u32(0);
        at = padded(at + payload.size());
    }
    SectionWriter head;
    for (const char c : kMagic) {
        head.u8(static_cast<std::uint8_t>(c));
    }
    head.u32(static_cast<std::uint32_t>(kMajorVersion) |
             (static_cast<std::uint32_t>(kMinorVersion) << 16));
    head.u32(static_cast<std::uint32_t>(sections_.size()));
    head.u64(at);
    head.u64(kHeaderBytes);
    head.u32(crc32c(directory.bytes()));
    head.u32(crc32c(head.bytes()));
    std::string out = std::move(head).take();
    out += directory.bytes();
    out.reserve(at);
    for (const auto& [tag, payload] : sections_) {
        out.resize(padded(out.size()), '\0');
        out += payload;
    }
    out.resize(padded(out.size()), '\0');
    return out;
}

FileReader::FileReader(std::string_view bytes) : bytes_(bytes) {
    if (bytes.size() < sizeof(kMagic) || !is_native(bytes)) {
        throw FormatError("header", 0, "not a brepscope native file (no magic)");
    }
    if (bytes.size() < kHeaderBytes) {
        throw FormatError(
            "header", bytes.size(),
            "the file ends inside its " + std::to_string(kHeaderBytes) + "-byte header");
    }
    SectionReader head("header", bytes.substr(0, kHeaderBytes), 0);
    head.u64();  // magic, checked above
    const std::uint32_t version = head.u32();
    major_ = static_cast<std::uint16_t>(version & 0xFFFFu);
    minor_ = static_cast<std::uint16_t>(version >> 16);
    const std::uint32_t count = head.u32();
    const std::uint64_t length = head.u64();
    const std::uint64_t directory_at = head.u64();
    const std::uint32_t directory_crc = head.u32();
    const std::uint32_t header_crc = head.u32();
    if (header_crc != crc32c(bytes.substr(0, kHeaderBytes - 4))) {
        throw FormatError("header", kHeaderBytes - 4, "header checksum mismatch");
    }
    if (major_ > kMajorVersion) {
        throw FormatError("header", 8,
                          "format version " + std::to_string(major_) + "." +
                              std::to_string(minor_) + " is newer than this reader (" +
                              std::to_string(kMajorVersion) + "." + std::to_string(kMinorVersion) +
                              "): read it with a newer brepscope");
    }
    if (major_ == 0) {
        throw FormatError("header", 8, "format version 0 does not exist");
    }
    if (length != bytes.size()) {
        throw FormatError("header", 16,
                          "the header says " + std::to_string(length) + " bytes, the file has " +
                              std::to_string(bytes.size()) +
                              (length > bytes.size() ? " (truncated)" : ""));
    }
    if (directory_at != kHeaderBytes ||
        count > (bytes.size() - kHeaderBytes) / kDirectoryEntryBytes) {
        throw FormatError("header", 12,
                          "a directory of " + std::to_string(count) + " sections at byte " +
                              std::to_string(directory_at) + " does not fit in the file");
    }
    const std::string_view dir = bytes.substr(kHeaderBytes, kDirectoryEntryBytes * count);
    if (crc32c(dir) != directory_crc) {
        throw FormatError("directory", kHeaderBytes, "directory checksum mismatch");
    }
    SectionReader d("directory", dir, kHeaderBytes);
    std::uint64_t next_free = kHeaderBytes + dir.size();
    for (std::uint32_t i = 0; i < count; ++i) {
        const std::uint64_t entry_at = d.offset();
        SectionEntry e;
        for (int k = 0; k < 4; ++k) {
            e.tag += static_cast<char>(d.u8());
        }
        d.u32();
        e.offset = d.u64();
        e.length = d.u64();
        e.crc = d.u32();
        d.u32();
        if (!valid_tag(e.tag)) {
            throw FormatError("directory", entry_at,
                              "section tag '" + printable(e.tag) + "' is not four letters");
        }
        if (has(e.tag)) {
            throw FormatError("directory", entry_at, "section " + e.tag + " listed twice");
        }
        if (e.offset < next_free || e.offset > bytes.size() || e.length > bytes.size() - e.offset) {
            throw FormatError(e.tag, e.offset,
                              "section of " + std::to_string(e.length) + " bytes at byte " +
                                  std::to_string(e.offset) +
                                  " overlaps another or runs past the end of the " +
                                  std::to_string(bytes.size()) + "-byte file");
        }
        if (crc32c(bytes.substr(e.offset, e.length)) != e.crc) {
            throw FormatError(e.tag, e.offset, "section checksum mismatch");
        }
        next_free = e.offset + e.length;
        sections_.push_back(std::move(e));
    }
}

bool FileReader::has(std::string_view tag) const {
    return std::any_of(sections_.begin(), sections_.end(),
                       [&](const SectionEntry& e) { return e.tag == tag; });
}

SectionReader FileReader::section(std::string_view tag) const {
    for (const SectionEntry& e : sections_) {
        if (e.tag == tag) {
            return SectionReader(e.tag, bytes_.substr(e.offset, e.length), e.offset);
        }
    }
    throw FormatError(std::string(tag), bytes_.size(),
                      "the file has no " + std::string(tag) + " section");
}

std::string_view FileReader::payload(std::string_view tag) const {
    for (const SectionEntry& e : sections_) {
        if (e.tag == tag) {
            return bytes_.substr(e.offset, e.length);
        }
    }
    throw FormatError(std::string(tag), bytes_.size(),
                      "the file has no " + std::string(tag) + " section");
}

}  // namespace brepscope::native
