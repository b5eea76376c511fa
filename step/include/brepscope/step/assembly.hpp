#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "brepscope/kernel/types.hpp"
#include "brepscope/step/diagnostic.hpp"

namespace brepscope::step {

/// One placed use of a node inside another (a MAPPED_ITEM, or a representation
/// relationship with a transformation).
struct AssemblyUse {
    std::uint32_t node = 0;                       ///< the placed node (Assembly::nodes)
    Transform placement = Transform::Identity();  ///< its coordinates → the user's
    EntityId via = 0;                             ///< the MAPPED_ITEM or relationship
};

/// A shape representation, with the ones that describe the same shape: a part, a
/// sub-assembly or both. A sub-assembly used many times is one node, held once.
struct AssemblyNode {
    EntityId step_id = 0;  ///< its first representation in the file
    std::string name;      ///< the product's name; empty when no product names it
    /// Its own B-Reps (MANIFOLD_SOLID_BREP, BREP_WITH_VOIDS, FACETED_BREP,
    /// SHELL_BASED_SURFACE_MODEL, shells), in file order.
    std::vector<EntityId> breps;
    std::vector<AssemblyUse> uses;  ///< in file order
    /// B-Reps one placement of this node places, its uses' counted (saturating at 2^64-1).
    std::uint64_t placements = 0;
    /// Times the whole assembly places this node (saturating): 1 for a root.
    std::uint64_t instances = 0;
};

/// The product structure as the file writes it, before any expansion: memory and time in
/// the file's size, however many placements its nesting multiplies up to. Uses that close a
/// cycle are not in it (the import names them). A branch nested deeper than the import
/// follows is counted here but placed nowhere (the import reports it as an error).
struct Assembly {
    std::vector<AssemblyNode> nodes;   ///< every node reachable from a root, in file order
    std::vector<std::uint32_t> roots;  ///< the top-level products, in file order
    /// B-Reps the whole assembly places, every use of a shared node counted (saturating).
    std::uint64_t placements = 0;

    /// Times the whole assembly places the B-Rep `brep` (saturating; 0 when no node has it).
    std::uint64_t placements_of(EntityId brep) const;
    /// Whether some node is placed more than once (the structure shares it).
    bool shares_nodes() const;
    bool empty() const { return nodes.empty(); }
};

}  // namespace brepscope::step
