#include "brepscope/step/mapped_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace brepscope::step {

MappedFile::MappedFile(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error_ = "cannot open '" + path.string() + "': " + std::strerror(errno);
        return;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        error_ = "cannot stat '" + path.string() + "': " + std::strerror(errno);
        ::close(fd);
        return;
    }
    if (S_ISDIR(st.st_mode)) {
        error_ = "'" + path.string() + "' is a directory";
        ::close(fd);
        return;
    }
    if (S_ISREG(st.st_mode) && st.st_size > 0) {
        void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ,
                         MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (p != MAP_FAILED) {
            ::madvise(p, static_cast<std::size_t>(st.st_size), MADV_SEQUENTIAL);
            data_ = static_cast<const char*>(p);
            size_ = static_cast<std::size_t>(st.st_size);
            mapped_ = true;
            ::close(fd);
            return;
        }
    }
    // Not mappable (pipe, device, empty or special file): read it.
    char chunk[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            error_ = "cannot read '" + path.string() + "': " + std::strerror(errno);
            break;
        }
        if (n == 0)
            break;
        buffer_.append(chunk, static_cast<std::size_t>(n));
    }
    ::close(fd);
    data_ = buffer_.data();
    size_ = buffer_.size();
}

MappedFile::~MappedFile() {
    if (mapped_)
        ::munmap(const_cast<char*>(data_), size_);
}

}  // namespace brepscope::step
