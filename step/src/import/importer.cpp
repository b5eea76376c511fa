// The run of one Importer over a read file, and the entry points that read a file (STEP or
// native) and import it.

#include "importer.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "brepscope/kernel/native/native_file.hpp"
#include "brepscope/kernel/native/prefault.hpp"
#include "brepscope/step/mapped_file.hpp"
#include "brepscope/step/native_document.hpp"

namespace brepscope::step::import_detail {

void Importer::run() {
    collect_structure();
    finish_report();
    if (options_.entity_lines) {
        for (EntityIndex i = 0; i < t_.size(); ++i)
            if (used_[i])
                r_.entity_lines.emplace_back(t_[i].id(), t_[i].line());
        std::sort(r_.entity_lines.begin(), r_.entity_lines.end());
    }
}

}  // namespace brepscope::step::import_detail

namespace brepscope::step {

using import_detail::Importer;

ImportResult import_read_result(ReadResult&& read, std::string_view file_name,
                                const ImportOptions& options) {
    ImportResult r;
    r.file = std::string(file_name);
    r.source = r.file;
    r.pcurves_requested = options.attach_pcurves;
    for (const Diagnostic& d : read.diagnostics) {
        ImportDiagnostic id;
        id.kind = ImportDiagnosticKind::read_error;
        id.reader_kind = d.kind;
        id.severity = d.severity;
        id.file = d.file.empty() ? r.file : d.file;
        id.line = d.line;
        id.column = d.column;
        id.step_id = d.entity;
        id.message = d.message;
        r.diagnostics.push_back(std::move(id));
    }
    r.suppressed_diagnostics = read.suppressed_diagnostics;
    r.header = std::move(read.header);
    if (!r.header.schemas.empty())
        r.schema = r.header.schemas.front().name;
    r.entity_count = read.entities.size();
    const auto t0 = std::chrono::steady_clock::now();
    {
        Importer imp(read.entities, r.file, options, r);
        imp.run();
    }
    r.import_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

ImportResult import_part21(std::string_view bytes, std::string_view file_name,
                           const ImportOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    ReadResult read = read_part21(bytes, file_name, options.read);
    const double rs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ImportResult r = import_read_result(std::move(read), file_name, options);
    r.read_seconds = rs;
    return r;
}

namespace {

// Below this a native file is read into memory with one read; at and above it the file
// is mapped with its pages populated at once. In a process that reads one file (every
// command) a big file's read pays for faulting in a fresh buffer and for the copy, about
// as much as the decoding; mapping a small one costs more than reading it. (Loading the
// same big file again and again in one process favours the read, whose buffer malloc
// then reuses: bench/README, "brepscope's own file".)
constexpr std::uintmax_t kMapNativeFrom = std::uintmax_t{256} << 10;

// A native file's bytes: mapped, or read into a buffer that is not zeroed first (the read
// writes every byte) and is backed by pages in one call.
struct NativeBytes {
    std::optional<MappedFile> mapped;
    std::unique_ptr<char[]> data;
    std::size_t size = 0;
    std::string_view view() const {
        return mapped ? mapped->bytes() : std::string_view(data.get(), size);
    }
};

// The whole file into `out` when it starts with the native magic; false when it does not,
// or cannot be read (read_file then says why). A short read leaves a truncated file, which
// the reader reports as such.
bool read_if_native(const std::filesystem::path& path, NativeBytes& out) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f)
        return false;
    char head[sizeof(native::kMagic)];
    if (std::fread(head, 1, sizeof head, f) != sizeof head ||
        !native::is_native(std::string_view(head, sizeof head))) {
        std::fclose(f);
        return false;
    }
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size >= kMapNativeFrom) {
        std::fclose(f);
        out.mapped.emplace(path);  // a failure leaves no bytes: refused as a truncated file
        return true;
    }
    const std::size_t n =
        ec ? sizeof head : static_cast<std::size_t>(std::max<std::uintmax_t>(size, sizeof head));
    out.data.reset(new char[n]);
    native::prefault_for_writing(out.data.get(), n);
    std::memcpy(out.data.get(), head, sizeof head);
    out.size = sizeof head + std::fread(out.data.get() + sizeof head, 1, n - sizeof head, f);
    std::fclose(f);
    return true;
}

}  // namespace

ImportResult import_file(const std::filesystem::path& path, const ImportOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    // A pipe or a device can be read once only: all of it into memory, then told apart by
    // its first bytes (reading the head first would lose it for the STEP reader).
    std::optional<MappedFile> stream;
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        stream.emplace(path);
        if (stream->ok() && native::is_native(stream->bytes()))
            return read_native(stream->bytes(), path.string(), options);
    } else if (NativeBytes bytes; read_if_native(path, bytes)) {
        return read_native(bytes.view(), path.string(), options);
    }
    ReadResult read =
        stream ? read_file(*stream, path, options.read) : read_file(path, options.read);
    const double rs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ImportResult r = import_read_result(std::move(read), path.string(), options);
    r.read_seconds = rs;
    return r;
}

}  // namespace brepscope::step
