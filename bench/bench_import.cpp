// STEP import throughput (parse + mapping to the kernel B-Rep): MB/s and faces/s per corpus
// file and on generated parts written by step::write, with a summary table (per file, median
// file, aggregate), and the same parts loaded from brepscope's native file.
//
//   brepscope_bench_import [google-benchmark flags]
//   BREPSCOPE_CORPUS_DIR=/path/to/step/files overrides ../shared/corpus/step.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "brepscope/fixtures/families.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/import.hpp"
#include "brepscope/step/native_document.hpp"
#include "summary_reporter.hpp"

namespace fs = std::filesystem;
using namespace brepscope;

namespace {

struct Input {
    bench::InputFile file;
    bool corpus = true;
    std::size_t faces = 0;  // kernel faces the import builds (filled by the first run)
};

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void set_counters(benchmark::State& state, const Input& in, std::size_t faces) {
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * in.file.bytes));
    state.counters["faces"] = static_cast<double>(faces);
    state.counters["faces/s"] = benchmark::Counter(static_cast<double>(faces),
                                                   benchmark::Counter::kIsIterationInvariantRate);
}

// What a user pays: import_file maps the file, parses it and builds the model.
void bm_import(benchmark::State& state, Input* in) {
    std::size_t faces = 0;
    for (auto _ : state) {
        step::ImportResult r = step::import_file(in->file.path);
        faces = topology::counts(r.model).faces;
        benchmark::DoNotOptimize(r.model.face_capacity());
    }
    in->faces = faces;
    set_counters(state, *in, faces);
}

// The same from bytes already in memory (no mapping, no page-cache faults).
void bm_import_bytes(benchmark::State& state, const Input* in) {
    const std::string bytes = slurp(in->file.path);
    std::size_t faces = 0;
    for (auto _ : state) {
        step::ImportResult r = step::import_part21(bytes, in->file.name);
        faces = topology::counts(r.model).faces;
        benchmark::DoNotOptimize(r.model.face_capacity());
    }
    set_counters(state, *in, faces);
}

// The same part from brepscope's native file (step::write_native of the import, in the
// temp folder): what reading it again costs once it has been converted.
void bm_load_native(benchmark::State& state, const Input* in) {
    const fs::path native =
        fs::temp_directory_path() / ("brepscope_bench_" + std::to_string(::getpid()) + ".bsm");
    step::write_native(step::import_file(in->file.path), native);
    std::size_t faces = 0;
    for (auto _ : state) {
        step::ImportResult r = step::import_file(native);
        faces = topology::counts(r.model).faces;
        benchmark::DoNotOptimize(r.model.face_capacity());
    }
    std::error_code ec;
    fs::remove(native, ec);
    set_counters(state, *in, faces);
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<Input> inputs;
    for (const bench::InputFile& f : bench::step_files(bench::corpus_dir(BREPSCOPE_SOURCE_DIR)))
        inputs.push_back({f, true, 0});

    // Generated parts from the fixtures library, written by step::write into the temp folder
    // (a family not available yet is reported and left out).
    std::vector<fs::path> generated;
    const auto generate = [&](const std::string& name,
                              const std::function<topology::Model()>& build) {
        topology::Model m;
        try {
            m = build();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s not generated: %s\n", name.c_str(), e.what());
            return;
        }
        const fs::path path = fs::temp_directory_path() /
                              ("brepscope_bench_" + std::to_string(::getpid()) + "_" + name);
        step::write(m, path);
        generated.push_back(path);
        inputs.push_back({{name, path, static_cast<std::size_t>(fs::file_size(path))}, false, 0});
    };
    for (const int holes : {100, 1000})
        generate("holed_plate_" + std::to_string(holes) + ".stp",
                 [holes] { return fixtures::holed_plate(holes).build(); });
    for (const int blades : {10, 100})
        generate("blade_hub_" + std::to_string(blades) + ".stp",
                 [blades] { return fixtures::blade_hub(blades).build(); });

    for (Input& in : inputs) {
        benchmark::RegisterBenchmark(("Import/" + in.file.name).c_str(), bm_import, &in)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("ImportBytes/" + in.file.name).c_str(), bm_import_bytes, &in)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("LoadNative/" + in.file.name).c_str(), bm_load_native, &in)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::Initialize(&argc, argv);
    bench::SummaryReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    std::error_code ec;
    for (const fs::path& p : generated)
        fs::remove(p, ec);

    // By wall time and by CPU time (the benchmark thread's): on a shared machine the CPU
    // figures are the import's own cost, the wall figures include waiting for a core.
    std::printf("\n%-36s %7s %8s %8s %8s %8s %8s %6s %9s %8s\n", "file", "MB", "wall ms", "MB/s",
                "cpu ms", "MB/s", "bytes", "faces", "kfaces/s", "native");
    std::printf("%-36s %7s %8s %8s %8s %8s %8s %6s %9s %8s\n", "", "", "", "", "", "", "cpu MB/s",
                "", "(cpu)", "x faster");
    std::vector<double> wall_rates, cpu_rates;
    double total_mb = 0, total_wall = 0, total_cpu = 0, total_faces = 0;
    for (const Input& in : inputs) {
        const auto t = reporter.seconds.find("Import/" + in.file.name);
        const auto tb = reporter.seconds.find("ImportBytes/" + in.file.name);
        if (t == reporter.seconds.end() || tb == reporter.seconds.end())
            continue;
        const double mb = static_cast<double>(in.file.bytes) / 1e6;
        const double cpu = reporter.cpu_seconds["Import/" + in.file.name];
        const double cpu_bytes = reporter.cpu_seconds["ImportBytes/" + in.file.name];
        const auto native = reporter.cpu_seconds.find("LoadNative/" + in.file.name);
        const double speedup = native == reporter.cpu_seconds.end() ? 0.0 : cpu / native->second;
        std::printf("%-36s %7.2f %8.2f %8.1f %8.2f %8.1f %8.1f %6zu %9.1f %7.1fx\n",
                    in.file.name.c_str(), mb, t->second * 1e3, mb / t->second, cpu * 1e3, mb / cpu,
                    mb / cpu_bytes, in.faces, static_cast<double>(in.faces) / cpu / 1e3, speedup);
        if (in.corpus) {
            wall_rates.push_back(mb / t->second);
            cpu_rates.push_back(mb / cpu);
            total_mb += mb;
            total_wall += t->second;
            total_cpu += cpu;
            total_faces += static_cast<double>(in.faces);
        }
    }
    if (!cpu_rates.empty()) {
        std::printf("%-36s %7.2f %8.2f %8.1f %8.2f %8.1f %8s %6.0f %9.1f\n", "aggregate (corpus)",
                    total_mb, total_wall * 1e3, total_mb / total_wall, total_cpu * 1e3,
                    total_mb / total_cpu, "", total_faces, total_faces / total_cpu / 1e3);
        std::printf(
            "median corpus file (%zu files): %.1f MB/s by wall time, %.1f MB/s by CPU time\n",
            cpu_rates.size(), bench::median(wall_rates), bench::median(cpu_rates));
    }
    std::printf(
        "(MB = 10^6 bytes. import_file = mmap + parse + build the kernel model; bytes:\n"
        " import_part21 on bytes already in memory; faces = kernel faces built; native: CPU\n"
        " time of import_file over that of the same part from its native file.)\n");
    return 0;
}
