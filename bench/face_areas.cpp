// Every face's area and volume contribution as brepscope's measures compute them, with the
// face's STEP #id, so that a solid whose area or volume disagrees with another reader's can be
// taken apart face by face (compare_occt --reference --faces prints OCCT's side):
//
//   brepscope_face_areas FILE...
//
// One JSON line per file, lengths in mm (as `brepscope info --mm`): per placed solid, its
// faces in shell order with "step_id", "type", "area", "volume" (the face's flux / 3: the
// solid's volume is their sum), the quadrature's error bound, for a face that could not be
// measured "problem", its "perimeter", and for a face whose boundary the file writes
// inconsistently (the validator's vertex_off_curve, edge_off_surface or pcurve_off_curve on
// its vertices, edges or half-edges) "gap", the largest such deviation. The file's
// "linear_tolerance" heads the line: a face's area is only defined to about
// max(gap, linear tolerance) x perimeter, whichever entity a reader trusts.
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/arc_length.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/kernel/topology/validator.hpp"
#include "brepscope/step/import.hpp"

using namespace brepscope;

namespace {

std::string number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    return buf;
}

/// Largest deviation of the rules that say the file's boundary entities disagree, by entity.
std::map<topology::EntityRef, double> boundary_gaps(const topology::Model& m,
                                                    const Tolerance& tol) {
    std::map<topology::EntityRef, double> gaps;
    for (const topology::Diagnostic& d : topology::check(m, tol)) {
        using K = topology::DiagnosticKind;
        if ((d.kind == K::vertex_off_curve || d.kind == K::edge_off_surface ||
             d.kind == K::pcurve_off_curve) &&
            d.deviation) {
            double& g = gaps[d.entity];
            g = std::max(g, *d.deviation);
        }
    }
    return gaps;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: brepscope_face_areas FILE...\n");
        return 2;
    }
    for (int a = 1; a < argc; ++a) {
        step::ImportOptions opt;
        opt.target_length_unit_m = 1e-3;
        const step::ImportResult r = step::import_file(argv[a], opt);
        const auto gaps = boundary_gaps(r.model, r.tolerance);
        const auto gap_of = [&](topology::EntityRef e) {
            const auto it = gaps.find(e);
            return it == gaps.end() ? 0.0 : it->second;
        };
        std::string o = "{\"file\": \"" + std::string(argv[a]) +
                        "\", \"linear_tolerance\": " + number(r.tolerance.linear()) +
                        ", \"solids\": [";
        for (std::size_t i = 0; i < r.solids.size(); ++i) {
            const analysis::measures::MassTable t =
                analysis::measures::solid_mass_table(r.model, r.solids[i].solid, r.tolerance);
            o += std::string(i ? ", " : "") + "{\"index\": " + std::to_string(i) +
                 ", \"step_id\": " + std::to_string(r.solids[i].step_id) +
                 ", \"area\": " + number(t.total.area) + ", \"volume\": " + number(t.total.volume) +
                 ", \"faces\": [";
            for (std::size_t k = 0; k < t.faces.size(); ++k) {
                const analysis::measures::FaceIntegrals& f = t.faces[k];
                const auto id = r.model.source_id(topology::ref(f.face));
                o += std::string(k ? ", " : "") +
                     "{\"step_id\": " + (id ? std::to_string(*id) : std::string("null")) +
                     ", \"type\": \"" + std::string(kind_name(r.model.face_surface(f.face))) +
                     "\", \"area\": " + number(f.area) + ", \"volume\": " + number(f.flux / 3.0) +
                     ", \"area_error\": " + number(f.area_error);
                double gap = 0.0, perimeter = 0.0;
                for (const topology::LoopId l : topology::face_loops(r.model, f.face))
                    for (const topology::HalfEdgeId h : topology::loop_half_edges(r.model, l)) {
                        const topology::HalfEdge& he = r.model.half_edge(h);
                        const topology::Edge& e = r.model.edge(he.edge);
                        gap = std::max(
                            {gap, gap_of(topology::ref(h)), gap_of(topology::ref(he.edge)),
                             gap_of(topology::ref(e.start)), gap_of(topology::ref(e.end))});
                        if (!e.degenerate)
                            perimeter += length(r.model.curve(e.curve), e.range);
                    }
                o += ", \"perimeter\": " + number(perimeter);
                if (gap > 0.0)
                    o += ", \"gap\": " + number(gap);
                if (!f.ok()) {
                    std::string problem = f.problem;
                    for (char& c : problem)
                        c = c == '"' || c == '\\' || c < ' ' ? '\'' : c;
                    o += ", \"problem\": \"" + problem + "\"";
                }
                o += "}";
            }
            o += "]}";
        }
        std::printf("%s]}\n", o.c_str());
    }
    return 0;
}
