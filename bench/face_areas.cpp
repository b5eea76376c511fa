// Every face's area and volume contribution as brepscope's measures compute them, with the
// face's STEP #id, so that a solid whose area or volume disagrees with another reader's can be
// taken apart face by face (compare_occt --reference --faces prints OCCT's side):
//
//   brepscope_face_areas FILE...
//
// One JSON line per file, lengths in mm (as `brepscope info --mm`): per placed solid, its
// faces in shell order with "step_id", "type", "area", "volume" (the face's flux / 3: the
// solid's volume is their sum), the quadrature's error bound and, for a face that could not
// be measured, "problem".
#include <cstdio>
#include <string>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/step/import.hpp"

using namespace brepscope;

namespace {

std::string number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    return buf;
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
        std::string o = "{\"file\": \"" + std::string(argv[a]) + "\", \"solids\": [";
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
