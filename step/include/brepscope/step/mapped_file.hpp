#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace brepscope::step {

/// A read-only view of a whole file: memory-mapped when it is a regular file, else read into
/// memory (pipes, devices). Never throws; check ok() and error().
class MappedFile {
  public:
    explicit MappedFile(const std::filesystem::path& path);
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile();

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    std::string_view bytes() const { return {data_, size_}; }

  private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    bool mapped_ = false;
    std::string buffer_;  // used when the file cannot be mapped
    std::string error_;
};

}  // namespace brepscope::step
