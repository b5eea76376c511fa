// Part 21 parse throughput (MB/s) per corpus file, on a ~100 MB synthetic file, and in
// aggregate, each against the physical floor measured in the same run: reading the file's
// bytes (open + read into a buffer, from the page cache). Prints a summary table with the
// ratio parse time / raw-read time.
//
//   brepscope_bench_part21 [google-benchmark flags]
//   BREPSCOPE_CORPUS_DIR=/path/to/step/files overrides ../shared/corpus/step;
//   BREPSCOPE_SYNTHETIC_MB=100 sets the synthetic file's size.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "brepscope/step/reader.hpp"
#include "summary_reporter.hpp"

namespace fs = std::filesystem;
using namespace brepscope::step;
namespace bench = brepscope::bench;

namespace {

// Reads the whole file with read(2) into `buffer`: what any reader must at least pay.
std::size_t raw_read(const fs::path& path, std::vector<char>& buffer) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0)
        return 0;
    std::size_t total = 0;
    for (;;) {
        if (buffer.size() - total < (1 << 16))
            buffer.resize(buffer.size() * 2 + (1 << 16));
        const ssize_t n = ::read(fd, buffer.data() + total, buffer.size() - total);
        if (n <= 0)
            break;
        total += static_cast<std::size_t>(n);
    }
    ::close(fd);
    return total;
}

// A deterministic synthetic part of about `target` bytes in the shape of real B-Rep
// exports: points, directions, placements, edges, loops, faces, B-spline surfaces with
// nested control-point lists, complex rational curves, names with escapes; CRLF line ends.
void write_synthetic(const fs::path& path, std::size_t target) {
    std::mt19937_64 rng(20240601);
    std::uniform_real_distribution<double> coord(-500.0, 500.0);
    std::uniform_int_distribution<int> digits(1, 16);
    std::string out =
        "ISO-10303-21;\r\nHEADER;\r\nFILE_DESCRIPTION(('synthetic brepscope benchmark part'),"
        "'2;1');\r\nFILE_NAME('synthetic.stp','2024-06-01T00:00:00',('brepscope'),(''),"
        "'bench','bench','');\r\nFILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));"
        "\r\nENDSEC;\r\nDATA;\r\n";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
        return;
    std::size_t written = 0;
    long id = 1;
    char num[64];
    auto real = [&]() {
        const double v = coord(rng);
        std::snprintf(num, sizeof num, "%.*G", digits(rng), v);
        std::string s = num;
        if (s.find('.') == std::string::npos) {
            const auto e = s.find('E');
            s.insert(e == std::string::npos ? s.size() : e, ".");
        }
        return s;
    };
    auto ref = [&](long back) { return "#" + std::to_string(std::max(1L, id - back)); };
    while (written + out.size() < target) {
        const long base = id;
        for (int k = 0; k < 8; ++k, ++id)
            out += "#" + std::to_string(id) + "=CARTESIAN_POINT('',(" + real() + "," + real() +
                   "," + real() + "));\r\n";
        out += "#" + std::to_string(id++) + "=DIRECTION('',(0.,0.,1.));\r\n";
        out += "#" + std::to_string(id++) + "=DIRECTION('',(1.,0.,0.));\r\n";
        out += "#" + std::to_string(id) + "=AXIS2_PLACEMENT_3D(''," + ref(10) + "," + ref(2) + "," +
               ref(1) + ");\r\n";
        ++id;
        out += "#" + std::to_string(id) + "=VERTEX_POINT(''," + ref(11) + ");\r\n";
        ++id;
        out += "#" + std::to_string(id) + "=EDGE_CURVE(''," + ref(1) + "," + ref(1) + "," + ref(3) +
               ",.T.);\r\n";
        ++id;
        out += "#" + std::to_string(id) + "=ORIENTED_EDGE('',*,*," + ref(1) + ",.F.);\r\n";
        ++id;
        out += "#" + std::to_string(id) + "=EDGE_LOOP('',(" + ref(1) + "," + ref(1) + "," + ref(1) +
               "));\r\n";
        ++id;
        out += "#" + std::to_string(id) + "=B_SPLINE_SURFACE_WITH_KNOTS('face " +
               std::to_string(base) + " \\X2\\00E9\\X0\\',3,3,((" + ref(20) + "," + ref(19) + "," +
               ref(18) + "," + ref(17) + "),(" + ref(16) + "," + ref(15) + "," + ref(14) + "," +
               ref(13) + ")),.UNSPECIFIED.,.F.,.F.,.F.,(4,4),(4,4),(0.,1.),(0.," + real() +
               "),.UNSPECIFIED.);\r\n";
        ++id;
        out += "#" + std::to_string(id) + "=(BOUNDED_CURVE()B_SPLINE_CURVE(2,(" + ref(21) + "," +
               ref(20) + "," + ref(19) +
               "),.UNSPECIFIED.,.F.,.F.)B_SPLINE_CURVE_WITH_KNOTS((3,3),(0.,1.),.UNSPECIFIED.)"
               "CURVE()GEOMETRIC_REPRESENTATION_ITEM()RATIONAL_B_SPLINE_CURVE((1.," +
               real() + ",1.))REPRESENTATION_ITEM(''));\r\n";
        ++id;
        out += "#" + std::to_string(id) + "=ADVANCED_FACE('',(" + ref(3) + ")," + ref(2) +
               ",.T.);\r\n";
        ++id;
        out += "#" + std::to_string(id) + "=MEASURE_REPRESENTATION_ITEM('length',LENGTH_MEASURE(" +
               real() + ")," + ref(1) + ");\r\n";
        ++id;
        if (out.size() > (1 << 20)) {
            written += std::fwrite(out.data(), 1, out.size(), f);
            out.clear();
        }
    }
    out += "ENDSEC;\r\nEND-ISO-10303-21;\r\n";
    std::fwrite(out.data(), 1, out.size(), f);
    std::fclose(f);
}

