// The pipeline fuzz target without libFuzzer: a bounded run of pseudo-random edit strings
// (fixed seed, so the same sequence everywhere), or a replay of saved inputs (libFuzzer
// artifacts, or the reproducers kept as tests).
//
//   fuzz_pipeline_run [--runs N] [--seconds S] [--seed K] [--fixtures DIR] [--emit] [FILE...]
//
// --emit writes the STEP text each replayed input makes instead of running it.

#include <unistd.h>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_pipeline.hpp"

namespace {

// The input being run, printed if a finding aborts the run (so it can be replayed).
const std::vector<std::uint8_t>* g_current = nullptr;

extern "C" void print_current(int sig) {
    if (g_current) {
        static const char kHex[] = "0123456789abcdef";
        const char head[] = "\nfuzz_pipeline_run: the input that failed (hex):";
        (void)!write(2, head, sizeof head - 1);
        for (const std::uint8_t b : *g_current) {
            const char out[3] = {' ', kHex[b >> 4], kHex[b & 15]};
            (void)!write(2, out, 3);
        }
        (void)!write(2, "\n", 1);
    }
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

}  // namespace

int main(int argc, char** argv) {
    std::signal(SIGABRT, print_current);
    std::signal(SIGSEGV, print_current);
    std::uint64_t runs = 1000, seed = 1;
    double seconds = 60.0;
    std::string fixtures = BREPSCOPE_FIXTURE_DIR;
    std::vector<std::string> replay;
    bool emit = false;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "--runs" && i + 1 < argc)
            runs = std::stoull(argv[++i]);
        else if (a == "--seconds" && i + 1 < argc)
            seconds = std::stod(argv[++i]);
        else if (a == "--seed" && i + 1 < argc)
            seed = std::stoull(argv[++i]);
        else if (a == "--emit")
            emit = true;
        else if (a == "--fixtures" && i + 1 < argc)
            fixtures = argv[++i];
        else
            replay.emplace_back(a);
    }
    const std::vector<brepscope::fuzz::EntityGraph> bases = brepscope::fuzz::load_bases(fixtures);
    if (bases.empty()) {
        std::fprintf(stderr, "fuzz_pipeline_run: no fixtures under %s\n", fixtures.c_str());
        return 1;
    }
    brepscope::fuzz::PipelineCounts counts;
    double slowest = 0.0;
    std::vector<std::uint8_t> slowest_bytes;
    const auto timed = [&](const std::vector<std::uint8_t>& bytes) {
        g_current = &bytes;
        const auto t1 = std::chrono::steady_clock::now();
        brepscope::fuzz::run_pipeline(brepscope::fuzz::mutate(bases, bytes), counts);
        const double dt =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        if (dt > slowest) {
            slowest = dt;
            slowest_bytes = bytes;
        }
    };
    if (!replay.empty()) {
        for (const std::string& f : replay) {
            std::ifstream in(f, std::ios::binary);
            const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                                  std::istreambuf_iterator<char>());
            if (emit) {
                const std::string text = brepscope::fuzz::mutate(bases, bytes);
                std::fwrite(text.data(), 1, text.size(), stdout);
            } else {
                timed(bytes);
            }
        }
        if (emit)
            return 0;
    } else {
        std::mt19937_64 rng(seed);
        const auto t0 = std::chrono::steady_clock::now();
        for (std::uint64_t n = 0; n < runs; ++n) {
            if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
                seconds)
                break;
            std::vector<std::uint8_t> bytes(1 + 3 * (1 + rng() % 4));
            for (auto& b : bytes)
                b = static_cast<std::uint8_t>(rng());
            timed(bytes);
        }
    }
    std::printf(
        "fuzz_pipeline_run: %llu runs, %llu imported a B-Rep, %llu refused by an "
        "analysis (bases %zu)\n",
        static_cast<unsigned long long>(counts.runs),
        static_cast<unsigned long long>(counts.with_brep),
        static_cast<unsigned long long>(counts.analysis_errors), bases.size());
    if (!slowest_bytes.empty()) {
        // The slowest input, as the bytes a replay takes (printf '\\x..' > FILE).
        std::printf("slowest input %.3f s:", slowest);
        for (const std::uint8_t b : slowest_bytes)
            std::printf(" %02x", b);
        std::printf("\n");
    }
    return 0;
}
