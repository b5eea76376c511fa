#include "brepscope/kernel/topology/diagnostic.hpp"

#include <algorithm>
#include <sstream>
#include <utility>

namespace brepscope::topology {

std::string_view to_string(DiagnosticKind kind) {
    switch (kind) {
        case DiagnosticKind::invalid_reference:
            return "invalid_reference";
        case DiagnosticKind::partner_asymmetric:
            return "partner_asymmetric";
        case DiagnosticKind::loop_not_closed:
            return "loop_not_closed";
        case DiagnosticKind::loop_vertex_gap:
            return "loop_vertex_gap";
        case DiagnosticKind::disk_cycle_broken:
            return "disk_cycle_broken";
        case DiagnosticKind::list_inconsistent:
            return "list_inconsistent";
        case DiagnosticKind::vertex_off_curve:
            return "vertex_off_curve";
        case DiagnosticKind::edge_off_surface:
            return "edge_off_surface";
        case DiagnosticKind::pcurve_off_curve:
            return "pcurve_off_curve";
        case DiagnosticKind::degenerate_edge_not_at_pole:
            return "degenerate_edge_not_at_pole";
        case DiagnosticKind::zero_length_edge:
            return "zero_length_edge";
        case DiagnosticKind::orientation_inconsistent:
            return "orientation_inconsistent";
        case DiagnosticKind::shell_not_closed:
            return "shell_not_closed";
        case DiagnosticKind::loop_self_intersection:
            return "loop_self_intersection";
        case DiagnosticKind::loop_orientation:
            return "loop_orientation";
        case DiagnosticKind::zero_area_face:
            return "zero_area_face";
        case DiagnosticKind::inverted_shell:
            return "inverted_shell";
        case DiagnosticKind::invalid_nurbs:
            return "invalid_nurbs";
        case DiagnosticKind::degenerate_nurbs:
            return "degenerate_nurbs";
    }
    return "unknown";
}

std::string_view to_string(Severity severity) {
    return severity == Severity::error ? "error" : "warning";
}

std::size_t count_flagged_entities(const std::vector<Diagnostic>& diagnostics) {
    std::vector<std::pair<DiagnosticKind, EntityRef>> keys;
    keys.reserve(diagnostics.size());
    for (const Diagnostic& d : diagnostics) {
        keys.emplace_back(d.kind, d.entity);
    }
    std::sort(keys.begin(), keys.end());
    return static_cast<std::size_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

std::string format(const Diagnostic& d) {
    std::ostringstream os;
    os << to_string(d.severity) << ' ' << to_string(d.kind) << ' ' << to_string(d.entity.kind)
       << ' ' << d.entity.index;
    if (d.step_id) {
        os << " (#" << *d.step_id << ')';
    }
    if (!d.message.empty()) {
        os << ": " << d.message;
    }
    if (d.deviation) {
        os << " [deviation " << *d.deviation << ']';
    }
    return os.str();
}

}  // namespace brepscope::topology
