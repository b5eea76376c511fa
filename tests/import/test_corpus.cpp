// The corpus check: per-solid faces, edges (without seams and degenerate edges), seam edges
// and vertices against Open CASCADE 7.6's reading (../shared/corpus/reference-occt.jsonl).
//
// Differences are explained, not hidden. The one kind found: several exporters write a
// full periodic face (a cylinder between two circles, a cone between a circle and its
// apex vertex loop) with no seam edge. brepscope keeps the file's topology; OCCT's
// ShapeFix_Face::FixMissingSeam adds one seam edge per such face (splitting closed edges
// where the seam meets them, hence its extra edges and vertices). A solid is "explained"
// when its face count is equal, OCCT has more seams (and no fewer edges or vertices), and
// our model has full periodic faces without a seam; the table prints both seam counts.
// (OCCT's seam count is close to, not always equal to, the number of such faces: a torus
// face round both directions needs two seams, and ShapeFix merges some faces' seams.)

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"
#include "support/corpus.hpp"
#include "support/occt_reference.hpp"

using namespace brepscope;
using namespace brepscope::step;

namespace {

using RefSolid = test_support::OcctSolid;
using RefFile = test_support::OcctFile;

std::vector<RefFile> read_reference(const std::filesystem::path& p) {
    return test_support::read_occt_reference(p);
}

// Points sampled per edge to follow a loop round a rotation axis; a loop's winding is a
// whole number of turns, so a coarse sampling that never steps half a turn is exact.
constexpr int kWindingSamplesPerEdge = 16;

// Turns a loop makes about `axis` (signed, rounded): nonzero for a loop that goes all the
// way round a periodic face (a circle on a cylinder, two half-circles, ...).
long loop_turns(const topology::Model& m, topology::LoopId l, const Axis& axis) {
    const Vector3 z = axis.direction.normalized();
    const Vector3 x = z.unitOrthogonal();
    const Vector3 y = z.cross(x);
    double total = 0.0;
    std::optional<double> prev;
    auto visit = [&](const Point3& p) {
        const Vector3 d = p - axis.origin;
        const double a = std::atan2(d.dot(y), d.dot(x));
        if (prev) {
            double step = a - *prev;
            while (step > std::numbers::pi)
                step -= 2 * std::numbers::pi;
            while (step < -std::numbers::pi)
                step += 2 * std::numbers::pi;
            total += step;
        }
        prev = a;
    };
    for (const auto h : topology::loop_half_edges(m, l)) {
        const topology::HalfEdge& he = m.half_edge(h);
        const topology::Edge& e = m.edge(he.edge);
        if (!e.curve.valid())
            continue;
        const Curve& c = m.curve(e.curve);
        const double t0 = m.start_parameter(h), t1 = m.end_parameter(h);
        for (int i = 0; i <= kWindingSamplesPerEdge; ++i)
            visit(point(c, t0 + (t1 - t0) * i / kWindingSamplesPerEdge));
    }
    return std::lround(total / (2 * std::numbers::pi));
}

// Faces on a periodic surface of revolution with no seam edge although one of their loops
// goes all the way round the axis (or is a vertex loop at an apex / pole): full periodic
// faces written seamless.
long seamless_full_periodic_faces(const topology::Model& m, topology::SolidId solid) {
    long n = 0;
    for (const auto sh : topology::solid_shells(m, solid)) {
        for (const auto f : topology::shell_faces(m, sh)) {
            const Surface& s = m.face_surface(f);
            const auto axis = rotation_axis(s);
            if (!axis || (!is_u_periodic(s) && !is_v_periodic(s)))
                continue;
            bool seam = false, round = false;
            for (const auto e : topology::face_edges(m, f))
                seam = seam || topology::is_seam(m, e);
            for (const auto l : topology::face_loops(m, f))
                round = round || !m.loop(l).first.valid() || loop_turns(m, l, *axis) != 0;
            if (!seam && round)
                ++n;
        }
    }
    return n;
}

}  // namespace

TEST_CASE("corpus: per-solid topology agrees with Open CASCADE's reading") {
    const auto root = test_support::corpus_root();
    if (!root || !std::filesystem::exists(*root / "reference-occt.jsonl")) {
        WARN("../shared/corpus not found: skipping the corpus comparison");
        return;
    }
    const std::filesystem::path& corpus = *root;
    const auto refs = read_reference(corpus / "reference-occt.jsonl");
    REQUIRE(refs.size() >= 30);
    std::size_t files = 0, solids = 0, exact = 0, explained = 0;
    std::ostringstream table;
    table << std::left << std::setw(40) << "file"
          << " solids exact explained other\n";
    for (const RefFile& ref : refs) {
        const ImportResult r = import_file(corpus / ref.file);
        INFO(ref.file);
        if (!ref.ok) {
            // OCCT cannot transfer it (the tessellated-only file): a clear no-B-Rep report.
            CHECK_FALSE(r.has_brep());
            bool said = false;
            for (const auto& d : r.diagnostics)
                said = said || d.kind == ImportDiagnosticKind::no_brep;
            CHECK(said);
            table << std::setw(40) << ref.file << " OCCT fails; brepscope: no B-Rep (reported)\n";
            continue;
        }
        ++files;
        CHECK(r.error_count() == 0);
        REQUIRE(r.solids.size() == ref.solids.size());
        std::size_t fe = 0, fx = 0, fo = 0;
        for (std::size_t i = 0; i < ref.solids.size(); ++i) {
            const RefSolid& o = ref.solids[i];
            const SolidCounts c = count_solid(r.model, r.solids[i].solid);
            const bool same = o.faces == static_cast<long>(c.faces) &&
                              o.edges == static_cast<long>(c.edges) &&
                              o.seams == static_cast<long>(c.seam_edges) &&
                              o.vertices == static_cast<long>(c.vertices);
            if (same) {
                ++fe;
                continue;
            }
            const long missing = seamless_full_periodic_faces(r.model, r.solids[i].solid);
            // OCCT only adds: same faces, more seams (and with them more edges and vertices),
            // and our model has full periodic faces written without a seam.
            if (o.faces == static_cast<long>(c.faces) && missing > 0 &&
                o.seams > static_cast<long>(c.seam_edges) &&
                o.edges >= static_cast<long>(c.edges) &&
                o.vertices >= static_cast<long>(c.vertices)) {
                ++fx;
                table << "  healed by OCCT: " << ref.file << " solid " << i << ": " << missing
                      << " seamless full periodic faces; seams OCCT " << o.seams << " vs file "
                      << c.seam_edges << ", edges " << o.edges << " vs " << c.edges << ", vertices "
                      << o.vertices << " vs " << c.vertices << "\n";
            } else {
                ++fo;
                table << "  unexplained: missing seams " << missing << ": " << ref.file << " solid "
                      << i << ": OCCT " << o.faces << "/" << o.edges << "/" << o.seams << "/"
                      << o.vertices << ", brepscope " << c.faces << "/" << c.edges << "/"
                      << c.seam_edges << "/" << c.vertices << "\n";
            }
        }
        solids += ref.solids.size();
        exact += fe;
        explained += fx;
        table << std::setw(40) << ref.file << " " << std::setw(6) << ref.solids.size() << " "
              << std::setw(5) << fe << " " << std::setw(9) << fx << " " << fo << "\n";
    }
    table << "files " << files << ", solids " << solids << ", exact " << exact << ", explained "
          << explained << "\n";
    std::cout << table.str();
    CHECK(exact + explained == solids);
    CHECK(static_cast<double>(exact + explained) >= 0.99 * static_cast<double>(solids));
}
