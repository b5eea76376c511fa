// The corpus check of the measures: per-solid surface area and volume against Open
// CASCADE 7.6's (../shared/corpus/reference-occt.jsonl, adaptive integration to 1e-9), and
// watertight tessellations of every corpus solid. Solids are matched by index: the
// importer expands assemblies in the same deterministic order as OCCT's transfer (the
// import corpus test checks the per-solid counts in that order).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/measures/measures.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"
#include "support/corpus.hpp"
#include "support/occt_reference.hpp"

using namespace brepscope;
using namespace brepscope::analysis::measures;

namespace {

using RefSolid = test_support::OcctSolid;
using RefFile = test_support::OcctFile;

std::vector<RefFile> read_reference(const std::filesystem::path& p) {
    return test_support::read_occt_reference(p);
}

// The corpus beside the source folder (the one lookup all corpus tests share), or where it
// would be, for the skip message.
std::filesystem::path corpus_dir() {
    return test_support::corpus_root().value_or(
        (test_support::source_dir() / ".." / "shared" / "corpus").lexically_normal());
}

// Fraction of corpus solids whose area (and volume) agree with OCCT to 1e-6 relative, or
// differ for a reason shown below (kExplained) and checked here. The target is 0.99
// (docs/architecture.md#measure-accuracy); reached: 55/55 areas, 55/55 volumes.
constexpr double kAgreedOrExplainedAreaFraction = 1.0;
constexpr double kAgreedOrExplainedVolumeFraction = 1.0;
// Fraction that agree outright (46/55 areas, 47/55 volumes), so that it cannot regress.
constexpr double kAgreedFraction = 0.83;
constexpr double kAgreement = 1e-6;

double relative(double ours, double ref) {
    return std::abs(ours - ref) / std::max(std::abs(ref), 1e-300);
}

// A face whose boundary is uncertain: its edges leave its surface (occt_pcurve_gap 0), or
// Open CASCADE's fitted p-curves leave its edges by occt_pcurve_gap (OCCT's edge tolerance
// after its same-parameter check, read with the throwaway program below).
struct GapFace {
    std::int64_t step_id;
    double occt_pcurve_gap = 0.0;
};

// A face whose reference area is wrong, with its exact area and Open CASCADE's.
struct ExactFace {
    std::int64_t step_id;
    double exact_area;
    double occt_area;  ///< BRepGProp::SurfaceProperties at eps 1e-12 (OCCT 7.6.3)
};

// A face whose exact area follows from its edges alone (independent of our (u, v) domain,
// triangulation and quadrature): a plane's by Green's theorem, a sphere's as r² times the
// solid angle its loops enclose. `band` is how far the file leaves its boundary open: the
// file's linear tolerance along every edge (the reference's fitted p-curves may lie
// anywhere within it), or only the distance of its edge curves' ends from their vertices.
struct ClosedFormFace {
    enum class Band { file_tolerance, curve_ends };
    std::int64_t step_id;
    Band band;
};

// Solids where OCCT's reference is wrong, and the evidence. Both kinds were found with a
// throwaway program outside the repository (OCCT never enters the build) that read each
// file with STEPControl_Reader and ran BRepGProp per face and per solid at eps 1e-12.
struct Explained {
    const char* file;
    std::vector<std::size_t> solids;
    const char* reason;
    /// Faces whose exact area is known in closed form: the reference is corrected by
    /// OCCT's error on them, and our face areas must be the closed forms.
    std::vector<ExactFace> faces;
    /// OCCT's own values at a tighter integration setting (0 when not used).
    double occt_tight_area = 0.0, occt_tight_volume = 0.0;
    /// Faces whose edge curves leave the face's surface by more than the file's linear
    /// tolerance (where a face's boundary lies is then defined only to that gap), or whose
    /// OCCT p-curves leave their edges while ours follow them.
    std::vector<GapFace> gap_faces;
    /// Faces whose exact areas are computed here from their edges: ours must equal them,
    /// and the reference may differ from ours by at most the band the file leaves open.
    std::vector<ClosedFormFace> closed_form_faces = {};
};

constexpr double kPi = 3.14159265358979323846;

const std::vector<Explained>& explained() {
    static const std::vector<Explained> table = {
        // Planar B-spline patches (bilinear QUASI_UNIFORM_SURFACE) trimmed by exact
        // rational circles (weights 1, 1/2, 1 on 120-degree arcs, control points to 15
        // digits): the file has no PCURVEs, so OCCT fits approximate p-curves, and its face
        // areas are off by 6.5e-6 (disc of radius 5: 78.54032 instead of 25 pi), 2.3e-6
        // (15 x 20 plate with a hole of radius 5: 221.45968 instead of 300 - 25 pi).
        {"step/dm1-id-214.stp",
         {1, 2, 3},
         "OCCT's approximate p-curves on planar B-spline faces trimmed by exact circles",
         {{356, 25.0 * kPi, 78.5403230318},
          {438, 56.25 * kPi, 176.715726822},
          {501, 31.25 * kPi, 98.1754037898}},
         0.0,
         0.0,
         {}},
        {"step/dm1-id-214.stp",
         {4, 5, 6},
         "OCCT's approximate p-curves on planar B-spline faces trimmed by exact circles",
         {{1414, 300.0 - 25.0 * kPi, 221.459676968}, {1445, 300.0 - 25.0 * kPi, 221.459676968}},
         0.0,
         0.0,
         {}},
        // OCCT's adaptive integration at the reference's 1e-9 stops early on this export:
        // at 1e-12 its own values move by 1.4e-5 (area) and 3.6e-5 (volume), to within
        // 1e-6 of ours; the other exports of the part do not move.
        {"step/nist_ctc_02_asme1_ap203.stp",
         {0},
         "OCCT's integration at 1e-9 is off by 1.4e-5; at 1e-12 it agrees",
         {},
         2481838.22306917,
         47101295.0787558,
         {}},
        // B-spline faces whose edges run up to 0.0072 mm (circle #5119) and 0.0096 mm
        // (#5176) off and outside the patch (file tolerance 0.005 mm): OCCT's projected
        // p-curves extrapolate the patch down to v = -1.57e-4, ours stop at its edge, so
        // face #8488 is 0.494 mm2 larger in OCCT and accounts for -128 of the -137 mm3
        // volume difference (per-face flux about the origin, BRepGProp_Vinert at 1e-12).
        // OCCT at 1e-12 moves by 2.5e-8 only: its reference is converged.
        {"step/nist_ctc_02_asme1_ap242-e1.stp",
         {0},
         "edges off their B-spline patch beyond the file tolerance",
         {},
         0.0,
         0.0,
         {{8488}}},
        // The same on four 407 mm2 B-spline faces: edges #2797, #2769 (and their copies) up
        // to 0.0207 mm off the patch edges v = 0, 1; OCCT's faces are 0.259 mm2 larger
        // each, together the whole area difference (-1.03 mm2) and volume difference.
        {"step/nist_ctc_05_asme1_ap242-e1.stp",
         {0},
         "edges off their B-spline patch beyond the file tolerance",
         {},
         0.0,
         0.0,
         {{1404}, {1408}, {1420}, {1423}}},
        // No PCURVEs in the file: OCCT fits its own, and on these B-spline faces they end up
        // 0.092 mm (#15455, #15552) and 0.0615 mm (#14741, #14841, #19173, #19334) off
        // their edges (OCCT's edge tolerances), while the edges lie within 0.0011 mm of the
        // surfaces; the six faces carry -302 of the -316 mm3 volume difference (per-face
        // flux about the origin). OCCT at 1e-12 moves by 1e-11 only.
        {"step/nist_ctc_02_asme1_rc.stp",
         {0},
         "OCCT's fitted p-curves off their edges on B-spline faces",
         {},
         0.0,
         0.0,
         {{15455, 0.0924},
          {15552, 0.0919},
          {14741, 0.0615},
          {14841, 0.0615},
          {19173, 0.0615},
          {19334, 0.0615}}},
        // No PCURVEs in the file, tolerance 0.127 mm; per face by STEP id (BRepGProp at
        // 1e-12, a throwaway program) the difference sits on two groups of faces.
        // 16 sphere corners (radius 1.524, 3.048 mm): OCCT's fitted p-curves leave their
        // edges by up to 0.126 mm (its edge tolerances; 0.0008 mm on the two corners it gets
        // right, #6743 and #8272) and its areas are off by -0.23 to +0.22 mm2, up to 9 %
        // (#8201: 3.796 mm2, where ours, the closed form and all 8 copies of the corner give
        // 3.5672). Ours are the closed forms (r² × solid angle of the edges) to 4e-7, except
        // #4808, whose vertex 0.067 mm from the pole (inside the tolerance) we take, as OCCT
        // does, for the pole: 0.0078 mm2 off (the cap up to the vertex is 0.0141 mm2, the
        // one within the tolerance 0.0507 mm2). Three planes, each with one line edge
        // (#7432, #8362, #7798) 0.00074 mm beside both its vertices: ours follow the lines
        // (Green's theorem on the edges, to 1e-11), OCCT the vertices, 0.222, 0.222 and
        // 0.156 mm2 apart. Spheres carry -1.03 mm2 and +144 mm3 (flux about the origin),
        // planes -0.60 mm2 and -24 mm3 of the -1.46 mm2 and +81 mm3. OCCT's surface does not
        // close (its ∮ n dA is 1.56 mm2, ours 0.021 mm2), so its volume moves by up to
        // 160 mm3 with the reference point; at 1e-12 it moves by 1e-11 only.
        {"step/nist_ftc_07_asme1_ap242-e2.stp",
         {0},
         "OCCT's fitted p-curves off the edges of sphere corners; line edges off their vertices",
         {},
         0.0,
         0.0,
         {},
         {{8201, ClosedFormFace::Band::file_tolerance},
          {7531, ClosedFormFace::Band::file_tolerance},
          {7236, ClosedFormFace::Band::file_tolerance},
          {12261, ClosedFormFace::Band::file_tolerance},
          {12523, ClosedFormFace::Band::file_tolerance},
          {12233, ClosedFormFace::Band::file_tolerance},
          {12599, ClosedFormFace::Band::file_tolerance},
          {4044, ClosedFormFace::Band::file_tolerance},
          {5538, ClosedFormFace::Band::file_tolerance},
          {5475, ClosedFormFace::Band::file_tolerance},
          {7602, ClosedFormFace::Band::file_tolerance},
          {4745, ClosedFormFace::Band::file_tolerance},
          {4127, ClosedFormFace::Band::file_tolerance},
          {6926, ClosedFormFace::Band::file_tolerance},
          {7173, ClosedFormFace::Band::file_tolerance},
          {4808, ClosedFormFace::Band::file_tolerance},
          {7449, ClosedFormFace::Band::curve_ends},
          {8395, ClosedFormFace::Band::curve_ends},
          {8127, ClosedFormFace::Band::curve_ends}}},
    };
    return table;
}

const Explained* explanation(const std::string& file, std::size_t solid) {
    for (const Explained& e : explained()) {
        if (file == e.file &&
            std::find(e.solids.begin(), e.solids.end(), solid) != e.solids.end()) {
            return &e;
        }
    }
    return nullptr;
}

std::vector<topology::FaceId> solid_faces(const topology::Model& m, topology::SolidId s) {
    std::vector<topology::FaceId> faces;
    for (const topology::ShellId sh : topology::solid_shells(m, s)) {
        for (const topology::FaceId f : topology::shell_faces(m, sh)) {
            faces.push_back(f);
        }
    }
    return faces;
}

// Samples per edge when measuring how far an edge curve leaves its face's surface.
constexpr int kGapSamples = 64;

// Largest distance of the edges of `face` from its surface, and the area within which its
// boundary is undefined: a strip of twice that distance along each edge (the clamped and
// the extrapolated foot points of a sample are each within the gap of it).
struct FaceGap {
    double max_gap = 0.0;
    double ambiguous_area = 0.0;
    double perimeter = 0.0;
};

FaceGap face_gap(const topology::Model& m, topology::FaceId face, const Tolerance& tol) {
    FaceGap out;
    const Surface& s = m.face_surface(face);
    for (const topology::EdgeId e : topology::face_edges(m, face)) {
        const topology::Edge& edge = m.edge(e);
        if (edge.degenerate || !m.contains(edge.curve))
            continue;
        double gap = 0.0;
        for (int i = 0; i <= kGapSamples; ++i) {
            const double t = edge.range.lo + edge.range.length() * i / kGapSamples;
            gap = std::max(gap, project(s, point(m.curve(edge.curve), t), tol).distance);
        }
        out.max_gap = std::max(out.max_gap, gap);
        out.ambiguous_area += 2.0 * gap * edge_length(m, e);
        out.perimeter += edge_length(m, e);
    }
    return out;
}

// Samples per edge for the closed-form areas: the straight (plane) or great-circle (sphere)
// polygon through them converges as 1/n², and two levels are extrapolated.
constexpr int kClosedFormSamples = 256;
// How closely our area of a closed-form face must match it (relative).
constexpr double kClosedFormAgreement = 1e-6;

// A loop as points: each half-edge from its start vertex through its curve to its end
// vertex (a curve end off its vertex is joined to it straight, as our domain does).
std::vector<Point3> loop_polyline(const topology::Model& m, topology::LoopId l, int n) {
    std::vector<Point3> pts;
    for (const topology::HalfEdgeId h : topology::loop_half_edges(m, l)) {
        const topology::Edge& e = m.edge(m.half_edge(h).edge);
        pts.push_back(m.vertex(m.start_vertex(h)).point);
        if (!e.degenerate && m.contains(e.curve)) {
            const double t0 = m.start_parameter(h), t1 = m.end_parameter(h);
            for (int i = 0; i <= n; ++i) {
                pts.push_back(point(m.curve(e.curve), t0 + (t1 - t0) * i / n));
            }
        }
        pts.push_back(m.vertex(m.end_vertex(h)).point);
    }
    return pts;
}

// Area enclosed by the face's loops, counter-clockwise about the face normal: Green's
// theorem on a plane, r² × the solid angle on a sphere (each loop's polygon fanned from
// one point q of the sphere, Van Oosterom and Strackee's signed triangle angles).
std::optional<double> loops_area(const topology::Model& m, topology::FaceId f, int n) {
    const Surface& s = m.face_surface(f);
    const double sense = m.face(f).same_sense ? 1.0 : -1.0;
    if (const auto* pl = std::get_if<Plane>(&s)) {
        const Point3 o = pl->frame().origin();
        double twice = 0.0;
        for (const topology::LoopId l : topology::face_loops(m, f)) {
            const std::vector<Point3> p = loop_polyline(m, l, n);
            for (std::size_t i = 0; i < p.size(); ++i) {
                twice += (p[i] - o).cross(p[(i + 1) % p.size()] - o).dot(pl->frame().z());
            }
        }
        return 0.5 * sense * twice;
    }
    if (const auto* sp = std::get_if<SphericalSurface>(&s)) {
        std::vector<std::vector<Vector3>> loops;
        Vector3 mean = Vector3::Zero();
        for (const topology::LoopId l : topology::face_loops(m, f)) {
            loops.emplace_back();
            for (const Point3& p : loop_polyline(m, l, n)) {
                loops.back().push_back((p - sp->center()).normalized());
                mean += loops.back().back();
            }
        }
        if (loops.empty() || loops.front().empty())
            return std::nullopt;
        const Vector3 q = mean.norm() > 0.0 ? Vector3(mean.normalized()) : loops.front().front();
        double omega = 0.0;
        for (const std::vector<Vector3>& p : loops) {
            for (std::size_t i = 0; i < p.size(); ++i) {
                const Vector3& a = p[i];
                const Vector3& b = p[(i + 1) % p.size()];
                omega += 2.0 * std::atan2(q.dot(a.cross(b)), 1.0 + q.dot(a) + a.dot(b) + b.dot(q));
            }
        }
        omega = std::fmod(sense * omega, 4.0 * kPi);
        if (omega < 0.0)
            omega += 4.0 * kPi;
        return omega * sp->radius() * sp->radius();
    }
    return std::nullopt;
}

// The closed form of a face's area (extrapolated from n and 2n samples per edge), and the
// area its own definition leaves open: a vertex within the linear tolerance of a sphere's
// pole may be the pole (the loop then passes through it) or not (it then winds round it);
// the two differ only inside the cap of points within the tolerance of the pole, of area
// π tol² (Archimedes: a cap's area is π times its chord from the pole squared).
struct ClosedForm {
    double area = 0.0;
    double pole_ambiguity = 0.0;
};

std::optional<ClosedForm> closed_form(const topology::Model& m, topology::FaceId f,
                                      const Tolerance& tol) {
    const std::optional<double> a1 = loops_area(m, f, kClosedFormSamples);
    const std::optional<double> a2 = loops_area(m, f, 2 * kClosedFormSamples);
    if (!a1 || !a2)
        return std::nullopt;
    ClosedForm out;
    out.area = *a2 + (*a2 - *a1) / 3.0;
    std::vector<topology::VertexId> seen;
    for (const topology::LoopId l : topology::face_loops(m, f)) {
        for (const topology::HalfEdgeId h : topology::loop_half_edges(m, l)) {
            const topology::VertexId v = m.start_vertex(h);
            if (std::find(seen.begin(), seen.end(), v) != seen.end())
                continue;
            seen.push_back(v);
            for (const Singularity& sg : singularities(m.face_surface(f), tol)) {
                if ((m.vertex(v).point - sg.point).norm() <= tol.linear())
                    out.pole_ambiguity += kPi * tol.linear() * tol.linear();
            }
        }
    }
    return out;
}

// The area within which the file leaves a face's boundary open (ClosedFormFace::Band).
double band_area(const topology::Model& m, topology::FaceId f, ClosedFormFace::Band band,
                 const Tolerance& tol) {
    double area = 0.0;
    for (const topology::EdgeId id : topology::face_edges(m, f)) {
        const topology::Edge& e = m.edge(id);
        if (e.degenerate || !m.contains(e.curve) || topology::is_seam(m, id))
            continue;
        double width = tol.linear();
        if (band == ClosedFormFace::Band::curve_ends) {
            const Curve& c = m.curve(e.curve);
            const Point3 a = point(c, e.same_sense ? e.range.lo : e.range.hi);
            const Point3 b = point(c, e.same_sense ? e.range.hi : e.range.lo);
            width =
                std::max((a - m.vertex(e.start).point).norm(), (b - m.vertex(e.end).point).norm());
        }
        area += width * edge_length(m, id);
    }
    return area;
}

// Checks an explanation on one solid; returns whether our area and volume agree with the
// corrected reference.
bool explained_agrees(const Explained& e, const step::ImportResult& r, topology::SolidId def,
                      const MassProperties& mp, const test_support::OcctSolid& ref,
                      std::ostringstream& why) {
    if (e.occt_tight_area > 0.0) {
        const double ea = relative(mp.area, e.occt_tight_area);
        const double ev = relative(mp.volume, e.occt_tight_volume);
        why << " [" << e.reason << ": vs OCCT at 1e-12 area " << ea << ", volume " << ev << "]";
        return ea <= kAgreement && ev <= kAgreement;
    }
    const std::vector<topology::FaceId> faces = solid_faces(r.model, def);
    const double size = model_size(r.model);
    if (!e.closed_form_faces.empty()) {
        // Ours equal the closed forms on the named faces; the reference may differ from us
        // there by the band the file leaves open, and by that times size / 3 in volume.
        double band = 0.0;
        bool exact = true;
        for (const ClosedFormFace& cf : e.closed_form_faces) {
            const auto f = std::find_if(faces.begin(), faces.end(), [&](topology::FaceId x) {
                return r.model.source_id(topology::ref(x)) == cf.step_id;
            });
            REQUIRE(f != faces.end());
            const std::optional<ClosedForm> c = closed_form(r.model, *f, r.tolerance);
            const std::optional<double> a = face_area(r.model, *f, r.tolerance);
            REQUIRE(c.has_value());
            REQUIRE(a.has_value());
            const double off = std::abs(*a - c->area);
            const double allowed = kClosedFormAgreement * c->area + c->pole_ambiguity;
            INFO("face #" << cf.step_id << ": " << std::setprecision(12) << *a << " vs closed form "
                          << c->area << " (pole ambiguity " << c->pole_ambiguity << ")");
            CHECK(off <= allowed);
            exact = exact && off <= allowed;
            band += band_area(r.model, *f, cf.band, r.tolerance);
        }
        const double da = std::abs(mp.area - ref.area), dv = std::abs(mp.volume - ref.volume);
        const double dv_max = band * size / 3.0;
        why << " [" << e.reason << ": area off by " << da << " <= " << band << ", volume off by "
            << dv << " <= " << dv_max << "]";
        return exact && dv_max > kAgreement * std::abs(ref.volume) && da <= band && dv <= dv_max;
    }
    if (!e.gap_faces.empty()) {
        // The file leaves these faces' boundaries undefined by more than 1e-6 of the
        // volume; our values must differ from OCCT's by no more than that ambiguity.
        double ambiguous = 0.0;
        bool gaps = true;
        for (const GapFace& gf : e.gap_faces) {
            const std::int64_t id = gf.step_id;
            const auto f = std::find_if(faces.begin(), faces.end(), [&](topology::FaceId x) {
                return r.model.source_id(topology::ref(x)) == id;
            });
            REQUIRE(f != faces.end());
            const FaceGap g = face_gap(r.model, *f, r.tolerance);
            INFO("face #" << id << ": edges up to " << g.max_gap << " off the surface");
            if (gf.occt_pcurve_gap > 0.0) {
                // Our boundary follows the edges; OCCT's is off by up to its gap along each.
                CHECK(g.max_gap < gf.occt_pcurve_gap);
                gaps = gaps && g.max_gap < gf.occt_pcurve_gap;
                ambiguous += gf.occt_pcurve_gap * g.perimeter;
            } else {
                CHECK(g.max_gap > r.tolerance.linear());
                gaps = gaps && g.max_gap > r.tolerance.linear();
                ambiguous += g.ambiguous_area;
            }
        }
        const double da = std::abs(mp.area - ref.area), dv = std::abs(mp.volume - ref.volume);
        const double dv_max = ambiguous * size / 3.0;
        why << " [" << e.reason << ": area off by " << da << " <= " << ambiguous
            << ", volume off by " << dv << " <= " << dv_max << "]";
        return gaps && dv_max > kAgreement * std::abs(ref.volume) && da <= ambiguous &&
               dv <= dv_max;
    }
    // Our areas of the closed-form faces, and OCCT's error on them.
    double occt_excess = 0.0, excess_abs = 0.0;
    bool faces_exact = true;
    for (const ExactFace& xf : e.faces) {
        const auto f = std::find_if(faces.begin(), faces.end(), [&](topology::FaceId id) {
            return r.model.source_id(topology::ref(id)) == xf.step_id;
        });
        REQUIRE(f != faces.end());
        const std::optional<double> a = face_area(r.model, *f, r.tolerance);
        REQUIRE(a.has_value());
        INFO("face #" << xf.step_id << ": " << *a << " vs closed form " << xf.exact_area);
        CHECK(relative(*a, xf.exact_area) <= 1e-9);
        faces_exact = faces_exact && relative(*a, xf.exact_area) <= 1e-9;
        occt_excess += xf.occt_area - xf.exact_area;
        excess_abs += std::abs(xf.occt_area - xf.exact_area);
    }
    // The area reference corrected exactly; OCCT's volume error from those faces is at
    // most their area error times the solid's size over 3 (flux of r·n, |r| <= size).
    const double ea = relative(mp.area, ref.area - occt_excess);
    const double dv = std::abs(mp.volume - ref.volume);
    why << " [" << e.reason << ": vs corrected area " << ea << ", volume off by " << dv
        << " <= " << excess_abs * size / 3.0 << "]";
    return faces_exact && ea <= kAgreement &&
           dv <= kAgreement * std::abs(ref.volume) + excess_abs * size / 3.0;
}

}  // namespace

