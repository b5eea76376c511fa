#include <array>
#include <iostream>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "analyze.hpp"
#include "batch.hpp"
#include "brepscope/kernel/version.hpp"
#include "check.hpp"
#include "complexity.hpp"
#include "convert.hpp"
#include "demo.hpp"
#include "heap_reserve.hpp"
#include "info.hpp"
#include "query.hpp"
#include "report.hpp"
#include "sector.hpp"
#include "symmetry.hpp"
#include "tessellate.hpp"

namespace {

constexpr std::string_view kUsage = R"(usage: brepscope <command> [options]

commands:
  demo          run a short self-check of the geometry kernel
  info FILE...  read STEP files and print units, tolerance and per-solid counts
                (--json: one JSON object per file; --mm: lengths in millimetres)
  complexity FILE... --element-size S
                meshing complexity C of each solid with its base and negative metrics
                and every counted item (--view maximal|file, --json, --all, --timing)
  analyze FILE...
                info, complexity and symmetry together (element size: --element-size S,
                default 1/50 of the part's diagonal; symmetry axis: --axis, default
                proposed)
  symmetry FILE... [--axis ox,oy,oz,dx,dy,dz|x|y|z|auto] [--json]
                cyclic symmetry about an axis (default: proposed; "no dominant axis"
                when none carries a tenth of the area): face classes, groups, patterns,
                interactions, area fractions
  sector FILE -o SECTOR.step [--pattern K] [--solid I] [--axis ...|auto] [--json]
                one sector of a cyclic solid as a solid of its own, written as STEP: cut
                by two half-planes through the axis where they cross only planes normal
                to it and surfaces turned about it (default: the
                sector every full-circle group repeats, 360/gcd of their copies)
  check FILE... [--json]
                every finding about each file (reader, importer, validator, faces not
                measured) with line, #id, kind and a hint, and a summary
  tessellate FILE -o OUT.glb|OUT.obj [--definitions]
                triangle mesh of every placed solid, with each triangle's face id
  query FILE [--classify X,Y,Z] [--distance X,Y,Z] [--ray OX,OY,OZ,DX,DY,DZ]
        [--points FILE --as classify|distance|ray] [--all] [--json]
                inside / outside / on, the closest boundary point (face, edge or
                vertex with its #id) and the hits of a ray, on the exact geometry
  report FILE... -o OUT.html|DIR [--element-size S] [--axis ...|auto]
                one self-contained HTML page per file: a 3D view coloured by face class,
                cyclic groups and cut planes, each complexity item kind and the sweep,
                and the analysis in a side panel (several files: DIR/index.html too)
  convert IN OUT [--pcurves]
                between STEP and brepscope's native file (OUT.bsm: exact and checksummed,
                loads tens of times faster than STEP; OUT.step|.stp). Every command reads
                either kind of file
  batch DIR|@LIST|FILE... -o RESULTS.jsonl [--jobs N] [--shard I/N] [--timeout S]
        [--max-memory MB] [--resume] [--element-size S|auto] [--axis ...|auto]
                analyze a library: each file in its own worker process (a crash, hang
                or memory blow-up is that file's record), one JSON line per file sorted
                by path, a summary and a histogram of log10 C (RESULTS.svg)
  --version     print the version
  --help        print this help

exit codes (with several files the worst decides): 0 done; 1 a file could not be read
(or no B-Rep in it); 2 usage error; 4 read with errors that change the answers (check:
any error finding); 3 read, but some answer is incomplete (a face not measured, a solid
without volume or area fractions): what is known is printed, with the reason
)";

}  // namespace

using Verb = int (*)(std::span<const std::string_view>, std::ostream&, std::ostream&);

// Each command and the function that runs it (one file per command in cli/).
constexpr std::array<std::pair<std::string_view, Verb>, 12> kVerbs = {{
    {"info", brepscope::cli::run_info},
    {"complexity", brepscope::cli::run_complexity},
    {"analyze", brepscope::cli::run_analyze},
    {"symmetry", brepscope::cli::run_symmetry},
    {"sector", brepscope::cli::run_sector},
    {"check", brepscope::cli::run_check},
    {"report", brepscope::cli::run_report},
    {"batch", brepscope::cli::run_batch},
    {"batch-worker", brepscope::cli::run_batch_worker},
    {"query", brepscope::cli::run_query},
    {"tessellate", brepscope::cli::run_tessellate},
    {"convert", brepscope::cli::run_convert},
}};

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << kUsage;
        return 2;
    }
    const std::string_view cmd = argv[1];
    const std::vector<std::string_view> args(argv + 2, argv + argc);
    brepscope::cli::reserve_heap(args);
    if (cmd == "--version" || cmd == "version") {
        std::cout << "brepscope " << brepscope::version() << "\n";
        return 0;
    }
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
        std::cout << kUsage;
        return 0;
    }
    for (const auto& [name, run] : kVerbs)
        if (cmd == name)
            return run(args, std::cout, std::cerr);
    if (cmd == "demo")
        return brepscope::cli::run_demo(std::cout);
    std::cerr << "brepscope: unknown command '" << cmd << "'\n" << kUsage;
    return 2;
}
