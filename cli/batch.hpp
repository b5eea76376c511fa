#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace brepscope::cli {

/// `brepscope batch DIR|@LIST|FILE... -o RESULTS.jsonl [--jobs N] [--shard I/N]
/// [--timeout S] [--max-memory MB] [--resume] [--element-size S|auto] [--axis A|auto]
/// [--histogram OUT.svg]`.
struct BatchOptions {
    std::vector<std::string> inputs;
    std::string output;
    unsigned jobs = 0;  ///< 0: one per core
    std::size_t shard = 1, shards = 1;
    double timeout_seconds = 300.0;  ///< 0: none
    std::size_t max_memory_mb = 0;   ///< 0: none
    bool resume = false;
    std::optional<std::string> element_size;  ///< as given; nullopt or "auto": analyze's default
    std::optional<std::string> axis;          ///< as given; nullopt: analyze's default (z)
    std::string histogram;                    ///< empty: beside the output, .svg
    /// The program run as each file's worker (`batch-worker`); empty: this executable.
    std::string worker;
    bool progress_bar = false;  ///< redraw one line (a terminal) instead of periodic lines
};

/// Parses batch's arguments; on a usage error writes it to `err` and returns nullopt.
std::optional<BatchOptions> parse_batch_args(std::span<const std::string_view> args,
                                             std::ostream& err);

/// The files a batch runs over: every .step / .stp / .p21 / .bsm under each directory
/// (recursively), each line of an @LIST file, each file named; sorted by path, each once,
/// then the shard's share (every shards-th from shard − 1). Unreadable inputs are reported
/// to `err` and make it return false.
bool batch_files(const BatchOptions& o, std::vector<std::string>& files, std::ostream& err);

/// Runs the batch: one worker process per file, one JSON line per file in the output
/// (sorted by path when it ends), a summary on `out`, progress on `err`. Exit code: the
/// worst per-file code as for analyze, a worker that timed out, crashed, ran out of memory
/// or failed counting as unreadable (1); 2 on usage errors.
int run_batch(const BatchOptions& o, std::ostream& out, std::ostream& err);
int run_batch(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

/// `brepscope batch-worker FILE [--element-size S] [--axis A] [--max-memory MB]`: one file's
/// record (one JSON line, without the timings the batch adds), under an address-space limit
/// of MB when given. Not for direct use.
int run_batch_worker(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brepscope::cli