TEST_CASE("corpus: per-solid area and volume agree with Open CASCADE to 1e-6") {
    const std::filesystem::path corpus = corpus_dir();
    if (!std::filesystem::exists(corpus / "reference-occt.jsonl")) {
        WARN("corpus not found at " << corpus.string() << ": skipping the area/volume check");
        return;
    }
    const auto refs = read_reference(corpus / "reference-occt.jsonl");
    REQUIRE(refs.size() >= 30);
    struct Row {
        double err;
        std::string what;
    };
    std::vector<Row> area_rows, volume_rows;
    std::size_t solids = 0, area_ok = 0, volume_ok = 0, explained_area = 0, explained_volume = 0;
    for (const RefFile& ref : refs) {
        if (!ref.ok)
            continue;
        step::ImportOptions opt;
        opt.attach_pcurves = true;
        opt.target_length_unit_m = 1e-3;  // OCCT reports millimetres
        const step::ImportResult r = step::import_file(corpus / ref.file, opt);
        INFO(ref.file);
        REQUIRE(r.solids.size() == ref.solids.size());
        std::map<topology::SolidId, MassProperties> by_definition;  // placements are rigid
        for (std::size_t i = 0; i < ref.solids.size(); ++i) {
            const topology::SolidId def = r.solids[i].solid;
            if (!by_definition.count(def))
                by_definition.emplace(def, solid_mass_properties(r.model, def, r.tolerance));
            const MassProperties& mp = by_definition.at(def);
            const double ea = relative(mp.area, ref.solids[i].area);
            const double ev = relative(mp.volume, ref.solids[i].volume);
            ++solids;
            area_ok += ea <= kAgreement ? 1 : 0;
            volume_ok += ev <= kAgreement ? 1 : 0;
            std::ostringstream w;
            w << ref.file << " solid " << i << ": area " << std::setprecision(12) << mp.area
              << " vs " << ref.solids[i].area << ", volume " << mp.volume << " vs "
              << ref.solids[i].volume << ", failed faces " << mp.failed_faces.size();
            if (!mp.failed_faces.empty())
                w << " (first: " << mp.failed_faces.front().second << ")";
            if (const Explained* e = explanation(ref.file, i)) {
                const bool agrees = explained_agrees(*e, r, def, mp, ref.solids[i], w);
                INFO(w.str());
                CHECK(agrees);  // an explanation that does not hold is a failure
                explained_area += agrees && ea > kAgreement ? 1 : 0;
                explained_volume += agrees && ev > kAgreement ? 1 : 0;
            }
            area_rows.push_back({ea, w.str()});
            volume_rows.push_back({ev, w.str()});
        }
    }
    auto by_error = [](const Row& a, const Row& b) {
        return a.err > b.err || (!(a.err < b.err) && a.what < b.what);
    };
    std::stable_sort(area_rows.begin(), area_rows.end(), by_error);
    std::stable_sort(volume_rows.begin(), volume_rows.end(), by_error);
    std::ostringstream table;
    table << "solids " << solids << ", area within 1e-6: " << area_ok
          << ", volume within 1e-6: " << volume_ok << ", explained: " << explained_area
          << " (area), " << explained_volume << " (volume)"
          << "\nworst area:\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(8, area_rows.size()); ++i)
        table << "  " << area_rows[i].err << "  " << area_rows[i].what << "\n";
    table << "worst volume:\n";
    for (std::size_t i = 0; i < std::min<std::size_t>(8, volume_rows.size()); ++i)
        table << "  " << volume_rows[i].err << "  " << volume_rows[i].what << "\n";
    std::cout << table.str();
    REQUIRE(solids > 0);
    // The target is 0.99 within 1e-6 (docs/architecture.md#measure-accuracy); solids whose
    // reference is shown wrong (above) count when our values agree with the corrected
    // reference.
    const double n = static_cast<double>(solids);
    CHECK(static_cast<double>(area_ok + explained_area) >= kAgreedOrExplainedAreaFraction * n);
    CHECK(static_cast<double>(volume_ok + explained_volume) >=
          kAgreedOrExplainedVolumeFraction * n);
    CHECK(static_cast<double>(area_ok) >= kAgreedFraction * n);
    CHECK(static_cast<double>(volume_ok) >= kAgreedFraction * n);
}

