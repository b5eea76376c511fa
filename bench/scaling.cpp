// How the cost of each stage grows with the face count, on parts generated at run time:
// a hole plate (10 … 10^4 through holes), each written with step::write and read back.
// Per part and stage: the best of a few repeats (the machine is shared; the minimum is the
// least disturbed run); then the power law t = c · faces^k fitted by least squares on
// log t against log faces, over all sizes and over the sizes with at least
// kAsymptoticFaces faces.
//
//   brepscope_scaling [--out DIR] [--max-faces N] [--min-time SECONDS]
//
// Writes DIR/scaling.csv (family, parameter, faces, bytes, stage, seconds) and
// DIR/scaling.svg (log-log plot with the fitted laws); prints the table and the exponents.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/import.hpp"
#include "svg_plot.hpp"

namespace fs = std::filesystem;
using namespace brepscope;

namespace {

/// The exponent "at scale" uses only parts with at least this many faces: below it, fixed
/// per-file costs (header, units, buffers) flatten the curve.
constexpr double kAsymptoticFaces = 100.0;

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
    double seconds = 0.0;
};

// Best of at least three repeats and of as many as fit in `min_time` seconds.
double best_time(const std::function<void()>& work, double min_time) {
    double best = std::numeric_limits<double>::infinity(), total = 0.0;
    for (int i = 0; i < 3 || total < min_time; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        work();
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        best = std::min(best, t);
        total += t;
        if (i >= 100)
            break;
    }
    return best;
}

std::optional<bench::PowerLaw> fit_power_law(const std::vector<std::pair<double, double>>& pts) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [x, y] : pts) {
        if (!(x > 0 && y > 0))
            continue;
        const double lx = std::log(x), ly = std::log(y);
        n += 1;
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    const double det = n * sxx - sx * sx;
    if (n < 2 || !(det > 0))
        return std::nullopt;
    const double k = (n * sxy - sx * sy) / det;
    return bench::PowerLaw{std::exp((sy - k * sx) / n), k};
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
    std::printf("%-12s %7s %7s %10s %-8s %10s %12s\n", "part", "n", "faces", "bytes", "stage",
                "seconds", "us/face");
    for (const Family& family : families) {
        for (const int n : family.parameters) {
            topology::Model model;
            family.build(model, n);
            const std::size_t faces = topology::counts(model).faces;
            if (static_cast<double>(faces) > max_faces)
                continue;
            const std::string bytes = step::write_string(model, step::Schema::ap214);
            std::size_t imported_faces = 0;
            const double t = best_time(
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
            std::printf("%-12s %7d %7zu %10zu %-8s %10.5f %12.2f\n", family.name.c_str(), n, faces,
                        bytes.size(), "import", t, t / static_cast<double>(faces) * 1e6);
            std::fflush(stdout);
        }
    }

    // One series per (family, stage), in order of first appearance.
    std::vector<bench::PlotSeries> series;
    std::printf("\n%-24s %14s %22s\n", "series", "exponent (all)", "exponent (>= 100 faces)");
    std::vector<std::pair<std::string, std::string>> keys;
    for (const Sample& s : samples)
        if (std::find(keys.begin(), keys.end(), std::pair(s.family, s.stage)) == keys.end())
            keys.emplace_back(s.family, s.stage);
    for (const auto& [family, stage] : keys) {
        bench::PlotSeries ps;
        ps.label = family + ": " + stage;
        std::vector<std::pair<double, double>> large;
        for (const Sample& s : samples)
            if (s.family == family && s.stage == stage) {
                ps.points.emplace_back(static_cast<double>(s.faces), s.seconds);
                if (static_cast<double>(s.faces) >= kAsymptoticFaces)
                    large.emplace_back(static_cast<double>(s.faces), s.seconds);
            }
        ps.fit = fit_power_law(ps.points);
        const auto fit_large = fit_power_law(large);
        std::printf("%-24s %14.2f %22s\n", ps.label.c_str(), ps.fit ? ps.fit->exponent : NAN,
                    fit_large ? std::to_string(fit_large->exponent).substr(0, 4).c_str() : "-");
        series.push_back(std::move(ps));
    }

    std::error_code ec;
    fs::create_directories(out, ec);
    {
        std::ofstream csv(out / "scaling.csv");
        csv << "family,parameter,faces,bytes,stage,seconds\n";
        for (const Sample& s : samples) {
            char t[32];
            std::snprintf(t, sizeof t, "%.6g", s.seconds);
            csv << s.family << ',' << s.parameter << ',' << s.faces << ',' << s.bytes << ','
                << s.stage << ',' << t << '\n';
        }
    }
    {
        std::ofstream svg(out / "scaling.svg");
        svg << bench::svg_log_log_plot(
            series,
            {"brepscope: time against face count (best of repeats)", "faces", "seconds", 860, 560});
    }
    std::printf("\nwrote %s and %s\n", (out / "scaling.csv").c_str(),
                (out / "scaling.svg").c_str());
    return failures == 0 ? 0 : 1;
}
