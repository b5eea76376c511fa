// The validator's working state, shared by its rules, which are defined by concern in the
// files beside this one: the structural rules mark what is broken, and every later rule
// reads those marks and the structural indices rather than walk the model again.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "brepscope/kernel/topology/validator.hpp"

namespace brepscope::topology::detail {

// Items grouped by a dense index, in one flat array (one allocation, not one per index):
// offsets are counted first, then the items appended in order.
template <class T>
class Buckets {
  public:
    // counts[i + 1] = number of items of index i (counts[0] = 0).
    void start_at(std::vector<std::uint32_t> counts) {
        for (std::size_t i = 1; i < counts.size(); ++i) {
            counts[i] += counts[i - 1];
        }
        items_.resize(counts.empty() ? 0 : counts.back());
        next_ = counts;
        start_ = std::move(counts);
    }
    void append(std::size_t i, const T& item) { items_[next_[i]++] = item; }
    std::span<const T> operator[](std::size_t i) const {
        return {items_.data() + start_[i], start_[i + 1] - start_[i]};
    }

  private:
    std::vector<std::uint32_t> start_, next_;
    std::vector<T> items_;
};

class Checker {
  public:
    Checker(const Model& m, const Tolerance& tol, const CheckOptions& opt)
        : m_(m), tol_(tol), opt_(opt) {}

    std::vector<Diagnostic> run(bool geometry);

  private:
    void emit(DiagnosticKind kind, EntityRef entity, std::vector<EntityRef> related,
              std::optional<double> deviation, std::string message,
              Severity severity = Severity::error);

    double vtol(VertexId v) const {
        return m_.contains(v) ? std::max(tol_.linear(), m_.vertex(v).tolerance) : tol_.linear();
    }
    double etol(const Edge& e) const { return std::max(vtol(e.start), vtol(e.end)); }

    bool he_ok(HalfEdgeId h) const { return m_.contains(h) && !bad_he_[h.index()]; }
    bool edge_ok(EdgeId e) const { return m_.contains(e) && !bad_edge_[e.index()]; }
    bool face_ok(FaceId f) const { return m_.contains(f) && !bad_face_[f.index()]; }
    bool loop_ok(LoopId l) const { return m_.contains(l) && !bad_loop_[l.index()]; }

    // The half-edges of a loop's cycle, in order; nullopt when it is not a cycle.
    std::optional<std::span<const HalfEdgeId>> cycle(LoopId l) const {
        if (cycle_of_[l.index()].second == 0) {
            return std::nullopt;
        }
        const auto [begin, length] = cycle_of_[l.index()];
        return std::span<const HalfEdgeId>(cycle_items_.data() + begin, length);
    }

    // structure.cpp
    void references();
    void build_uses();
    void radial_cycles();
    void loop_cycles();
    void vertex_gaps();
    void disk_cycles();
    void lists();

    // geometry.cpp
    std::vector<FaceId> faces_of_edge(EdgeId e) const;
    std::vector<double> samples(const Interval& r) const;
    void vertices_on_curves();
    void edges_on_surfaces();
    void pcurves();
    void degenerate_and_short_edges();

    // shells.cpp
    void orientation();
    void closed_shells();
    void shells_inverted();

    // uv_loops.cpp
    void uv_rules();

    // nurbs.cpp
    void nurbs();

    const Model& m_;
    Tolerance tol_;
    const CheckOptions& opt_;
    std::vector<Diagnostic> out_;
    // Bytes, not std::vector<bool>: these are read in every inner loop of the structural
    // rules, and a bit vector's proxy access did not inline there.
    std::vector<std::uint8_t> bad_he_, bad_edge_, bad_loop_, bad_face_;
    Buckets<HalfEdgeId> uses_, loop_members_;
    // Every loop's cycle, one flat array: (begin, length) per loop; length 0 when the loop
    // is not a cycle (a cycle has at least one half-edge).
    std::vector<HalfEdgeId> cycle_items_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> cycle_of_;
    std::vector<std::pair<EdgeId, FaceId>> off_surface_;
};

}  // namespace brepscope::topology::detail
