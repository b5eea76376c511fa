// How the cost of each stage grows with the face count, on parts generated at run time by
// the fixtures library: the holed plate (10 … 10^4 through holes) and the blade hub
// (10 … 1000 NURBS blades), each written with step::write and read back with
// import_part21 ("import"); then, on the imported solids, the meshing-complexity analysis
// (ComplexityAnalysis: maximal view, validator, base and negative metrics, C, at
// --element-size) and the cyclic-symmetry analysis about z (analyze_symmetry). A stage
// whose run exceeds --stage-limit CPU seconds is not run on the family's larger members.
// STEP files named on the command line get the same stages (import_file), the solids'
// mass properties that `brepscope info` reports ("measures") and a total: the time of
// `brepscope analyze` on a real part.
// Per part and stage: the best of a few repeats by wall and by CPU time (the machine is
// shared; the minimum is the least disturbed run); then the power law t = c · faces^k
// fitted by least squares on log t against log faces, over all sizes and over the sizes
// with at least kAsymptoticFaces faces.
//
//   brepscope_scaling [--out DIR] [--max-faces N] [--min-time S] [--stage-limit S]
//                     [--element-size MM] [FILE.stp...]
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

#include "best_time.hpp"
#include "brepscope/analysis/complexity_report.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/fixtures/families.hpp"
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

// Best of the repeats, by wall time and, separately, by CPU time: on a shared machine the
// CPU time is the steadier of the two.
bench::Timing best_time(const std::function<void()>& work, double min_time) {
    bench::Timing best;
    double total = 0.0;
    // At least three repeats and min_time, at most 100 repeats or 10 × min_time in all.
    for (int i = 0; (i < 3 || total < min_time) && i < 100 && total < 10 * min_time; ++i) {
        const bench::Stopwatch clock;
        work();
        total += clock.stop_into(best);
    }
    return best;
}

struct Family {
    std::string name;
    std::vector<int> parameters;
    std::function<topology::Model(int)> build;
};

/// An analysis timed on the imported part; returns the faces it saw (kept alive so that the
/// work is not optimised away).
struct Stage {
    std::string name;
    std::function<std::size_t(const step::ImportResult&)> run;
};

struct Sample {
    std::string family;
    int parameter = 0;
    std::size_t faces = 0;
    std::size_t bytes = 0;
    std::string stage;
    bench::Timing time;
};

void print_sample(const Sample& s) {
    std::printf("%-12s %7d %7zu %10zu %-10s %10.5f %10.5f %12.2f\n", s.family.c_str(), s.parameter,
                s.faces, s.bytes, s.stage.c_str(), s.time.wall, s.time.cpu,
                s.time.cpu / static_cast<double>(s.faces) * 1e6);
    std::fflush(stdout);
}

