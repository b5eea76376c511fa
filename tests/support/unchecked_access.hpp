#pragma once
// A model's records, mutable, with no invariant kept: for tests that corrupt a model on
// purpose (a broken cycle, a dangling id, a flag against the geometry) to see the validator
// or an analysis meet it. It lives with the tests, out of the libraries' include paths, so
// that library code changes a model only through Model's own operations.

#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::topology::testing {

struct UncheckedAccess {
    static Vertex& record(Model& m, VertexId id) { return Model::at(m.vertices_, id, "vertex"); }
    static Edge& record(Model& m, EdgeId id) { return Model::at(m.edges_, id, "edge"); }
    static HalfEdge& record(Model& m, HalfEdgeId id) {
        return Model::at(m.half_edges_, id, "half-edge");
    }
    static Loop& record(Model& m, LoopId id) { return Model::at(m.loops_, id, "loop"); }
    static Face& record(Model& m, FaceId id) { return Model::at(m.faces_, id, "face"); }
    static Shell& record(Model& m, ShellId id) { return Model::at(m.shells_, id, "shell"); }
    static PCurve& record(Model& m, PCurveId id) { return const_cast<PCurve&>(m.pcurve(id)); }
};

/// The record `id` names (removed entities included), to be changed by hand.
template <class IdT>
auto& unchecked(Model& m, IdT id) {
    return UncheckedAccess::record(m, id);
}

}  // namespace brepscope::topology::testing
