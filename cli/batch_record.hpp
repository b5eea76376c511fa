// One file's line in a batch's results, and the summary of many.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "json.hpp"
#include "worker_pool.hpp"

namespace brepscope::cli {

/// A record's status: how the file's analysis ended.
/// ok, incomplete, read_with_errors, unreadable: as analyze's exit codes 0, 3, 4, 1 say;
/// timeout, crashed, out_of_memory, failed: the worker did not finish (a kill at the
/// timeout, a signal, the memory limit, anything else), so only the status is known.
std::string_view status_of_exit_code(int code);
/// Whether the status says the worker did not finish (timeout, crashed, out_of_memory, failed).
bool worker_failed(std::string_view status);
/// The exit code a status counts as in the batch's own (the worst decides).
int exit_code_of_status(std::string_view status);

/// One file's record from `analyze --json`'s object and exit code: the info summary (schema,
/// unit, tolerance, counts, diagnostics by severity) and, per solid, its counts, area and
/// volume (null where unknown), C, log10 C, verdict, and the symmetry's group and pattern
/// orders and area fractions, each solid saying whether its answers are complete. Keys in
/// the order docs/json.md lists: the file and how it ended first, then what analyze found,
/// each part's keys in analyze's own order.
Json file_record(std::string_view path, const Json& analyze, int exit_code);

/// The record of a file whose worker did not finish.
Json failed_record(std::string_view path, std::string_view status, std::string_view message);

/// A worker's outcome as the file's record: its own line when it wrote one, else what the
/// way it ended says (timeout, crashed, failed), with the run's seconds, CPU seconds and
/// peak memory added. The limits it ran under go into the messages.
Json outcome_record(std::string_view path, const WorkerOutcome& w, double timeout_seconds,
                    std::size_t max_memory_mb);

/// A record as its line in the results file (json_text, without the newline).
std::string record_line(const Json& record);

/// The command line of one file's worker (`worker batch-worker FILE [options]`).
std::vector<std::string> worker_argv(const std::string& worker, const std::string& path,
                                     const std::optional<std::string>& element_size,
                                     const std::optional<std::string>& axis,
                                     std::size_t max_memory_mb);

/// The end-of-run summary of all records (sorted by path): counts by status, solids by
/// verdict band, the slowest files.
std::string batch_summary_text(const std::vector<Json>& records, double wall_seconds);

/// A histogram of log10 C over every solid with a C, as SVG text (deterministic).
std::string log10_c_histogram_svg(const std::vector<Json>& records, std::string_view title);

}  // namespace brepscope::cli
