// The rules of shells: faces that agree on each edge's direction, closed shells with two
// uses of every edge, outer and void shells enclosing volume of the right sign.

#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "checker.hpp"

namespace brepscope::topology::detail {

void Checker::orientation() {
    for (const EdgeId e : m_.edges()) {
        if (bad_edge_[e.index()]) {
            continue;
        }
        const auto& hs = uses_[e.index()];
        if (hs.size() != 2) {
            continue;
        }
        if (m_.half_edge(hs[0]).forward == m_.half_edge(hs[1]).forward) {
            emit(DiagnosticKind::orientation_inconsistent, ref(e), {ref(hs[0]), ref(hs[1])}, {},
                 "both faces traverse this edge in the same direction");
        }
    }
}

void Checker::closed_shells() {
    for (const EdgeId e : m_.edges()) {
        if (bad_edge_[e.index()] || m_.edge(e).degenerate) {
            continue;
        }
        std::map<ShellId, int> per_shell;
        for (const HalfEdgeId h : uses_[e.index()]) {
            const LoopId l = m_.half_edge(h).loop;
            if (!m_.contains(l) || !m_.contains(m_.loop(l).face)) {
                continue;
            }
            ++per_shell[m_.face(m_.loop(l).face).shell];
        }
        for (const auto& [s, n] : per_shell) {
            if (m_.contains(s) && m_.shell(s).closed && n != 2) {
                std::ostringstream msg;
                msg << "edge of a closed shell used by " << n << " half-edge" << (n == 1 ? "" : "s")
                    << " (needs 2)";
                emit(DiagnosticKind::shell_not_closed, ref(e), {ref(s)}, {}, msg.str());
            }
        }
    }
}

void Checker::shells_inverted() {
    if (!opt_.shell_volume) {
        return;
    }
    for (const ShellId s : m_.shells()) {
        if (!m_.shell(s).closed) {
            continue;
        }
        const std::optional<double> vol = opt_.shell_volume(m_, s);
        if (!vol) {
            continue;
        }
        const bool want_positive = !m_.shell(s).is_void;
        if ((want_positive && *vol < 0.0) || (!want_positive && *vol > 0.0)) {
            emit(DiagnosticKind::inverted_shell, ref(s), {}, std::abs(*vol),
                 want_positive ? "outer shell encloses negative volume (faces point in)"
                               : "void shell encloses positive volume (faces point out)");
        }
    }
}

}  // namespace brepscope::topology::detail