int usage() {
    std::fprintf(stderr,
                 "usage: brepscope_scaling [--out DIR] [--max-faces N] [--min-time S] "
                 "[--stage-limit S] [--element-size MM] [FILE.stp...]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    fs::path out = ".";
    double max_faces = 1e9, min_time = 0.3, stage_limit = 5.0;
    // The analyst's element size for the complexity metrics (small features are judged
    // against it), in millimetres: the holed plate's hole radius.
    double element_size = 2.5;
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc)
            out = argv[++i];
        else if (a == "--max-faces" && i + 1 < argc)
            max_faces = std::atof(argv[++i]);
        else if (a == "--min-time" && i + 1 < argc)
            min_time = std::atof(argv[++i]);
        else if (a == "--stage-limit" && i + 1 < argc)
            stage_limit = std::atof(argv[++i]);
        else if (a == "--element-size" && i + 1 < argc)
            element_size = std::atof(argv[++i]);
        else if (!a.starts_with("--") && fs::is_regular_file(a))
            files.emplace_back(a);
        else
            return usage();
    }

    const std::vector<Family> families = {
        {"hole plate",
         {10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000},
         [](int holes) { return fixtures::holed_plate(holes).build(); }},
        {"blade hub",
         {10, 20, 50, 100, 200, 500, 1000},
         [](int blades) { return fixtures::blade_hub(blades).build(); }},
        // Many solids in one file: what is done per solid must not walk the whole model.
        {"cube row",
         {10, 20, 50, 100, 200, 500, 1000, 2000},
         [](int cubes) { return fixtures::cube_row(cubes); }},
    };
    // Each stage runs on the imported model's first solid.
    const std::vector<Stage> stages = {
        {"complexity",
         [element_size](const step::ImportResult& r) {
             analysis::ComplexityOptions o;
             o.element_size = element_size;
             o.tolerance = r.tolerance;
             const analysis::ComplexityAnalysis a(r.model, o);
             std::size_t faces = 0;
             for (const step::ImportedSolid& s : r.solids)
                 faces += a.analyze(s.solid).base.faces;
             return faces;
         }},
        {"symmetry",
         [](const step::ImportResult& r) {
             std::vector<analysis::PlacedSolid> solids;
             for (const step::ImportedSolid& s : r.solids)
                 solids.push_back({s.solid, s.placement});
             const analysis::ModelSymmetry m =
                 analysis::analyze_symmetry(r.model, solids, {}, r.tolerance);
             std::size_t faces = 0;
             for (const analysis::SolidSymmetry& ss : m.solids)
                 faces += ss.faces.size();
             return faces;
         }},
    };

    std::vector<Sample> samples, file_samples;
    std::vector<std::string> notes;
    int failures = 0;
    std::printf("%-12s %7s %7s %10s %-10s %10s %10s %12s\n", "part", "n", "faces", "bytes", "stage",
                "wall s", "cpu s", "cpu us/face");
    for (const Family& family : families) {
        std::vector<std::uint8_t> over_limit(stages.size(), 0);
        for (const int n : family.parameters) {
            topology::Model model;
            try {
                model = family.build(n);
            } catch (const std::exception& e) {
                notes.push_back(family.name + " n=" + std::to_string(n) +
                                " not built: " + e.what());
                break;  // larger members will not build either
            }
            const std::size_t faces = topology::counts(model).faces;
            if (static_cast<double>(faces) > max_faces)
                continue;
            const std::string bytes = step::write_string(model, step::Schema::ap214);
            std::size_t imported_faces = 0;
            const bench::Timing t = best_time(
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

            const step::ImportResult imported = step::import_part21(bytes, family.name);
            if (imported.solids.empty())
                continue;
            for (std::size_t k = 0; k < stages.size(); ++k) {
                if (over_limit[k])
                    continue;
                try {
                    const bench::Timing st = best_time([&] { stages[k].run(imported); }, min_time);
                    samples.push_back({family.name, n, faces, bytes.size(), stages[k].name, st});
                    print_sample(samples.back());
                    if (st.cpu > stage_limit) {
                        over_limit[k] = 1;
                        notes.push_back(family.name + " " + stages[k].name +
                                        ": stopped after n=" + std::to_string(n) + " (over " +
                                        std::to_string(stage_limit).substr(0, 4) + " s)");
                    }
                } catch (const std::exception& e) {
                    over_limit[k] = 1;
                    notes.push_back(family.name + " n=" + std::to_string(n) + " " + stages[k].name +
                                    " failed: " + e.what());
                }
            }
        }
    }
    // The same stages on real files given on the command line (no fit: one size each).
    for (const fs::path& file : files) {
        const std::string name = file.filename().string();
        bench::Timing t;
        step::ImportResult r;
        for (int i = 0; i < 3; ++i) {
            const bench::Stopwatch clock;
            r = step::import_file(file);
            clock.stop_into(t);
        }
        const std::size_t faces = topology::counts(r.model).faces;
        const std::size_t bytes = static_cast<std::size_t>(fs::file_size(file));
        file_samples.push_back({name, 0, faces, bytes, "import", t});
        if (r.solids.empty()) {
            notes.push_back(name + ": no solid to analyse");
            continue;
        }
        bench::Timing total{0, 0};
        for (const Stage& stage : stages) {
            const bench::Timing st = best_time([&] { stage.run(r); }, min_time);
            file_samples.push_back({name, 0, faces, bytes, stage.name, st});
            total.cpu += st.cpu;
            total.wall += st.wall;
        }
        // What `brepscope info` adds to `brepscope analyze`: each distinct solid's area and
        // volume (solid_mass_properties); files only, so "all" is the whole analyze command.
        const bench::Timing mt = best_time(
            [&] {
                std::vector<topology::SolidId> done;
                for (const step::ImportedSolid& s : r.solids) {
                    if (std::find(done.begin(), done.end(), s.solid) != done.end())
                        continue;
                    done.push_back(s.solid);
                    (void)analysis::measures::solid_mass_properties(r.model, s.solid, r.tolerance);
                }
            },
            min_time);
        file_samples.push_back({name, 0, faces, bytes, "measures", mt});
        total.cpu += mt.cpu;
        total.wall += mt.wall;
        total.cpu += t.cpu;
        total.wall += t.wall;
        file_samples.push_back({name, 0, faces, bytes, "all", total});
    }
    if (!file_samples.empty()) {
        std::printf("\n%-36s %7s %-10s %10s %10s\n", "file", "faces", "stage", "wall s", "cpu s");
        for (const Sample& s : file_samples)
            std::printf("%-36s %7zu %-10s %10.4f %10.4f\n", s.family.c_str(), s.faces,
                        s.stage.c_str(), s.time.wall, s.time.cpu);
    }
    for (const std::string& note : notes)
        std::printf("note: %s\n", note.c_str());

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
