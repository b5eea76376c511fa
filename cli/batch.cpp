#include "batch.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <new>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include "analyze.hpp"
#include "batch_record.hpp"
#include "brepscope/kernel/native/native_file.hpp"
#include "import_report.hpp"
#include "json.hpp"
#include "symmetry.hpp"
#include "text.hpp"
#include "worker_pool.hpp"

namespace brepscope::cli {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kUsage =
    "usage: brepscope batch DIR|@LIST|FILE... -o RESULTS.jsonl [--jobs N] [--shard I/N]\n"
    "         [--timeout S] [--max-memory MB] [--resume] [--element-size S|auto]\n"
    "         [--axis ox,oy,oz,dx,dy,dz|auto] [--histogram OUT.svg]\n";

// STEP files and brepscope's native files.
bool model_extension(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e == ".step" || e == ".stp" || e == ".p21" || e == native::kExtension;
}

// The test-only fault hook: BREPSCOPE_BATCH_FAULT="crash:NAME;hang:NAME;alloc:NAME" makes
// the worker of a file whose path contains NAME crash, hang or allocate without bound, so
// that the batch's isolation of each can be tested on any input.
void test_fault(std::string_view path) {
    const char* spec = std::getenv("BREPSCOPE_BATCH_FAULT");
    if (spec == nullptr)
        return;
    std::string_view s(spec);
    while (!s.empty()) {
        const auto end = s.find(';');
        const std::string_view item = s.substr(0, end);
        s = end == std::string_view::npos ? std::string_view() : s.substr(end + 1);
        const auto colon = item.find(':');
        if (colon == std::string_view::npos || colon + 1 >= item.size())
            continue;
        const std::string_view what = item.substr(0, colon), name = item.substr(colon + 1);
        if (path.find(name) == std::string_view::npos)
            continue;
        if (what == "crash")
            std::abort();
        if (what == "hang")
            for (;;)
                std::this_thread::sleep_for(std::chrono::seconds(1));
        if (what == "alloc") {
            std::vector<std::unique_ptr<char[]>> hog;  // address space, not pages touched
            for (;;)
                hog.emplace_back(new char[std::size_t{64} << 20]);
        }
    }
}

// A results file as it stands: each line that is a record (a run killed mid-write can
// leave a partial last line, which is dropped), by path, the last one for a path kept.
// Its keys stay in the order read: the sorted file writes the record again as it was.
std::map<std::string, Json> read_records(const std::string& path) {
    std::map<std::string, Json> out;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        Json r = Json::parse(line, nullptr, false);
        if (r.is_discarded() || !r.is_object() || !r.contains("path") || !r["path"].is_string())
            continue;
        std::string key = r["path"].get<std::string>();
        out[key] = std::move(r);
    }
    return out;
}

std::string duration_text(double s) {
    const long t = std::lround(s);
    char buf[32];
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
    else if (t >= 60)
        std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%lds", t);
    return buf;
}

// Files done out of total, rate, time left and failures: one line redrawn on a terminal,
// else a line every 10 s and one at the end.
class Progress {
  public:
    Progress(std::size_t total, bool bar, std::ostream& err)
        : total_(total), bar_(bar), err_(err) {}

    void update(std::size_t done, std::size_t failed, bool last) {
        const auto now = std::chrono::steady_clock::now();
        if (!last && !bar_ && now - printed_ < std::chrono::seconds(10))
            return;
        printed_ = now;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
        char line[256];
        std::string eta =
            rate > 0.0 ? duration_text(static_cast<double>(total_ - done) / rate) : "?";
        if (bar_) {
            constexpr int kWidth = 30;
            const int filled = total_ ? static_cast<int>(kWidth * static_cast<double>(done) /
                                                         static_cast<double>(total_))
                                      : kWidth;
            std::snprintf(line, sizeof line,
                          "\r[%-*s] %zu/%zu files, %.1f files/s, ETA %s, %zu failed ", kWidth,
                          std::string(static_cast<std::size_t>(filled), '#').c_str(), done, total_,
                          rate, eta.c_str(), failed);
            err_ << line << (last ? "\n" : "") << std::flush;
        } else {
            std::snprintf(line, sizeof line,
                          "batch: %zu/%zu files, %.1f files/s, ETA %s, %zu failed\n", done, total_,
                          rate, eta.c_str(), failed);
            err_ << line << std::flush;
        }
    }

  private:
    std::size_t total_;
    bool bar_;
    std::ostream& err_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point printed_ = start_;
};

}  // namespace

