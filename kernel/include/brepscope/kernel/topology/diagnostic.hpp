#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brepscope/kernel/topology/ids.hpp"

namespace brepscope::topology {

/// One kind per validator rule. Each diagnostic names one entity (`entity`): the thing that
/// is wrong, so that counting distinct flagged entities counts problems.
enum class DiagnosticKind : std::uint8_t {
    // structure
    invalid_reference,   ///< a link to a missing or removed entity (entity: the linker)
    partner_asymmetric,  ///< radial cycle broken (entity: the half-edge)
    loop_not_closed,     ///< next/prev chain does not cycle (entity: the loop)
    loop_vertex_gap,     ///< a half-edge ends where the next does not start (loop)
    disk_cycle_broken,   ///< vertex-edge adjacency inconsistent (entity: the vertex)
    list_inconsistent,   ///< a face's loop list or a shell's face list (face / shell)
    // geometry
    vertex_off_curve,             ///< vertex not at its edges' curve ends (entity: the vertex)
    edge_off_surface,             ///< edge curve not on an adjacent face's surface (the edge)
    pcurve_off_curve,             ///< p-curve disagrees with the 3D curve (the half-edge)
    degenerate_edge_not_at_pole,  ///< degenerate edge away from a surface singularity (edge)
    zero_length_edge,             ///< a non-degenerate edge of length ~0 (the edge)
    orientation_inconsistent,     ///< both half-edges of a manifold edge run the same way (edge)
    shell_not_closed,             ///< closed shell with an edge not used exactly twice (edge)
    loop_self_intersection,       ///< loop crosses itself in the (u, v) domain (the loop)
    loop_orientation,             ///< outer loop clockwise / inner counter-clockwise (the loop)
    zero_area_face,               ///< face area ~0 (the face)
    inverted_shell,               ///< enclosed volume of the wrong sign (the shell)
    invalid_nurbs,                ///< knots, pole or weight counts, weights (curve / surface)
    degenerate_nurbs,             ///< zero derivative inside a B-spline (curve / surface)
};

/// "partner_asymmetric", "edge_off_surface", ...
std::string_view to_string(DiagnosticKind kind);

enum class Severity : std::uint8_t { warning, error };
std::string_view to_string(Severity severity);

/// A structured finding: what, how bad, which entity (and related ones), how far off, and
/// the source STEP #id of the entity once an importer filled it in.
struct Diagnostic {
    DiagnosticKind kind{};
    Severity severity = Severity::error;
    EntityRef entity;
    std::vector<EntityRef> related;
    /// Measured deviation in model units (distance, length, area or volume as the kind says);
    /// nullopt when the rule measures nothing.
    std::optional<double> deviation;
    std::optional<std::int64_t> step_id;
    std::string message;
};

/// Distinct (kind, entity) pairs: the complexity paper's count of bad CAD definitions.
std::size_t count_flagged_entities(const std::vector<Diagnostic>& diagnostics);

/// One line per diagnostic: "error edge_off_surface edge 7 (#1234): ... deviation 0.01".
std::string format(const Diagnostic& d);

}  // namespace brepscope::topology
