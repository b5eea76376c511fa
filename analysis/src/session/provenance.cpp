#include "brepscope/analysis/provenance.hpp"

#include <algorithm>

namespace brepscope::analysis {

using topology::EntityKind;
using topology::EntityRef;

Provenance::Provenance(const topology::Model& file) : file_(&file) {}

Provenance::Provenance(const topology::Model& file, const topology::MaximalView& view)
    : file_(&file), view_(&view) {
    vertex_origins_.resize(view.model.vertex_capacity());
    for (std::size_t i = 0; i < view.vertex_map.size(); ++i) {
        const topology::VertexId v = view.vertex_map[i];
        if (v.valid() && v.index() < vertex_origins_.size()) {
            vertex_origins_[v.index()].push_back(topology::VertexId::from_index(i));
        }
    }
}

std::vector<EntityRef> Provenance::origins(EntityRef e) const {
    if (view_ == nullptr) {
        return {e};
    }
    std::vector<EntityRef> out;
    switch (e.kind) {
        case EntityKind::face:
            if (e.index < view_->face_origins.size()) {
                for (const auto f : view_->face_origins[e.index])
                    out.push_back({EntityKind::face, f.value()});
            }
            break;
        case EntityKind::edge:
            if (e.index < view_->edge_origins.size()) {
                for (const auto x : view_->edge_origins[e.index])
                    out.push_back({EntityKind::edge, x.value()});
            }
            break;
        case EntityKind::vertex:
            if (e.index < vertex_origins_.size()) {
                for (const auto v : vertex_origins_[e.index])
                    out.push_back({EntityKind::vertex, v.value()});
            }
            break;
        default:
            // Solids and shells keep their order through compaction; loops and half-edges of
            // merged faces have no single origin.
            if (e.kind == EntityKind::solid || e.kind == EntityKind::shell)
                out.push_back(e);
            break;
    }
    return out;
}

std::vector<std::int64_t> Provenance::step_ids(EntityRef e) const {
    return step_ids(std::vector<EntityRef>{e});
}

std::vector<std::int64_t> Provenance::step_ids(const std::vector<EntityRef>& entities) const {
    std::vector<std::int64_t> out;
    for (const EntityRef& e : entities) {
        for (const EntityRef& o : origins(e)) {
            if (const auto id = file_->source_id(o))
                out.push_back(*id);
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace brepscope::analysis
