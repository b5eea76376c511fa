#include "replace_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace brepscope::step::detail {

void replace_file(const std::filesystem::path& path, std::string_view bytes) {
    static std::atomic<unsigned> written{0};
    std::filesystem::path tmp = path;
    tmp += ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(written++);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
        throw std::runtime_error("cannot open " + path.string() + " for writing");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    std::error_code ec;
    if (out)
        std::filesystem::rename(tmp, path, ec);
    if (!out || ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error("cannot write " + path.string());
    }
}

}  // namespace brepscope::step::detail
