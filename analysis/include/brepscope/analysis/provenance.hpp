#pragma once

#include <cstdint>
#include <vector>

#include "brepscope/kernel/topology/maximal_view.hpp"
#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::analysis {

/// Where the entities of an analysed topology view came from: for the file view the model
/// itself, for the maximal view the original faces, edges and vertices merged into each
/// maximal entity. Answers "which STEP #ids does this entity stand for".
class Provenance {
  public:
    /// The view is the file model itself.
    explicit Provenance(const topology::Model& file);
    /// The view is `view` (built from `file`); both must outlive this object.
    Provenance(const topology::Model& file, const topology::MaximalView& view);

    /// Original (file-model) entities an entity of the view stands for, ascending. Loops and
    /// half-edges of a maximal view have no recorded origin: empty.
    std::vector<topology::EntityRef> origins(topology::EntityRef view_entity) const;
    /// Distinct source STEP #ids of those origins, ascending.
    std::vector<std::int64_t> step_ids(topology::EntityRef view_entity) const;
    /// The same for several entities, merged.
    std::vector<std::int64_t> step_ids(const std::vector<topology::EntityRef>& entities) const;

    const topology::Model& file_model() const { return *file_; }

  private:
    const topology::Model* file_;
    const topology::MaximalView* view_ = nullptr;
    std::vector<std::vector<topology::VertexId>> vertex_origins_;  ///< by view vertex
};

}  // namespace brepscope::analysis
