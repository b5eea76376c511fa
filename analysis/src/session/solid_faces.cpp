#include "solid_faces.hpp"

#include <algorithm>
#include <utility>

#include "brepscope/kernel/topology/queries.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

// Each id once, in id order (a face's edges are shared with its neighbours).
template <class Id>
std::vector<Id> sorted_unique(std::vector<Id> ids) {
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

}  // namespace

std::vector<FaceId> solid_faces(const Model& m, SolidId solid) {
    std::vector<FaceId> out;
    for (const ShellId s : solid_shells(m, solid)) {
        const std::vector<FaceId> fs = shell_faces(m, s);
        out.insert(out.end(), fs.begin(), fs.end());
    }
    return sorted_unique(std::move(out));
}

std::vector<EdgeId> all_solid_edges(const Model& m, SolidId solid) {
    std::vector<EdgeId> out;
    for (const FaceId f : solid_faces(m, solid)) {
        const std::vector<EdgeId> es = face_edges(m, f);
        out.insert(out.end(), es.begin(), es.end());
    }
    return sorted_unique(std::move(out));
}

std::vector<EdgeId> solid_model_edges(const Model& m, SolidId solid) {
    std::vector<EdgeId> out = all_solid_edges(m, solid);
    std::erase_if(out, [&](EdgeId e) { return is_seam(m, e) || is_degenerate(m, e); });
    return out;
}

}  // namespace brepscope::analysis
