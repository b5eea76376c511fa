// Whether the measures' error bounds hold: every face integrated as `info` does and again far
// more finely (more Gauss points, many more local splits, a tighter target), the difference
// set against the error bound the default claims:
//
//   brepscope_quadrature_check FILE...
//
// Per file one line: faces compared, faces whose default area or flux differs from the fine
// one by more than the two bounds together and by more than round-off (1e-12 of the face's
// area, and of its area times the model size for the flux: two sums of different pieces
// differ by that much whatever the rules), and how much the default's bounds overstate the
// actual differences (their sums' ratio). Each broken bound
// follows on its own line with the face's STEP #id. Exit status 1 when any bound is broken.
#include <cmath>
#include <cstdio>

#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/step/import.hpp"

using namespace brepscope;
namespace measures = analysis::measures;

namespace {
constexpr double kRoundOff = 1e-12;
}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: brepscope_quadrature_check FILE...\n");
        return 2;
    }
    measures::MassOptions fine;
    fine.gauss_points = 14;
    fine.max_quadrature_splits = 4096;
    fine.relative_accuracy = 1e-11;
    bool broken_any = false;
    for (int a = 1; a < argc; ++a) {
        step::ImportOptions opt;
        opt.target_length_unit_m = 1e-3;
        const step::ImportResult r = step::import_file(argv[a], opt);
        const double size = measures::model_size(r.model);
        std::size_t faces = 0, broken = 0;
        double claimed_area = 0.0, actual_area = 0.0, claimed_flux = 0.0, actual_flux = 0.0;
        std::string lines;
        for (const step::ImportedSolid& s : r.solids) {
            const measures::MassTable t = measures::solid_mass_table(r.model, s.solid, r.tolerance);
            const measures::MassTable f =
                measures::solid_mass_table(r.model, s.solid, r.tolerance, fine);
            for (std::size_t k = 0; k < t.faces.size() && k < f.faces.size(); ++k) {
                const measures::FaceIntegrals& d = t.faces[k];
                const measures::FaceIntegrals& e = f.faces[k];
                if (!d.ok() || !e.ok()) {
                    continue;
                }
                ++faces;
                const double da = std::abs(d.area - e.area), df = std::abs(d.flux - e.flux);
                claimed_area += d.area_error;
                actual_area += da;
                claimed_flux += d.flux_error;
                actual_flux += df;
                const double round_off = kRoundOff * std::abs(e.area);
                if ((da > d.area_error + e.area_error && da > round_off) ||
                    (df > d.flux_error + e.flux_error && df > round_off * size)) {
                    ++broken;
                    const auto id = r.model.source_id(topology::ref(d.face));
                    char buf[320];
                    std::snprintf(buf, sizeof buf,
                                  "  #%lld %s: area %.15g, fine %.15g (bound %.3g, fine's %.3g); "
                                  "flux off %.3g (bound %.3g, fine's %.3g)\n",
                                  id ? static_cast<long long>(*id) : -1LL,
                                  std::string(kind_name(r.model.face_surface(d.face))).c_str(),
                                  d.area, e.area, d.area_error, e.area_error, df, d.flux_error,
                                  e.flux_error);
                    lines += buf;
                }
            }
        }
        broken_any = broken_any || broken > 0;
        std::printf(
            "%s: %zu faces, %zu bounds broken, bounds / differences: area %.3g, flux %.3g\n%s",
            argv[a], faces, broken, actual_area > 0.0 ? claimed_area / actual_area : 0.0,
            actual_flux > 0.0 ? claimed_flux / actual_flux : 0.0, lines.c_str());
    }
    return broken_any ? 1 : 0;
}
