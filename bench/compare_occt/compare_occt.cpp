// Side-by-side STEP import against Open CASCADE (Debian's libocct 7.6), per file:
//
// - time: in this one process, runs alternate between OCCT's STEPControl_Reader::ReadFile +
//   TransferRoots and brepscope's step::import_file (the order flips every run; the best
//   run by CPU time and by wall time is reported), after one untimed warm-up of each;
// - peak memory: each reader runs alone in a fresh child process (this program exec'd with
//   --child occt|ours FILE) and the parent reads the child's ru_maxrss from wait4(); the
//   peak of a child that imports nothing (--child idle: the loaded libraries) is subtracted;
//   these children run first, while this process is still small (see main);
// - brepscope is timed twice: the default import, and with ImportOptions::attach_pcurves
//   (the file's p-curves on the half-edges, as measures and the analyses read it);
// - answers: face count, total face area and solid volume, OCCT's BRepGProp against
//   brepscope's measures on the import with p-curves, in millimetres, so that speed is
//   never bought with wrong answers.
//
//   compare_occt [--runs N] [--no-memory] [--no-check] [FILE|DIR...]
//   compare_occt --analyze [--runs N] [FILE|DIR...]
//   compare_occt --native [--runs N] [--cube-row N] [FILE|DIR...]
//   compare_occt --queries [--points N] [--distances M] [FILE|DIR...]   (occt_queries.cpp)
//   compare_occt --reference OUT.jsonl [...] FILE|DIR...   (occt_reference.cpp)
//
// --analyze times, in the same alternation, OCCT's ReadFile + TransferRoots against the
// whole of `brepscope analyze FILE --json` (import, info, complexity, symmetry) and counts
// the faces brepscope triangulated per face of the file.
//
// --native times, in the same alternation, OCCT's ReadFile + TransferRoots, brepscope's STEP
// import_file and import_file on the file converted to brepscope's native format
// (step::write_native, in the temp folder; the load maps the file and checks every
// checksum, index and structural rule), and gives the file sizes. A load is repeated until
// 20 ms have passed and the mean taken (one load is well under a millisecond). --cube-row N
// adds N separate cubes (6N faces) from the fixtures library, written as STEP first.
//
// It then times the same three reads once each in a fresh child process (this program
// exec'd with --child-time occt|ours|native FILE, which prints the CPU time of the one
// read), best of the runs: what a command pays that reads one file, with the page faults
// of fresh memory and the cold caches that repeated loads in one process no longer see.
//
// Without files it reads every .stp / .step file of ../shared/corpus/step (or
// BREPSCOPE_CORPUS_DIR). Built only when CMake finds Open CASCADE; nothing else needs it.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <TopAbs_ShapeEnum.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Shape.hxx>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

#include "analyze.hpp"
#include "bench_support.hpp"
#include "best_time.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/analysis/measures/tessellation.hpp"
#ifdef BREPSCOPE_HAVE_FIXTURES
#include "brepscope/fixtures/families.hpp"
#endif
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/import.hpp"
#include "brepscope/step/native_document.hpp"
#include "occt_queries.hpp"
#include "occt_reference.hpp"

namespace fs = std::filesystem;
using namespace brepscope;

namespace {

/// Relative differences above this are flagged: both sides integrate exact geometry, to
/// 1e-6 (OCCT's adaptive rule below) and better (brepscope's error estimate), so a
/// disagreement beyond 1e-4 is a different shape, not round-off.
constexpr double kAnswerRelativeTolerance = 1e-4;
/// OCCT's adaptive Gauss integration, maximal relative error per face.
constexpr double kOcctIntegrationEps = 1e-6;

void silence_occt() {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
}

struct OcctRead {
    bool read = false;  // ReadFile succeeded
    bool ok = false;    // and the transfer gave a shape
    TopoDS_Shape shape;
};

// The timed OCCT work: ReadFile + TransferRoots (the reader is constructed outside).
OcctRead occt_read(STEPControl_Reader& reader, const fs::path& path) {
    OcctRead r;
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
        return r;
    r.read = true;
    reader.TransferRoots();
    r.shape = reader.OneShape();
    r.ok = !r.shape.IsNull();
    return r;
}

struct Answers {
    bool ok = false;
    std::size_t faces = 0;
    double area = 0.0;    // mm²
    double volume = 0.0;  // mm³
    std::string problem;
};

Answers occt_answers(const TopoDS_Shape& shape) {
    Answers a;
    if (shape.IsNull()) {
        a.problem = "no shape";
        return a;
    }
    for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next())
        ++a.faces;
    GProp_GProps surface;
    BRepGProp::SurfaceProperties(shape, surface, kOcctIntegrationEps);
    a.area = surface.Mass();
    for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next()) {
        GProp_GProps volume;
        BRepGProp::VolumeProperties(ex.Current(), volume, kOcctIntegrationEps);
        a.volume += volume.Mass();
    }
    a.ok = true;
    return a;
}