TEST_CASE("corpus: the tessellation of every corpus solid is watertight") {
    const std::filesystem::path corpus = corpus_dir();
    if (!std::filesystem::exists(corpus / "reference-occt.jsonl")) {
        WARN("corpus not found at " << corpus.string() << ": skipping the watertightness check");
        return;
    }
    // The display default (what `brepscope tessellate` writes). Known gap: at 1 % of the
    // model size three files still fold a fan round a pole (edges used three times).
    const TessellationOptions opt;
    std::size_t solids = 0, files = 0;
    for (const RefFile& ref : read_reference(corpus / "reference-occt.jsonl")) {
        step::ImportOptions io;
        io.attach_pcurves = true;
        const step::ImportResult r = step::import_file(corpus / ref.file, io);
        std::vector<topology::SolidId> defs;
        for (const step::ImportedSolid& s : r.solids) {
            if (std::find(defs.begin(), defs.end(), s.solid) == defs.end()) {
                defs.push_back(s.solid);
            }
        }
        files += defs.empty() ? 0 : 1;
        for (const topology::SolidId def : defs) {
            const Mesh mesh =
                tessellate_faces(r.model, solid_faces(r.model, def), r.tolerance, opt);
            const MeshEdgeUse use = mesh_edge_use(mesh);
            INFO(ref.file << " solid #" << def.value() << ": " << mesh.triangles.size()
                          << " triangles, edges used once " << use.used_once << ", more "
                          << use.used_more << ", same direction " << use.same_direction
                          << ", failed faces " << mesh.failed_faces.size());
            CHECK(mesh.failed_faces.empty());
            CHECK(use.watertight());
            CHECK(!mesh.triangles.empty());
            ++solids;
        }
    }
    std::cout << "watertight check: " << solids << " solid definitions in " << files << " files\n";
    CHECK(files >= 30);
}

