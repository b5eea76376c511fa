#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "brepscope/step/diagnostic.hpp"
#include "brepscope/step/entity_table.hpp"
#include "brepscope/step/header.hpp"

namespace brepscope::step {

/// Limits that keep hostile input bounded in memory and time.
struct ReadOptions {
    /// Deepest `(` nesting accepted; real files use fewer than 10 levels.
    std::size_t max_nesting_depth = 1024;
    /// Longest keyword (entity or type name); the longest EXPRESS names are under 100.
    std::size_t max_keyword_length = 1024;
    /// Diagnostics kept; later ones are only counted (ReadResult::suppressed_diagnostics).
    std::size_t max_diagnostics = 1000;
};

/// Everything read from an exchange structure, plus what went wrong. Whatever could be read
/// is kept: one bad entity is reported and marked malformed, and parsing goes on.
struct ReadResult {
    Header header;
    EntityTable entities;
    std::vector<Diagnostic> diagnostics;  ///< in the order found
    std::size_t suppressed_diagnostics = 0;
    std::size_t bytes = 0;  ///< size of the input

    std::size_t error_count() const;
    bool has_errors() const { return error_count() != 0 || suppressed_diagnostics != 0; }
    /// Throws ReadError carrying the diagnostics if any of them is an error.
    void throw_if_errors() const;
};

/// An exception carrying a read's structured diagnostics.
class ReadError : public std::runtime_error {
  public:
    explicit ReadError(std::vector<Diagnostic> diagnostics);
    std::vector<Diagnostic> diagnostics;
};

/// Reads an ISO 10303-21 file (memory-mapped). I/O failures are an io_error diagnostic.
ReadResult read_file(const std::filesystem::path& path, const ReadOptions& options = {});

class MappedFile;
/// read_file on a file already opened as `file` (a pipe can be read only once): its bytes,
/// or its failure as an io_error diagnostic naming `path`.
ReadResult read_file(const MappedFile& file, const std::filesystem::path& path,
                     const ReadOptions& options = {});

/// Reads an exchange structure held in memory; `file_name` only labels diagnostics.
ReadResult read_part21(std::string_view bytes, std::string_view file_name = {},
                       const ReadOptions& options = {});

}  // namespace brepscope::step
