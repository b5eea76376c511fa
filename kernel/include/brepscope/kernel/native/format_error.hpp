#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace brepscope::native {

/// Why a native file could not be read: the section (its four-letter tag, or "header" /
/// "directory") and the byte offset in the file where reading stopped.
class FormatError : public std::runtime_error {
  public:
    FormatError(std::string section, std::uint64_t offset, const std::string& message)
        : std::runtime_error(section + " at byte " + std::to_string(offset) + ": " + message),
          section_(std::move(section)),
          offset_(offset),
          message_(message) {}
    const std::string& section() const { return section_; }
    std::uint64_t offset() const { return offset_; }
    /// The message without the location.
    const std::string& message() const { return message_; }

  private:
    std::string section_;
    std::uint64_t offset_;
    std::string message_;
};

}  // namespace brepscope::native