TEST_CASE("corpus: every file's exact box lies within Open CASCADE's") {
    // Open CASCADE's box bounds B-splines by their poles, so it may be looser than the exact
    // one; it is never tighter than the part. A box from surfaces evaluated past their
    // domain (a closed B-spline band's seam) reached metres beyond a part 0.9 m across.
    const std::filesystem::path corpus = corpus_dir();
    if (!std::filesystem::exists(corpus / "reference-occt.jsonl")) {
        WARN("corpus not found at " << corpus.string() << ": skipping the box check");
        return;
    }
    std::size_t checked = 0;
    for (const RefFile& ref : read_reference(corpus / "reference-occt.jsonl")) {
        if (!ref.ok || ref.bbox.size() != 6)
            continue;
        step::ImportOptions opt;
        opt.target_length_unit_m = 1e-3;  // OCCT reports millimetres
        const step::ImportResult r = step::import_file(corpus / ref.file, opt);
        const analysis::measures::FaceMeasures fm(r.model, r.tolerance);
        analysis::measures::Box3 box;
        for (const step::ImportedSolid& s : r.solids) {
            const analysis::measures::Box3 b = fm.solid_box(s.solid);
            for (int k = 0; k < 8; ++k) {
                box.extend(Point3(s.placement *
                                  b.corner(static_cast<analysis::measures::Box3::CornerType>(k))));
            }
        }
        if (box.isEmpty())
            continue;
        ++checked;
        const Vector3 lo(ref.bbox[0], ref.bbox[1], ref.bbox[2]);
        const Vector3 hi(ref.bbox[3], ref.bbox[4], ref.bbox[5]);
        const double slack = 1e-6 * (hi - lo).norm() + 1e-6;
        INFO(ref.file << ": ours [" << box.min().transpose() << "] .. [" << box.max().transpose()
                      << "], OCCT [" << lo.transpose() << "] .. [" << hi.transpose() << "]");
        CHECK((box.min() - lo).minCoeff() >= -slack);
        CHECK((hi - box.max()).minCoeff() >= -slack);
    }
    CHECK(checked >= 30);
}