// Faces, area and volume of every placed solid and free shell (a placement is rigid, so a
// definition placed n times is measured once and counted n times).
Answers brepscope_answers(const step::ImportResult& r) {
    namespace ms = analysis::measures;
    Answers a;
    const double to_mm = r.length_unit_m / 1e-3;
    std::map<std::size_t, ms::MassProperties> by_solid;
    for (const step::ImportedSolid& s : r.solids) {
        auto it = by_solid.find(s.solid.index());
        if (it == by_solid.end())
            it = by_solid
                     .emplace(s.solid.index(),
                              ms::solid_mass_properties(r.model, s.solid, r.tolerance))
                     .first;
        const ms::MassProperties& mp = it->second;
        if (!mp.ok() && a.problem.empty())
            a.problem = std::to_string(mp.failed_faces.size()) + " faces not integrated";
        a.faces += step::count_solid(r.model, s.solid).faces;
        a.area += mp.area * to_mm * to_mm;
        a.volume += mp.volume * to_mm * to_mm * to_mm;
    }
    for (const step::ImportedShell& s : r.free_shells) {
        const ms::MassProperties mp = ms::shell_mass_properties(r.model, s.shell, r.tolerance);
        if (!mp.ok() && a.problem.empty())
            a.problem = std::to_string(mp.failed_faces.size()) + " faces not integrated";
        a.faces += step::count_shell(r.model, s.shell).faces;
        a.area += mp.area * to_mm * to_mm;
    }
    a.ok = r.has_brep();
    if (!a.ok && a.problem.empty())
        a.problem = "no B-Rep";
    return a;
}

// Child mode: one import, then exit; the parent reads the peak RSS.
int run_child(const std::string& mode, const fs::path& path) {
    if (mode == "idle")
        return 0;
    if (mode == "occt") {
        silence_occt();
        STEPControl_Reader reader;
        return occt_read(reader, path).read ? 0 : 3;  // the peak counts, shape or not
    }
    if (mode == "ours") {
        const step::ImportResult r = step::import_file(path);
        return r.entity_count > 0 ? 0 : 3;  // the peak is what counts, B-Rep or not
    }
    return 2;
}

// Child mode for the fresh-process times: one read, its CPU time printed on stdout. Every
// mode constructs OCCT's reader first, outside the timer (as the in-process runs do for
// OCCT), so that the three kinds of child start the read from the same state.
int run_timed_child(const std::string& mode, const fs::path& path) {
    if (mode == "occt")
        silence_occt();
    STEPControl_Reader reader;
    const double cpu0 = bench::process_cpu_seconds();
    bool ok = false;
    if (mode == "occt") {
        ok = occt_read(reader, path).read;
    } else if (mode == "ours" || mode == "native") {
        ok = step::import_file(path).has_brep();
    } else {
        return 2;
    }
    const double cpu = bench::process_cpu_seconds() - cpu0;
    std::printf("%.9f\n", cpu);
    return ok ? 0 : 3;
}

/// This program run as `compare_occt FLAG MODE PATH`: what it printed and its resource
/// use; nullopt when it could not run or exited other than with 0.
struct ChildRun {
    std::string out;
    rusage usage{};
};
std::optional<ChildRun> run_self(const char* flag, const std::string& mode, const fs::path& path) {
    int fds[2];
    if (::pipe(fds) != 0)
        return std::nullopt;
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return std::nullopt;
    }
    if (pid == 0) {
        ::dup2(fds[1], STDOUT_FILENO);
        ::close(fds[0]);
        ::close(fds[1]);
        const std::string p = path.string();
        const char* argv[] = {"compare_occt", flag, mode.c_str(), p.c_str(), nullptr};
        ::execv("/proc/self/exe", const_cast<char* const*>(argv));
        ::_exit(127);
    }
    ::close(fds[1]);
    ChildRun run;
    char buffer[256];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;)
        run.out.append(buffer, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    if (::wait4(pid, &status, 0, &run.usage) != pid || !WIFEXITED(status) ||
        WEXITSTATUS(status) != 0)
        return std::nullopt;
    return run;
}