std::optional<BatchOptions> parse_batch_args(std::span<const std::string_view> args,
                                             std::ostream& err) {
    BatchOptions o;
    const auto usage = [&](const std::string& why) {
        err << "brepscope batch: " << why << "\n" << kUsage;
        return std::nullopt;
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        const bool has_value = i + 1 < args.size();
        const std::string_view v = has_value ? args[i + 1] : std::string_view();
        if (a == "--resume") {
            o.resume = true;
            continue;
        }
        if (a == "-o" || a == "--output" || a == "--jobs" || a == "--shard" || a == "--timeout" ||
            a == "--max-memory" || a == "--element-size" || a == "--axis" || a == "--histogram") {
            if (!has_value)
                return usage(std::string(a) + " needs a value");
            ++i;
        }
        if (a == "-o" || a == "--output") {
            o.output = std::string(v);
        } else if (a == "--jobs") {
            if (!parse_exact(v, o.jobs))
                return usage("--jobs needs a whole number (0: one per core)");
        } else if (a == "--shard") {
            const auto slash = v.find('/');
            if (slash == std::string_view::npos || !parse_exact(v.substr(0, slash), o.shard) ||
                !parse_exact(v.substr(slash + 1), o.shards) || o.shards == 0 || o.shard == 0 ||
                o.shard > o.shards)
                return usage("--shard needs I/N with 1 <= I <= N, not '" + std::string(v) + "'");
        } else if (a == "--timeout") {
            if (!parse_exact(v, o.timeout_seconds) || !std::isfinite(o.timeout_seconds) ||
                o.timeout_seconds < 0.0)
                return usage("--timeout needs seconds (0: none)");
        } else if (a == "--max-memory") {
            if (!parse_exact(v, o.max_memory_mb))
                return usage("--max-memory needs megabytes (0: none)");
        } else if (a == "--element-size") {
            double s = 0.0;
            if (v != "auto" && !parse_positive(v, s))
                return usage("--element-size needs a positive number or auto, not '" +
                             std::string(v) + "'");
            if (v != "auto")
                o.element_size = std::string(v);
        } else if (a == "--axis") {
            std::optional<Axis> axis;
            if (!parse_axis_arg(v, axis))
                return usage("--axis needs ox,oy,oz,dx,dy,dz, x, y, z or auto");
            o.axis = std::string(v);
        } else if (a == "--histogram") {
            o.histogram = std::string(v);
        } else if (!a.empty() && a[0] == '-') {
            return usage("unknown option '" + std::string(a) + "'");
        } else {
            o.inputs.emplace_back(a);
        }
    }
    if (o.inputs.empty())
        return usage("no input (a directory, @LIST or files)");
    if (o.output.empty())
        return usage("-o RESULTS.jsonl is required");
    return o;
}

bool batch_files(const BatchOptions& o, std::vector<std::string>& files, std::ostream& err) {
    std::set<std::string> all;
    bool ok = true;
    for (const std::string& in : o.inputs) {
        std::error_code ec;
        if (!in.empty() && in[0] == '@') {
            std::ifstream list(in.substr(1));
            if (!list) {
                err << "brepscope batch: cannot read the list '" << in.substr(1) << "'\n";
                ok = false;
                continue;
            }
            for (std::string line; std::getline(list, line);) {
                line = trimmed(line);
                if (!line.empty() && line[0] != '#')
                    all.insert(line);
            }
        } else if (fs::is_directory(in, ec)) {
            fs::recursive_directory_iterator it(in, fs::directory_options::skip_permission_denied,
                                                ec),
                end;
            for (; !ec && it != end; it.increment(ec))
                if (it->is_regular_file(ec) && model_extension(it->path()))
                    all.insert(it->path().string());
            if (ec) {
                err << "brepscope batch: cannot list '" << in << "': " << ec.message() << "\n";
                ok = false;
            }
        } else if (fs::exists(in, ec)) {
            all.insert(in);
        } else {
            err << "brepscope batch: no such file or directory '" << in << "'\n";
            ok = false;
        }
    }
    files.clear();
    std::size_t k = 0;
    for (const std::string& f : all) {
        if (k % o.shards == o.shard - 1)
            files.push_back(f);
        ++k;
    }
    return ok;
}