TEST_CASE("corpus: ctc_02's swept bands are their knot cells and the slivers beside them") {
    // Four rational B-spline faces of nist_ctc_02 (ap203), each a whole turn of a periodic
    // patch between edges projected a little inside its v sides (up to 8e-4 of the range):
    // each is integrated as its knot grid's cells (45 spans round) plus, along each side, a
    // sliver per run of one edge's boundary samples (cut where the boundary crosses a knot
    // line or leaves the patch border), instead of its triangulation cut along 45 knot lines
    // (some 450 pieces) and a sliver per boundary chord. The references are the previous
    // method's, triangles and slivers at 20 points and up to 16,384 splits to 1e-13, where
    // the two methods agree to 1e-13; each area must be within the error bound it claims.
    const auto corpus = test_support::corpus_step_dir();
    if (!corpus) {
        WARN("corpus not found: skipping the swept-band check");
        return;
    }
    step::ImportOptions opt;
    opt.target_length_unit_m = 1e-3;
    const step::ImportResult r = step::import_file(*corpus / "nist_ctc_02_asme1_ap203.stp", opt);
    struct Band {
        std::int64_t id;
        double area;
        std::size_t chords;  // of its boundary polygon
    };
    const Band bands[] = {{1473, 10077.5345285586, 158},
                          {1474, 10487.9373835817, 250},
                          {1475, 10487.7310795345, 246},
                          {1476, 10077.5345285611, 158}};
    std::vector<topology::FaceId> faces;
    for (const Band& b : bands) {
        for (const topology::FaceId f : r.model.faces()) {
            if (r.model.source_id(topology::ref(f)) == b.id) {
                faces.push_back(f);
            }
        }
    }
    REQUIRE(faces.size() == 4);
    const MassTable t = face_mass_table(r.model, faces, r.tolerance);
    REQUIRE(t.faces.size() == 4);
    for (std::size_t k = 0; k < 4; ++k) {
        const FaceIntegrals& fi = t.faces[k];
        INFO("face #" << bands[k].id << ": " << std::setprecision(15) << fi.area << " vs "
                      << bands[k].area << ", bound " << fi.area_error << ", " << fi.triangles
                      << " cells, " << fi.slivers << " slivers");
        REQUIRE(fi.ok());
        CHECK(std::abs(fi.area - bands[k].area) <= fi.area_error);
        CHECK(fi.area_error <= 1e-10 * fi.area);
        CHECK(fi.triangles < 200);  // cells, some split by the refinement (triangles: 420-460)
        CHECK(fi.slivers > 45);     // at least one per knot span round
        CHECK(fi.slivers < bands[k].chords);  // fewer than one per chord
    }
}