/// CPU seconds of one read in a fresh child (`--child-time mode path`).
std::optional<double> child_read_seconds(const std::string& mode, const fs::path& path) {
    const std::optional<ChildRun> run = run_self("--child-time", mode, path);
    if (!run)
        return std::nullopt;
    char* end = nullptr;
    const double seconds = std::strtod(run->out.c_str(), &end);
    if (end == run->out.c_str())
        return std::nullopt;
    return seconds;
}

/// Peak resident set (bytes) of this program run as `--child mode path`.
std::optional<double> child_peak_rss(const std::string& mode, const fs::path& path) {
    const std::optional<ChildRun> run = run_self("--child", mode, path);
    if (!run)
        return std::nullopt;
    return static_cast<double>(run->usage.ru_maxrss) * 1024.0;  // ru_maxrss is in kilobytes
}

// The best run by CPU time (the headline: on a shared machine waiting for a core inflates a
// 5 ms import's wall time far more than a 1 s one's) and by wall time.
using bench::Stopwatch;
using bench::Timing;

double relative_difference(double a, double b) {
    const double scale = std::max(std::abs(a), std::abs(b));
    return scale > 0.0 ? std::abs(a - b) / scale : 0.0;
}

struct Row {
    bench::InputFile file;
    Timing occt_t, ours_t, ours_pcurves_t;
    std::optional<double> occt_rss, ours_rss;
    Answers occt, ours;
    bool occt_ok = false;
};

// Same face count, area and volume within kAnswerRelativeTolerance, every face integrated.
bool agree(const Row& row) {
    return row.occt.ok && row.ours.ok && row.ours.problem.empty() &&
           row.occt.faces == row.ours.faces &&
           relative_difference(row.occt.area, row.ours.area) <= kAnswerRelativeTolerance &&
           relative_difference(row.occt.volume, row.ours.volume) <= kAnswerRelativeTolerance;
}

std::string mb(std::optional<double> bytes) {
    if (!bytes)
        return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", *bytes / 1e6);
    return buf;
}

int usage() {
    std::fprintf(stderr,
                 "usage: compare_occt [--runs N] [--no-memory] [--no-check] [FILE|DIR...]\n"
                 "       compare_occt --analyze [--runs N] [FILE|DIR...]\n"
                 "       compare_occt --native [--runs N] [--cube-row N] [FILE|DIR...]\n"
                 "       compare_occt --queries [--points N] [--distances M] [FILE|DIR...]\n");
    return 2;
}

// A stream that keeps nothing: analyze's output is not what is timed.
struct NullBuffer : std::streambuf {
    int overflow(int c) override { return c; }
};

// OCCT's read against brepscope's whole analysis, per file (see the header).
int compare_analyze(const std::vector<bench::InputFile>& files, int runs) {
    NullBuffer nothing;
    std::ostream sink(&nothing);
    std::printf("%-34s %8s %10s %9s %10s %10s\n", "file", "OCCT s", "analyze s", "share",
                "tri/face", "uv/face");
    Timing occt_total{0, 0}, ours_total{0, 0};
    for (const bench::InputFile& f : files) {
        Timing occt_t, ours_t;
        double per_face = 0.0, imaged_per_face = 0.0;
        const std::string path = f.path.string();
        std::size_t faces = 0;  // of the file, read once outside the timed runs
        const step::ImportResult counted = step::import_file(f.path);
        for (const topology::FaceId face : counted.model.faces()) {
            (void)face;
            ++faces;
        }
        for (int run = 0; run < runs; ++run) {
            for (int k = 0; k < 2; ++k) {
                if ((run + k) % 2 == 0) {
                    STEPControl_Reader reader;
                    const Stopwatch clock;
                    occt_read(reader, f.path);
                    clock.stop_into(occt_t);
                } else {
                    const std::string_view args[] = {path, "--json"};
                    const std::uint64_t before = analysis::measures::triangulations_performed();
                    const std::uint64_t imaged = analysis::measures::domains_imaged();
                    const Stopwatch clock;
                    cli::run_analyze(args, sink, sink);
                    clock.stop_into(ours_t);
                    const auto per = [&](std::uint64_t n) {
                        return faces ? static_cast<double>(n) / static_cast<double>(faces) : 0.0;
                    };
                    per_face = per(analysis::measures::triangulations_performed() - before);
                    imaged_per_face = per(analysis::measures::domains_imaged() - imaged);
                }
            }
        }
        std::printf("%-34s %8.3f %10.4f %8.3fx %10.2f %10.2f\n", f.name.c_str(), occt_t.cpu,
                    ours_t.cpu, ours_t.cpu / occt_t.cpu, per_face, imaged_per_face);
        occt_total.cpu += occt_t.cpu;
        ours_total.cpu += ours_t.cpu;
    }
    std::printf(
        "\nbest of %d alternating runs per file, CPU time; share = analyze / OCCT read; "
        "all files: %.3fx\n",
        runs, ours_total.cpu / occt_total.cpu);
    return 0;
}