int run_batch(const BatchOptions& o, std::ostream& out, std::ostream& err) {
    std::vector<std::string> files;
    if (!batch_files(o, files, err))
        return kExitUsage;
    const auto t0 = std::chrono::steady_clock::now();
    std::map<std::string, Json> records =
        o.resume ? read_records(o.output) : std::map<std::string, Json>{};
    std::vector<std::string> todo;
    for (const std::string& f : files)
        if (!records.count(f))
            todo.push_back(f);
    if (o.resume)
        err << "batch: " << files.size() - todo.size() << " of " << files.size()
            << " files already in " << o.output << "\n";
    // Each record is appended as it comes (a killed run keeps what it finished), and the
    // file is rewritten sorted at the end.
    {
        bool partial_line = false;  // a killed run's last line, cut short
        if (o.resume) {
            std::ifstream in(o.output, std::ios::binary | std::ios::ate);
            if (in && in.tellg() > 0) {
                in.seekg(-1, std::ios::end);
                partial_line = in.get() != '\n';
            }
        }
        std::ofstream log(o.output, o.resume ? std::ios::app : std::ios::trunc);
        if (partial_line)
            log << "\n";
        if (!log) {
            err << "brepscope batch: cannot write '" << o.output << "'\n";
            return kExitUnreadable;
        }
        const std::string worker = o.worker.empty() ? own_executable() : o.worker;
        WorkerLimits limits;
        limits.jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
        limits.timeout_seconds = o.timeout_seconds;
        Progress progress(todo.size(), o.progress_bar, err);
        std::size_t done = 0, failed = 0;
        run_workers(
            todo.size(),
            [&](std::size_t i) {
                return worker_argv(worker, todo[i], o.element_size, o.axis, o.max_memory_mb);
            },
            limits,
            [&](const WorkerOutcome& w) {
                Json rec = outcome_record(todo[w.task], w, o.timeout_seconds, o.max_memory_mb);
                log << record_line(rec) << "\n" << std::flush;
                ++done;
                failed += worker_failed(rec.value("status", "")) ? 1 : 0;
                records[todo[w.task]] = rec;
                progress.update(done, failed, false);
            });
        progress.update(done, failed, true);
        if (!log) {
            err << "brepscope batch: cannot write '" << o.output << "'\n";
            return kExitUnreadable;
        }
    }
    std::vector<Json> sorted;
    sorted.reserve(records.size());
    for (auto& [path, rec] : records)  // std::map: by path
        sorted.push_back(std::move(rec));
    {
        const std::string tmp = o.output + ".sorting";
        std::ofstream f(tmp, std::ios::trunc);
        for (const Json& r : sorted)
            f << record_line(r) << "\n";
        f.flush();
        std::error_code ec;
        if (!f || (f.close(), fs::rename(tmp, o.output, ec), ec)) {
            err << "brepscope batch: cannot write '" << o.output << "'\n";
            return kExitUnreadable;
        }
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out << batch_summary_text(sorted, wall);
    std::string svg_path = o.histogram;
    if (svg_path.empty()) {
        fs::path p(o.output);
        p.replace_extension(".svg");
        svg_path = p.string();
    }
    {
        std::ofstream svg(svg_path, std::ios::trunc);
        svg << log10_c_histogram_svg(sorted,
                                     "log10 C over " + fs::path(o.output).filename().string());
        if (svg)
            out << "  histogram of log10 C: " << svg_path << "\n";
        else
            err << "brepscope batch: cannot write '" << svg_path << "'\n";
    }
    out << "  results: " << o.output << "\n";
    // The files of this run decide (a resumed file may hold others, another shard's).
    const std::set<std::string> mine(files.begin(), files.end());
    int rc = 0;
    for (const Json& r : sorted)
        if (mine.count(r.value("path", "")))
            rc = worse_exit_code(rc, exit_code_of_status(r.value("status", "failed")));
    return rc;
}

int run_batch(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    auto o = parse_batch_args(args, err);
    if (!o)
        return kExitUsage;
    o->progress_bar = &err == &std::cerr && ::isatty(STDERR_FILENO);
    return run_batch(*o, out, err);
}

int run_batch_worker(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    if (args.empty()) {
        err << "usage: brepscope batch-worker FILE [--element-size S] [--axis A] [--max-memory "
               "MB]\n";
        return kExitUsage;
    }
    const std::string path(args[0]);
    std::vector<std::string_view> analyze_args{args[0], "--json", "--threads", "1"};
    for (std::size_t i = 1; i < args.size(); ++i) {
        if (args[i] == "--max-memory" && i + 1 < args.size()) {
            // The limit is the worker's own address space, set before it reads anything.
            std::size_t mb = 0;
            if (!parse_exact(args[i + 1], mb)) {
                err << "brepscope batch-worker: --max-memory needs megabytes\n";
                return kExitUsage;
            }
            const rlim_t bytes = static_cast<rlim_t>(mb) << 20;
            const rlimit limit{bytes, bytes};
            ::setrlimit(RLIMIT_AS, &limit);
            ++i;
            continue;
        }
        analyze_args.push_back(args[i]);
    }
    try {
        test_fault(path);
        const auto options = parse_complexity_args(analyze_args, "analyze", err);
        if (!options)
            return kExitUsage;
        std::ostringstream json_out, json_err;
        const int rc = run_analyze_files(*options, json_out, json_err);
        const Json analyzed = Json::parse(json_out.str(), nullptr, false);
        if (analyzed.is_discarded()) {
            out << record_line(
                       failed_record(path, "failed", "analyze printed no JSON: " + json_err.str()))
                << "\n";
            return kExitUnreadable;
        }
        out << record_line(file_record(path, analyzed, rc)) << "\n";
        return rc;
    } catch (const std::bad_alloc&) {
        out << record_line(failed_record(path, "out_of_memory", "ran out of memory")) << "\n";
    } catch (const std::exception& e) {
        out << record_line(failed_record(path, "failed", std::string("error: ") + e.what()))
            << "\n";
    }
    return kExitUnreadable;
}

}  // namespace brepscope::cli
