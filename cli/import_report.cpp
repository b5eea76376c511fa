#include "import_report.hpp"

#include <array>
#include <map>
#include <ostream>
#include <set>
#include <vector>

#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"

namespace brepscope::cli {

int import_exit_code(const step::ImportResult& r) {
    if (!r.has_brep())
        return kExitUnreadable;
    return r.error_count() > 0 ? kExitReadWithErrors : 0;
}

int worse_exit_code(int a, int b) {
    constexpr std::array<int, 5> kWorstFirst = {kExitUsage, kExitUnreadable, kExitReadWithErrors,
                                                kExitIncomplete, 0};
    for (const int c : kWorstFirst) {
        if (a == c || b == c)
            return c;
    }
    return a != 0 ? a : b;
}

void add_import_diagnostics(Json& o, const step::ImportResult& r) {
    Json& diagnostics = o["diagnostics"] = Json::array();
    for (const step::ImportDiagnostic& d : r.diagnostics) {
        Json j;
        j["kind"] = d.kind_name();
        j["severity"] = step::to_string(d.severity);
        j["line"] = d.line;
        j["column"] = d.column != 0 ? Json(d.column) : Json(nullptr);
        j["step_id"] = d.step_id ? Json(*d.step_id) : Json(nullptr);
        j["message"] = d.message;
        j["root_cause"] = d.root_cause ? Json(*d.root_cause) : Json(nullptr);
        diagnostics.push_back(std::move(j));
    }
    o["suppressed_diagnostics"] = r.suppressed_diagnostics;
    o["errors"] = r.error_count();
}

void import_diagnostics_text(const step::ImportResult& r, std::ostream& out) {
    // A follow-on whose root cause is listed is told under it, by #id only: one bad point
    // can make a dozen curves, edges and faces fail.
    std::map<step::EntityId, std::vector<step::EntityId>> followers;
    std::set<step::EntityId> roots;
    for (const step::ImportDiagnostic& d : r.diagnostics)
        if (d.step_id && !d.root_cause)
            roots.insert(*d.step_id);
    const auto folded = [&](const step::ImportDiagnostic& d) {
        return d.root_cause && d.step_id && d.root_cause != d.step_id && roots.count(*d.root_cause);
    };
    for (const step::ImportDiagnostic& d : r.diagnostics)
        if (folded(d))
            followers[*d.root_cause].push_back(*d.step_id);
    constexpr std::size_t kFollowersShown = 12;
    for (const step::ImportDiagnostic& d : r.diagnostics) {
        if (folded(d))
            continue;
        out << "  " << step::to_string(d) << "\n";
        const auto f = d.step_id && !d.root_cause ? followers.find(*d.step_id) : followers.end();
        if (f == followers.end())
            continue;
        out << "    and " << f->second.size() << " follow-on error"
            << (f->second.size() == 1 ? "" : "s") << " (failed because of it):";
        for (std::size_t i = 0; i < f->second.size() && i < kFollowersShown; ++i)
            out << " #" << f->second[i];
        if (f->second.size() > kFollowersShown)
            out << " ...";
        out << "\n";
        followers.erase(f);
    }
    if (r.suppressed_diagnostics)
        out << "  (" << r.suppressed_diagnostics << " more diagnostics)\n";
}

std::string enclosure_problem(const topology::Model& m, topology::SolidId solid) {
    const auto id = [&](topology::EntityRef e) {
        const auto sid = m.source_id(e);
        return sid ? " #" + std::to_string(*sid) : std::string();
    };
    const std::vector<topology::ShellId> shells = topology::solid_shells(m, solid);
    if (shells.empty())
        return "the solid has no shell";
    for (const topology::ShellId sh : shells) {
        if (topology::shell_faces(m, sh).empty())
            return "shell" + id(topology::ref(sh)) + " has no faces: it bounds nothing";
        const auto defect = topology::enclosure_defect(m, sh);
        if (!defect)
            continue;
        return "shell" + id(topology::ref(sh)) + " does not enclose a region: edge" +
               id(topology::ref(defect->edge)) + " is traversed " +
               std::to_string(defect->forward) + " time(s) forwards and " +
               std::to_string(defect->backward) + " backwards (a face missing or repeated)";
    }
    return {};
}

bool has_faces(const topology::Model& m, topology::SolidId solid) {
    for (const topology::ShellId sh : topology::solid_shells(m, solid))
        if (!topology::shell_faces(m, sh).empty())
            return true;
    return false;
}

}  // namespace brepscope::cli