// One native load: import_file on the converted file, repeated for at least 20 ms. Only
// the load is timed, as for the STEP import and OCCT's read (the face count, which walks
// every edge's half-edges, is taken from the STEP import outside any timer); the loop does
// also free each model, which the other two timings do not include.
double native_load_seconds(const fs::path& path) {
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = bench::process_cpu_seconds();
    int loads = 0;
    do {
        (void)step::import_file(path);  // a failed load shows in the "identical" column
        ++loads;
    } while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(20));
    return (bench::process_cpu_seconds() - cpu0) / loads;
}

int compare_native(const std::vector<bench::InputFile>& files, int runs) {
    std::printf("%-34s %7s %7s %6s %8s %9s %9s %8s %8s %9s\n", "file", "faces", "STEP MB", "bsm MB",
                "OCCT s", "STEP s", "native s", "STEP/bsm", "OCCT/bsm", "identical");
    std::vector<double> over_step, over_occt, fresh_over_step, fresh_over_occt;
    for (const bench::InputFile& f : files) {
        const step::ImportResult imported = step::import_file(f.path);
        if (!imported.has_brep()) {
            std::printf("%-34s no B-Rep: skipped\n", f.name.c_str());
            continue;
        }
        const std::string bytes = step::write_native(imported);
        const fs::path native =
            fs::temp_directory_path() / ("brepscope_native_" + std::to_string(::getpid()) + ".bsm");
        std::ofstream(native, std::ios::binary)
            .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        Timing occt_t, step_t;
        double native_s = std::numeric_limits<double>::infinity();
        const std::size_t faces = topology::counts(imported.model).faces;
        for (int run = 0; run < runs; ++run) {
            for (int k = 0; k < 3; ++k) {
                const int op = (run + k) % 3;
                if (op == 0) {
                    STEPControl_Reader reader;
                    const Stopwatch clock;
                    occt_read(reader, f.path);
                    clock.stop_into(occt_t);
                } else if (op == 1) {
                    const Stopwatch clock;
                    const step::ImportResult r = step::import_file(f.path);
                    clock.stop_into(step_t);
                } else {
                    native_s = std::min(native_s, native_load_seconds(native));
                }
            }
        }
        // The load gives back the very model: written again, the same bytes.
        const bool identical = step::write_native(step::import_file(native)) == bytes;
        // One read per fresh process, the three kinds alternating.
        double fresh[3] = {std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
        const char* modes[3] = {"occt", "ours", "native"};
        for (int run = 0; run < runs; ++run) {
            for (int k = 0; k < 3; ++k) {
                const int op = (run + k) % 3;
                const std::optional<double> t =
                    child_read_seconds(modes[op], op == 2 ? native : f.path);
                if (t)
                    fresh[op] = std::min(fresh[op], *t);
            }
        }
        std::error_code ec;
        fs::remove(native, ec);
        over_step.push_back(step_t.cpu / native_s);
        over_occt.push_back(occt_t.cpu / native_s);
        fresh_over_step.push_back(fresh[1] / fresh[2]);
        fresh_over_occt.push_back(fresh[0] / fresh[2]);
        std::printf("%-34s %7zu %7.2f %6.2f %8.3f %9.5f %9.6f %7.0fx %7.0fx %9s\n", f.name.c_str(),
                    faces, static_cast<double>(f.bytes) / 1e6,
                    static_cast<double>(bytes.size()) / 1e6, occt_t.cpu, step_t.cpu, native_s,
                    over_step.back(), over_occt.back(), identical ? "yes" : "NO");
        std::printf("%-34s %7s %7s %6s %8.3f %9.5f %9.6f %7.0fx %7.0fx\n", "  fresh process", "",
                    "", "", fresh[0], fresh[1], fresh[2], fresh_over_step.back(),
                    fresh_over_occt.back());
    }
    if (!over_step.empty())
        std::printf(
            "\nbest of %d alternating runs per file, CPU time; native load faster than "
            "brepscope's STEP import: median %.0fx, min %.0fx; than OCCT's read: median %.0fx, "
            "min %.0fx\n",
            runs, bench::median(over_step), *std::min_element(over_step.begin(), over_step.end()),
            bench::median(over_occt), *std::min_element(over_occt.begin(), over_occt.end()));
    if (!fresh_over_step.empty())
        std::printf(
            "one read per fresh process, best of %d: native load faster than brepscope's STEP "
            "import: median %.0fx, min %.0fx; than OCCT's read: median %.0fx, min %.0fx\n",
            runs, bench::median(fresh_over_step),
            *std::min_element(fresh_over_step.begin(), fresh_over_step.end()),
            bench::median(fresh_over_occt),
            *std::min_element(fresh_over_occt.begin(), fresh_over_occt.end()));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::strcmp(argv[1], "--child") == 0)
        return run_child(argv[2], argv[3]);
    if (argc == 4 && std::strcmp(argv[1], "--child-time") == 0)
        return run_timed_child(argv[2], argv[3]);
    if (argc > 1 && std::strcmp(argv[1], "--reference-child") == 0)
        return bench::run_reference_child(argc, argv);
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--reference") == 0)
            return bench::run_reference(argc, argv);

    int runs = 3;
    bool memory = true, check = true, analyze = false, native = false, queries = false;
    int points = 10000, distances = 200;
    int cube_row = 0;
    std::vector<bench::InputFile> files;
    bool named_inputs = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--runs" && i + 1 < argc) {
            runs = std::max(1, std::atoi(argv[++i]));
        } else if (a == "--no-memory") {
            memory = false;
        } else if (a == "--no-check") {
            check = false;
        } else if (a == "--analyze") {
            analyze = true;
        } else if (a == "--native") {
            native = true;
        } else if (a == "--queries") {
            queries = true;
        } else if (a == "--points" && i + 1 < argc) {
            points = std::max(1, std::atoi(argv[++i]));
        } else if (a == "--distances" && i + 1 < argc) {
            distances = std::max(0, std::atoi(argv[++i]));
        } else if (a == "--cube-row" && i + 1 < argc) {
            cube_row = std::max(1, std::atoi(argv[++i]));
        } else if (a.starts_with("--")) {
            return usage();
        } else {
            named_inputs = true;
            if (fs::is_directory(a)) {
                for (bench::InputFile& f : bench::step_files(a))
                    files.push_back(std::move(f));
            } else if (fs::is_regular_file(a)) {
                files.push_back({fs::path(a).filename().string(), a,
                                 static_cast<std::size_t>(fs::file_size(a))});
            } else {
                std::fprintf(stderr, "compare_occt: %s: no such file or folder\n", a.c_str());
                return 1;
            }
        }
    }
    if (!named_inputs)
        files = bench::step_files(bench::corpus_dir(BREPSCOPE_SOURCE_DIR));
    fs::path generated;
    if (cube_row > 0) {
#ifdef BREPSCOPE_HAVE_FIXTURES
        generated = fs::temp_directory_path() / ("brepscope_cube_row_" + std::to_string(cube_row) +
                                                 "_" + std::to_string(::getpid()) + ".stp");
        step::write(fixtures::cube_row(cube_row), generated);
        files.push_back({"cube_row_" + std::to_string(cube_row) + ".stp", generated,
                         static_cast<std::size_t>(fs::file_size(generated))});
#else
        std::fprintf(stderr, "compare_occt: --cube-row needs the fixtures library\n");
        return 2;
#endif
    }
    if (files.empty()) {
        std::fprintf(stderr, "compare_occt: no STEP files to compare\n");
        return 1;
    }
    silence_occt();
    if (queries)
        return bench::compare_queries(files, points, distances);
    if (native) {
        {  // warm-up, as below
            STEPControl_Reader reader;
            occt_read(reader, files.front().path);
        }
        const int rc = compare_native(files, runs);
        std::error_code ec;
        if (!generated.empty())
            fs::remove(generated, ec);
        return rc;
    }
    if (analyze) {
        {  // warm-up, as below
            STEPControl_Reader reader;
            occt_read(reader, files.front().path);
        }
        return compare_analyze(files, runs);
    }

    std::vector<Row> rows;
    for (const bench::InputFile& f : files)
        rows.push_back(Row{f, {}, {}, {}, {}, {}, {}, {}, false});

    // Memory first: a child's ru_maxrss also counts the address space it was forked from
    // (Linux keeps the pre-exec high-water mark), so children are started while this
    // process is as small as the idle child, before it has imported anything.
    std::optional<double> baseline;
    if (memory) {
        baseline = child_peak_rss("idle", files.front().path);
        for (Row& row : rows) {
            const auto net = [&](std::optional<double> peak) -> std::optional<double> {
                if (!peak || !baseline)
                    return std::nullopt;
                return std::max(0.0, *peak - *baseline);
            };
            row.occt_rss = net(child_peak_rss("occt", row.file.path));
            row.ours_rss = net(child_peak_rss("ours", row.file.path));
        }
    }

    // Warm-up: OCCT's first reader initialises its static tables and unit maps.
    {
        STEPControl_Reader reader;
        occt_read(reader, files.front().path);
        step::import_file(files.front().path);
    }

    step::ImportOptions with_pcurves;
    with_pcurves.attach_pcurves = true;
    for (Row& row : rows) {
        for (int run = 0; run < runs; ++run) {
            for (int k = 0; k < 3; ++k) {  // the order rotates from run to run
                const int op = (run + k) % 3;
                if (op == 0) {
                    STEPControl_Reader reader;
                    const Stopwatch clock;
                    OcctRead r = occt_read(reader, row.file.path);
                    clock.stop_into(row.occt_t);
                    if (run == 0) {
                        row.occt_ok = r.ok;
                        if (check)
                            row.occt = occt_answers(r.shape);
                    }
                } else if (op == 1) {
                    const Stopwatch clock;
                    const step::ImportResult r = step::import_file(row.file.path);
                    clock.stop_into(row.ours_t);
                } else {
                    // With the file's p-curves on the half-edges: what measures and the
                    // analyses read, and what OCCT's transfer builds too.
                    const Stopwatch clock;
                    const step::ImportResult r = step::import_file(row.file.path, with_pcurves);
                    clock.stop_into(row.ours_pcurves_t);
                    if (run == 0 && check)
                        row.ours = brepscope_answers(r);
                }
            }
        }
        std::fprintf(stderr, "%s: OCCT %.3f s, brepscope %.4f s (CPU)\n", row.file.name.c_str(),
                     row.occt_t.cpu, row.ours_t.cpu);
    }

    std::printf("%-34s %6s %8s %8s %7s %7s %9s %7s %8s %8s %6s", "file", "MB", "OCCT s", "ours s",
                "speed", "wall", "+pcurves", "speed", "OCCT MB", "ours MB", "mem");
    std::printf("\n");
    std::vector<double> speed, wall_speed, pcurves_speed, mem;
    Timing occt_total{0, 0}, ours_total{0, 0}, ours_pcurves_total{0, 0};
    double occt_rss_total = 0, ours_rss_total = 0;
    std::size_t mismatches = 0;
    for (const Row& row : rows) {
        const double ratio = row.occt_t.cpu / row.ours_t.cpu;
        const double wall_ratio = row.occt_t.wall / row.ours_t.wall;
        const double pcurves_ratio = row.occt_t.cpu / row.ours_pcurves_t.cpu;
        std::optional<double> mem_ratio;
        if (row.occt_rss && row.ours_rss && *row.ours_rss > 0)
            mem_ratio = *row.occt_rss / *row.ours_rss;
        std::printf("%-34s %6.2f %8.3f %8.4f %6.1fx %6.1fx %9.4f %6.1fx %8s %8s",
                    row.file.name.c_str(), static_cast<double>(row.file.bytes) / 1e6,
                    row.occt_t.cpu, row.ours_t.cpu, ratio, wall_ratio, row.ours_pcurves_t.cpu,
                    pcurves_ratio, mb(row.occt_rss).c_str(), mb(row.ours_rss).c_str());
        if (mem_ratio)
            std::printf(" %5.1fx", *mem_ratio);
        else
            std::printf(" %6s", "-");
        // Only files both readers turn into a B-Rep count in the ratios.
        const bool both = row.occt_ok && (!check || row.ours.ok);
        if (both && check && !agree(row))
            ++mismatches;
        std::printf("\n");
        if (!both)
            continue;
        speed.push_back(ratio);
        wall_speed.push_back(wall_ratio);
        pcurves_speed.push_back(pcurves_ratio);
        ours_pcurves_total.cpu += row.ours_pcurves_t.cpu;
        occt_total.cpu += row.occt_t.cpu;
        occt_total.wall += row.occt_t.wall;
        ours_total.cpu += row.ours_t.cpu;
        ours_total.wall += row.ours_t.wall;
        if (mem_ratio) {
            mem.push_back(*mem_ratio);
            occt_rss_total += *row.occt_rss;
            ours_rss_total += *row.ours_rss;
        }
    }
    std::printf("\nfiles both read as B-Rep: %zu of %zu; best of %d alternating runs per file\n",
                speed.size(), rows.size(), runs);
    const auto minmax = [](const std::vector<double>& v) {
        return v.empty() ? std::pair(0.0, 0.0)
                         : std::pair(*std::min_element(v.begin(), v.end()),
                                     *std::max_element(v.begin(), v.end()));
    };
    std::printf(
        "speed ratio OCCT/brepscope by CPU time: median file %.1fx, aggregate (total time) "
        "%.1fx, min %.1fx, max %.1fx\n",
        bench::median(speed), occt_total.cpu / ours_total.cpu, minmax(speed).first,
        minmax(speed).second);
    std::printf(
        "speed ratio OCCT/brepscope by wall time: median file %.1fx, aggregate %.1fx, min "
        "%.1fx, max %.1fx\n",
        bench::median(wall_speed), occt_total.wall / ours_total.wall, minmax(wall_speed).first,
        minmax(wall_speed).second);
    std::printf(
        "speed ratio OCCT/brepscope with p-curves attached, by CPU time: median file %.1fx, "
        "aggregate %.1fx, min %.1fx\n",
        bench::median(pcurves_speed), occt_total.cpu / ours_pcurves_total.cpu,
        minmax(pcurves_speed).first);
    if (!mem.empty())
        std::printf(
            "peak memory ratio OCCT/brepscope (above the %.1f MB of a child that imports "
            "nothing): median file %.1fx, aggregate %.1fx, min %.1fx\n",
            *baseline / 1e6, bench::median(mem), occt_rss_total / ours_rss_total,
            *std::min_element(mem.begin(), mem.end()));
    if (check) {
        std::printf("\n%-34s %6s %6s %14s %14s %8s %14s %14s %8s  %s\n", "file", "faces", "",
                    "area OCCT mm2", "brepscope", "rel", "volume OCCT", "brepscope", "rel",
                    "answers");
        for (const Row& row : rows) {
            std::string verdict = agree(row) ? "ok" : "DIFF";
            if (!row.occt.ok)
                verdict += " (OCCT: " + row.occt.problem + ")";
            if (!row.ours.problem.empty())
                verdict += " (brepscope: " + row.ours.problem + ")";
            std::printf("%-34s %6zu %6zu %14.6g %14.6g %8.1e %14.6g %14.6g %8.1e  %s\n",
                        row.file.name.c_str(), row.occt.faces, row.ours.faces, row.occt.area,
                        row.ours.area, relative_difference(row.occt.area, row.ours.area),
                        row.occt.volume, row.ours.volume,
                        relative_difference(row.occt.volume, row.ours.volume), verdict.c_str());
        }
    }
    if (check)
        std::printf(
            "answers (faces equal, area and volume within %.0e relative): %zu "
            "disagreement(s) among the files both read\n",
            kAnswerRelativeTolerance, mismatches);
    return 0;
}
