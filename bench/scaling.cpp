// How the cost of each stage grows with the face count, on parts generated at run time:
// a hole plate (10 … 10^4 through holes), each written with step::write and read back.
// Per part and stage: the best of a few repeats by wall and by CPU time (the machine is
// shared; the minimum is the least disturbed run); then the power law t = c · faces^k
// fitted by least squares on log t against log faces, over all sizes and over the sizes
// with at least kAsymptoticFaces faces.
//
//   brepscope_scaling [--out DIR] [--max-faces N] [--min-time SECONDS]
//
// Writes DIR/scaling.csv (family, parameter, faces, bytes, stage, wall and CPU seconds) and
// DIR/scaling.svg (log-log plot with the fitted laws); prints the table and the exponents.
#include <time.h>
#include <algorithm>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/import.hpp"
#include "power_law.hpp"
#include "svg_plot.hpp"

namespace fs = std::filesystem;
using namespace brepscope;

namespace {

/// The exponent "at scale" uses only parts with at least this many faces: below it, fixed
/// per-file costs (header, units, buffers) flatten the curve.
constexpr double kAsymptoticFaces = 100.0;

double process_cpu_seconds() {
    timespec ts{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timing {
    double wall = std::numeric_limits<double>::infinity();
    double cpu = std::numeric_limits<double>::infinity();  // user + system of this process
};

// Best of at least three repeats and of as many as fit in `min_time` seconds (at most
// 100), by wall time and, separately, by CPU time: on a shared machine the CPU time is the
// steadier of the two.
Timing best_time(const std::function<void()>& work, double min_time) {
    Timing best;
    double total = 0.0;
    for (int i = 0; (i < 3 || total < min_time) && i < 100; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = process_cpu_seconds();
        work();
        const double c = process_cpu_seconds() - c0;
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        best.wall = std::min(best.wall, t);
        best.cpu = std::min(best.cpu, c);
        total += t;
    }
    return best;
}

struct Family {
    std::string name;
    std::vector<int> parameters;
    std::function<void(topology::Model&, int)> build;
};

struct Sample {
    std::string family;
    int parameter = 0;
    std::size_t faces = 0;
    std::size_t bytes = 0;
    std::string stage;
    Timing time;
};

void print_sample(const Sample& s) {
    std::printf("%-12s %7d %7zu %10zu %-10s %10.5f %10.5f %12.2f\n", s.family.c_str(), s.parameter,
                s.faces, s.bytes, s.stage.c_str(), s.time.wall, s.time.cpu,
                s.time.cpu / static_cast<double>(s.faces) * 1e6);
    std::fflush(stdout);
}

int usage() {
    std::fprintf(stderr, "usage: brepscope_scaling [--out DIR] [--max-faces N] [--min-time S]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    fs::path out = ".";
    double max_faces = 1e9, min_time = 0.3;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc)
            out = argv[++i];
        else if (a == "--max-faces" && i + 1 < argc)
            max_faces = std::atof(argv[++i]);
        else if (a == "--min-time" && i + 1 < argc)
            min_time = std::atof(argv[++i]);
        else
            return usage();
    }

    const std::vector<Family> families = {
        {"hole plate",
         {10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000},
         [](topology::Model& m, int holes) { bench::hole_plate(m, holes); }},
    };

    std::vector<Sample> samples;
    int failures = 0;
    std::printf("%-12s %7s %7s %10s %-10s %10s %10s %12s\n", "part", "n", "faces", "bytes", "stage",
                "wall s", "cpu s", "cpu us/face");
    for (const Family& family : families) {
        for (const int n : family.parameters) {
            topology::Model model;
            family.build(model, n);
            const std::size_t faces = topology::counts(model).faces;
            if (static_cast<double>(faces) > max_faces)
                continue;
            const std::string bytes = step::write_string(model, step::Schema::ap214);
            std::size_t imported_faces = 0;
            const Timing t = best_time(
                [&] {
                    const step::ImportResult r = step::import_part21(bytes, family.name);
                    imported_faces = topology::counts(r.model).faces;
                },
                min_time);
            if (imported_faces != faces) {
                std::fprintf(stderr, "%s n=%d: %zu faces written, %zu read back\n",
                             family.name.c_str(), n, faces, imported_faces);
                ++failures;
            }
            samples.push_back({family.name, n, faces, bytes.size(), "import", t});
            print_sample(samples.back());
            std::fflush(stdout);
        }
    }

    // One series per (family, stage), in order of first appearance; plotted by CPU time.
    std::vector<bench::PlotSeries> series;
    std::printf("\n%-24s %22s %22s %22s\n", "series", "exponent cpu (all)", "cpu (>= 100 faces)",
                "wall (>= 100 faces)");
    std::vector<std::pair<std::string, std::string>> keys;
    for (const Sample& s : samples)
        if (std::find(keys.begin(), keys.end(), std::pair(s.family, s.stage)) == keys.end())
            keys.emplace_back(s.family, s.stage);
    const auto exponent = [](const std::optional<bench::PowerLaw>& f) {
        return f ? f->exponent : std::nan("");
    };
    for (const auto& [family, stage] : keys) {
        bench::PlotSeries ps;
        ps.label = family + ": " + stage;
        std::vector<std::pair<double, double>> large_cpu, large_wall;
        for (const Sample& s : samples)
            if (s.family == family && s.stage == stage) {
                const double f = static_cast<double>(s.faces);
                ps.points.emplace_back(f, s.time.cpu);
                if (f >= kAsymptoticFaces) {
                    large_cpu.emplace_back(f, s.time.cpu);
                    large_wall.emplace_back(f, s.time.wall);
                }
            }
        ps.fit = bench::fit_power_law(large_cpu);
        std::printf("%-24s %22.2f %22.2f %22.2f\n", ps.label.c_str(),
                    exponent(bench::fit_power_law(ps.points)), exponent(ps.fit),
                    exponent(bench::fit_power_law(large_wall)));
        series.push_back(std::move(ps));
    }

    std::error_code ec;
    fs::create_directories(out, ec);
    {
        std::ofstream csv(out / "scaling.csv");
        csv << "family,parameter,faces,bytes,stage,wall_seconds,cpu_seconds\n";
        for (const Sample& s : samples) {
            char t[64];
            std::snprintf(t, sizeof t, "%.6g,%.6g", s.time.wall, s.time.cpu);
            csv << s.family << ',' << s.parameter << ',' << s.faces << ',' << s.bytes << ','
                << s.stage << ',' << t << '\n';
        }
    }
    {
        std::ofstream svg(out / "scaling.svg");
        svg << bench::svg_log_log_plot(
            series, {"brepscope: CPU time against face count (best of repeats; dashed: power law "
                     "fitted from 100 faces on)",
                     "faces", "CPU seconds", 860, 560});
    }
    std::printf("\nwrote %s and %s\n", (out / "scaling.csv").c_str(),
                (out / "scaling.svg").c_str());
    return failures == 0 ? 0 : 1;
}
