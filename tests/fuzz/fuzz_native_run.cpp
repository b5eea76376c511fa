// The native loader's fuzz target without libFuzzer: a bounded run of structured mutations
// of the fixtures' native files (fixed seed, the same sequence everywhere), a replay of
// saved inputs, or the seeds written out for libFuzzer.
//
//   fuzz_native_run [--runs N] [--seconds S] [--seed K] [--write-seeds DIR] [FILE...]

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_native.hpp"

int main(int argc, char** argv) {
    std::uint64_t runs = 1000, seed = 1;
    double seconds = 60.0;
    std::string seed_dir;
    std::vector<std::string> replay;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "--runs" && i + 1 < argc)
            runs = std::stoull(argv[++i]);
        else if (a == "--seconds" && i + 1 < argc)
            seconds = std::stod(argv[++i]);
        else if (a == "--seed" && i + 1 < argc)
            seed = std::stoull(argv[++i]);
        else if (a == "--write-seeds" && i + 1 < argc)
            seed_dir = argv[++i];
        else
            replay.emplace_back(a);
    }
    const std::vector<std::string> seeds = brepscope::fuzz::native_seeds(BREPSCOPE_FIXTURE_DIR);
    if (seeds.empty()) {
        std::fprintf(stderr, "fuzz_native_run: no fixtures under %s\n", BREPSCOPE_FIXTURE_DIR);
        return 1;
    }
    if (!seed_dir.empty()) {
        std::filesystem::create_directories(seed_dir);
        for (std::size_t i = 0; i < seeds.size(); ++i) {
            std::ofstream(std::filesystem::path(seed_dir) / ("seed_" + std::to_string(i) + ".bsm"),
                          std::ios::binary)
                << seeds[i];
        }
        return 0;
    }
    brepscope::fuzz::NativeCounts counts;
    if (!replay.empty()) {
        for (const std::string& f : replay) {
            std::ifstream in(f, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
            brepscope::fuzz::run_native(bytes, counts);
        }
    } else {
        std::mt19937_64 rng(seed);
        const auto t0 = std::chrono::steady_clock::now();
        for (std::uint64_t n = 0; n < runs; ++n) {
            if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
                seconds)
                break;
            const std::string input = brepscope::fuzz::mutate_native(seeds, rng);
            brepscope::fuzz::run_native(input, counts);
        }
    }
    std::printf(
        "fuzz_native_run: %llu runs, %llu loads of a model, validator threw on %llu "
        "(seeds %zu)\n",
        static_cast<unsigned long long>(counts.runs),
        static_cast<unsigned long long>(counts.loaded),
        static_cast<unsigned long long>(counts.validator_errors), seeds.size());
    return 0;
}