struct Input {
    std::string name;
    fs::path path;
    std::size_t bytes;
    bool corpus;
};

void bm_raw_read(benchmark::State& state, const Input& in) {
    std::vector<char> buffer(in.bytes + (1 << 16));
    std::size_t n = 0;
    for (auto _ : state) {
        n = raw_read(in.path, buffer);
        benchmark::DoNotOptimize(buffer.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void bm_parse(benchmark::State& state, const Input& in) {
    std::size_t entities = 0;
    for (auto _ : state) {
        ReadResult r = read_file(in.path);
        entities = r.entities.size();
        if (!r.diagnostics.empty())
            state.SkipWithError("diagnostics while parsing");
        benchmark::DoNotOptimize(entities);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * in.bytes));
    state.counters["entities"] = static_cast<double>(entities);
}

// The parser alone: the bytes are already in memory (no mapping, no page-cache faults).
void bm_parse_bytes(benchmark::State& state, const Input& in) {
    std::vector<char> buffer(in.bytes + (1 << 16));
    const std::size_t n = raw_read(in.path, buffer);
    const std::string_view bytes(buffer.data(), n);
    for (auto _ : state) {
        ReadResult r = read_part21(bytes);
        if (!r.diagnostics.empty())
            state.SkipWithError("diagnostics while parsing");
        benchmark::DoNotOptimize(r.entities.size());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<Input> inputs;
    std::error_code ec;
    for (const bench::InputFile& f : bench::step_files(bench::corpus_dir(BREPSCOPE_SOURCE_DIR)))
        inputs.push_back({f.name, f.path, f.bytes, true});
    if (inputs.empty())
        std::fprintf(stderr, "no corpus files: synthetic file only\n");
    // BREPSCOPE_SYNTHETIC_PATH keeps the synthetic file there (to profile or inspect it).
    const char* keep = std::getenv("BREPSCOPE_SYNTHETIC_PATH");
    const fs::path synthetic =
        keep ? fs::path(keep)
             : fs::temp_directory_path() /
                   ("brepscope_bench_synthetic_" + std::to_string(::getpid()) + ".stp");
    std::size_t synthetic_mb = 100;
    if (const char* env = std::getenv("BREPSCOPE_SYNTHETIC_MB"))
        synthetic_mb = std::strtoul(env, nullptr, 10);
    write_synthetic(synthetic, synthetic_mb << 20);
    inputs.push_back({"synthetic_" + std::to_string(synthetic_mb) + "MB.stp", synthetic,
                      static_cast<std::size_t>(fs::file_size(synthetic, ec)), false});

    for (const Input& in : inputs) {
        benchmark::RegisterBenchmark(("RawRead/" + in.name).c_str(), bm_raw_read, in)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("Parse/" + in.name).c_str(), bm_parse, in)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("ParseBytes/" + in.name).c_str(), bm_parse_bytes, in)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::Initialize(&argc, argv);
    bench::SummaryReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    if (!keep)
        fs::remove(synthetic, ec);

    std::printf("\n%-36s %8s %10s %11s %11s %10s %7s\n", "file", "MB", "raw MB/s", "file MB/s",
                "bytes MB/s", "bytes cpu", "ratio");
    double corpus_bytes = 0, corpus_raw = 0, corpus_parse = 0, corpus_in_memory = 0, corpus_cpu = 0;
    for (const Input& in : inputs) {
        const auto raw = reporter.seconds.find("RawRead/" + in.name);
        const auto parse = reporter.seconds.find("Parse/" + in.name);
        const auto memory = reporter.seconds.find("ParseBytes/" + in.name);
        if (raw == reporter.seconds.end() || parse == reporter.seconds.end() ||
            memory == reporter.seconds.end())
            continue;
        const double mb = static_cast<double>(in.bytes) / 1e6;
        const double cpu = reporter.cpu_seconds["ParseBytes/" + in.name];
        std::printf("%-36s %8.2f %10.0f %11.0f %11.0f %10.0f %7.1f\n", in.name.c_str(), mb,
                    mb / raw->second, mb / parse->second, mb / memory->second, mb / cpu,
                    parse->second / raw->second);
        if (in.corpus) {
            corpus_bytes += mb;
            corpus_raw += raw->second;
            corpus_parse += parse->second;
            corpus_in_memory += memory->second;
            corpus_cpu += cpu;
        }
    }
    if (corpus_parse > 0)
        std::printf("%-36s %8.2f %10.0f %11.0f %11.0f %10.0f %7.1f\n", "aggregate (corpus)",
                    corpus_bytes, corpus_bytes / corpus_raw, corpus_bytes / corpus_parse,
                    corpus_bytes / corpus_in_memory, corpus_bytes / corpus_cpu,
                    corpus_parse / corpus_raw);
    std::printf(
        "(MB = 10^6 bytes. raw: read(2) of the file into a buffer; file: read_file, i.e. mmap +\n"
        " parse + resolve; bytes: read_part21 on bytes already in memory, by wall time and by\n"
        " CPU time; ratio = file-parse time / raw-read time, same run.)\n");
    return 0;
}
