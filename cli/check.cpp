#include "check.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/step/import.hpp"
#include "import_report.hpp"
#include "info.hpp"

namespace brepscope::cli {

namespace {

constexpr std::string_view kUsage = "usage: brepscope check FILE... [--json]\n";

// One finding about one entity, wherever it was made.
struct Finding {
    std::string source;  // import, validator, measures
    std::string kind;
    bool error = true;
    std::uint64_t line = 0, column = 0;
    std::optional<std::int64_t> step_id;
    std::string entity;  // the model entity ("edge 7"), for validator and measures findings
    std::vector<std::int64_t> related;
    std::optional<double> deviation;
    std::string message;
    std::string hint;
    std::optional<step::EntityId> root_cause;  ///< an import follow-on's first failure
    bool incomplete = false;  ///< a measure is missing because of it (exit kExitIncomplete)
};

std::string import_hint(const step::ImportDiagnostic& d) {
    using K = step::ImportDiagnosticKind;
    if (d.kind == K::read_error) {
        switch (d.reader_kind) {
            case step::DiagnosticKind::unexpected_end:
            case step::DiagnosticKind::unterminated_string:
            case step::DiagnosticKind::unterminated_comment:
                return "the file is truncated: copy or export it again";
            case step::DiagnosticKind::duplicate_id:
                return "two entities share this #id and references use the first: renumber "
                       "the second";
            case step::DiagnosticKind::dangling_reference:
                return "the file refers to an entity it does not contain (truncated or edited "
                       "by hand): export it again";
            case step::DiagnosticKind::reference_cycle:
                return "an entity reaches itself through its parameters: the file was "
                       "edited or written wrongly";
            case step::DiagnosticKind::syntax_error:
                return "the text at this column is not ISO 10303-21: look for a hand edit or "
                       "an interrupted write";
            default:
                return {};
        }
    }
    switch (d.kind) {
        case K::dangling_reference:
            return "the entity names one the file does not contain: export the file again";
        case K::wrong_parameter:
            return "a parameter of the wrong type or count for this entity type: the writer "
                   "does not follow the schema (ISO 10303-42 gives the parameters)";
        case K::wrong_entity_type:
            return "a reference to an entity of a type that cannot stand there";
        case K::invalid_geometry:
            return "a value the geometry cannot take (a radius not positive, a zero direction, "
                   "a coordinate beyond what doubles resolve): fix it at the source";
        case K::invalid_nurbs:
            return "knots, multiplicities, poles and weights must agree: pole count + degree "
                   "+ 1 knots, non-decreasing, positive weights";
        case K::unsupported_entity:
            return "brepscope does not import this type: the shape it holds is missing from "
                   "the answers";
        case K::units:
            return "declare lengths as SI_UNIT(.MILLI.,.METRE.) (or another SI prefix), or as a "
                   "CONVERSION_BASED_UNIT with a positive factor";
        case K::structure:
            return {};
        case K::no_brep:
            return "export the part as a B-Rep solid (AP203 / AP214 / AP242 advanced or "
                   "faceted B-Rep)";
        default:
            return {};
    }
}

std::string validator_hint(topology::DiagnosticKind k) {
    using K = topology::DiagnosticKind;
    switch (k) {
        case K::vertex_off_curve:
            return "heal (sew) with a tolerance at least the deviation, or export with a "
                   "tighter tolerance";
        case K::edge_off_surface:
            return "the edge leaves a surface it lies on by more than its tolerance: export "
                   "with a tighter tolerance, or project the edge onto the surface";
        case K::pcurve_off_curve:
            return "the face's p-curve and the edge's 3D curve disagree: export with "
                   "p-curves recomputed, or without them";
        case K::loop_not_closed:
        case K::loop_vertex_gap:
            return "the loop's edges do not join end to start: an edge is missing or listed "
                   "out of order";
        case K::shell_not_closed:
            return "a closed shell uses each edge twice: a face is missing or repeated";
        case K::orientation_inconsistent:
            return "two faces run their shared edge the same way: one face is turned over";
        case K::inverted_shell:
            return "the shell's faces point into the region they bound: reverse the shell";
        case K::zero_area_face:
        case K::zero_length_edge:
            return "a degenerate face or edge: remove it and merge its vertices";
        case K::loop_self_intersection:
            return "the loop crosses itself on its surface";
        case K::loop_orientation:
            return "outer loops run counter-clockwise about the face normal, inner loops "
                   "clockwise: flip the bound's orientation";
        case K::degenerate_edge_not_at_pole:
            return "a degenerate edge must sit at a pole of its surface";
        case K::invalid_nurbs:
        case K::degenerate_nurbs:
            return "the B-spline's data are inconsistent or it stops moving inside its "
                   "range: refit it at the source";
        default:
            return "the model's links are inconsistent: a bug in the writer or the reader";
    }
}

std::string entity_text(topology::EntityRef e) {
    return std::string(topology::to_string(e.kind)) + " " + std::to_string(e.index);
}

std::vector<Finding> findings(const step::ImportResult& r) {
    std::vector<Finding> out;
    for (const step::ImportDiagnostic& d : r.diagnostics) {
        Finding f;
        f.source = "import";
        f.kind = std::string(d.kind_name());
        f.error = d.severity == step::Severity::error;
        f.line = d.line;
        f.column = d.column;
        if (d.step_id)
            f.step_id = static_cast<std::int64_t>(*d.step_id);
        f.message = d.message;
        f.root_cause = d.root_cause;
        if (d.root_cause && d.root_cause != d.step_id)
            f.message += " (follow-on of #" + std::to_string(*d.root_cause) + ")";
        else
            f.hint = import_hint(d);  // a follow-on goes away with its cause
        out.push_back(std::move(f));
    }
    if (!r.has_brep())
        return out;
    const analysis::PartAnalysis part(r.model, r.tolerance);
    const auto id_line = [&](std::optional<std::int64_t> id) -> std::uint64_t {
        return id && *id >= 0 ? r.line_of(static_cast<step::EntityId>(*id)) : 0;
    };
    for (const topology::Diagnostic& d : part.diagnostics()) {
        Finding f;
        f.source = "validator";
        f.kind = std::string(topology::to_string(d.kind));
        f.error = d.severity == topology::Severity::error;
        f.step_id = d.step_id ? d.step_id : r.model.source_id(d.entity);
        f.line = id_line(f.step_id);
        f.entity = entity_text(d.entity);
        for (const topology::EntityRef rel : d.related)
            if (const auto sid = r.model.source_id(rel))
                f.related.push_back(*sid);
        f.deviation = d.deviation;
        f.message = d.message;
        f.hint = validator_hint(d.kind);
        out.push_back(std::move(f));
    }
    // Faces whose area could not be computed, once per definition.
    const ImportMeasures m = measure_import(r, part.measures());
    std::set<std::size_t> reported;
    // A measures warning about face u, once per face.
    const auto face_finding = [&](const FaceNote& u, const char* kind, const char* hint) {
        Finding f;
        f.source = "measures";
        f.kind = kind;
        f.error = false;
        f.step_id = u.step_id;
        f.line = id_line(u.step_id);
        f.entity = "face " + std::to_string(u.face);
        f.message = u.reason;
        f.hint = hint;
        return f;
    };
    for (const SolidMeasures& s : m.solids)
        for (const FaceNote& u : s.unmeasured) {
            if (!reported.insert(u.face).second)
                continue;
            Finding f = face_finding(u, "face_not_measured",
                                     "the solid's area and volume are partial sums without "
                                     "this face");
            f.incomplete = true;
            out.push_back(std::move(f));
        }
    // Faces measured where the file does not say them plainly: the values stand, with the
    // remark (and the area left in doubt) beside them.
    for (const SolidMeasures& s : m.solids)
        for (const FaceNote& u : s.remarks) {
            if (!reported.insert(u.face).second)
                continue;
            const bool doubt = u.area_uncertainty > 0.0;
            Finding f = face_finding(
                u, doubt ? "face_area_uncertain" : "face_loop_closed",
                doubt ? "the solid's area and volume stand, uncertain by what info reports"
                      : "the face is measured with the loop so closed");
            f.deviation = u.area_uncertainty;
            out.push_back(std::move(f));
        }
    // Solids whose faces do not close: the volume stands, uncertain by what info reports.
    std::set<std::uint32_t> seen;
    for (std::size_t i = 0; i < m.solids.size() && i < r.solids.size(); ++i) {
        const SolidMeasures& s = m.solids[i];
        if (!seen.insert(r.solids[i].solid.value()).second || !s.complete() ||
            !(s.volume_uncertainty - s.doubt_volume_uncertainty >
              kReportedVolumeUncertainty * std::abs(s.volume)))
            continue;
        Finding f;
        f.source = "measures";
        f.kind = "faces_do_not_close";
        f.error = false;
        f.step_id = static_cast<std::int64_t>(r.solids[i].step_id);
        f.line = id_line(f.step_id);
        f.entity = "solid " + std::to_string(r.solids[i].solid.index());
        f.deviation = s.closure;
        f.message = "the sum of n dA over its faces is " + json_number(s.closure) +
                    ", not 0: the volume " + json_number(s.volume) + " is known only to +-" +
                    json_number(s.volume_uncertainty);
        f.hint =
            "faces whose surfaces miss their shared edges: export with a tighter tolerance, "
            "or heal the faces onto their edges";
        out.push_back(std::move(f));
    }
    return out;
}

int exit_code(const step::ImportResult& r, const std::vector<Finding>& fs) {
    if (!r.has_brep())
        return kExitUnreadable;
    int rc = 0;
    for (const Finding& f : fs) {
        if (f.error)
            rc = worse_exit_code(rc, kExitReadWithErrors);
        else if (f.incomplete)
            rc = worse_exit_code(rc, kExitIncomplete);
    }
    return rc;
}

struct Summary {
    std::size_t errors = 0, warnings = 0;
    std::map<std::string, std::size_t> by_source, by_kind;
};

Summary summarise(const std::vector<Finding>& fs) {
    Summary s;
    for (const Finding& f : fs) {
        ++(f.error ? s.errors : s.warnings);
        ++s.by_source[f.source];
        ++s.by_kind[f.kind];
    }
    return s;
}

Json counts_json(const std::map<std::string, std::size_t>& m) {
    Json o = Json::object();
    for (const auto& [k, n] : m)
        o[k] = n;
    return o;
}

Json finding_json(const Finding& f) {
    // 0 and empty mean "not known" in a finding, null in its JSON.
    const auto known = [](const auto& v, bool is_known) { return is_known ? Json(v) : Json(); };
    Json o;
    o["source"] = f.source;
    o["kind"] = f.kind;
    o["severity"] = f.error ? "error" : "warning";
    o["line"] = known(f.line, f.line != 0);
    o["column"] = known(f.column, f.column != 0);
    o["step_id"] = f.step_id ? Json(*f.step_id) : Json();
    o["entity"] = known(f.entity, !f.entity.empty());
    o["related_step_ids"] = f.related;
    o["deviation"] = f.deviation ? Json(*f.deviation) : Json();
    o["message"] = f.message;
    o["root_cause"] = f.root_cause ? Json(*f.root_cause) : Json();
    o["hint"] = known(f.hint, !f.hint.empty());
    return o;
}

Json file_json(const step::ImportResult& r, const std::vector<Finding>& fs, int rc) {
    Json o;
    o["file"] = r.file;
    Json findings = Json::array();
    for (const Finding& f : fs)
        findings.push_back(finding_json(f));
    o["findings"] = std::move(findings);
    const Summary s = summarise(fs);
    Json summary;
    summary["findings"] = fs.size();
    summary["errors"] = s.errors;
    summary["warnings"] = s.warnings;
    summary["by_source"] = counts_json(s.by_source);
    summary["by_kind"] = counts_json(s.by_kind);
    summary["solids"] = r.solids.size();
    summary["exit_code"] = rc;
    o["summary"] = std::move(summary);
    return o;
}

void file_text(const step::ImportResult& r, const std::vector<Finding>& fs, int rc,
               std::ostream& out) {
    for (const Finding& f : fs) {
        // A line is the STEP file's: for a native file, the one it was converted from.
        out << (f.line && !r.source.empty() ? r.source : r.file);
        if (f.line) {
            out << ":" << f.line;
            if (f.column)
                out << ":" << f.column;
        }
        out << ": " << (f.error ? "error" : "warning") << ": ";
        if (f.step_id)
            out << "#" << *f.step_id << ": ";
        out << f.kind << ": ";
        if (!f.entity.empty())
            out << f.entity << ": ";
        out << f.message;
        if (f.deviation)
            out << " (deviation " << json_number(*f.deviation) << ")";
        if (!f.related.empty()) {
            out << " [with";
            for (const std::int64_t id : f.related)
                out << " #" << id;
            out << "]";
        }
        out << "\n";
        if (!f.hint.empty())
            out << "    hint: " << f.hint << "\n";
    }
    const Summary s = summarise(fs);
    out << r.file << ": " << fs.size() << " findings, " << s.errors << " errors, " << s.warnings
        << " warnings";
    if (!s.by_source.empty()) {
        out << " (";
        bool first = true;
        for (const auto& [k, n] : s.by_source) {
            out << (first ? "" : ", ") << k << " " << n;
            first = false;
        }
        out << ")";
    }
    out << "; " << r.solids.size() << " placed solids; exit " << rc << "\n";
}

}  // namespace

int run_check(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    std::vector<std::string_view> files;
    bool as_json = false;
    for (const std::string_view a : args) {
        if (a == "--json") {
            as_json = true;
        } else if (!a.empty() && a.front() == '-') {
            err << "brepscope check: unknown option '" << a << "'\n" << kUsage;
            return kExitUsage;
        } else {
            files.push_back(a);
        }
    }
    if (files.empty()) {
        err << "brepscope check: no input file\n" << kUsage;
        return kExitUsage;
    }
    int rc = 0;
    for (const std::string_view file : files) {
        step::ImportOptions options;
        options.entity_lines = true;
        const step::ImportResult r = step::import_file(std::string(file), options);
        const std::vector<Finding> fs = findings(r);
        const int file_rc = exit_code(r, fs);
        rc = worse_exit_code(rc, file_rc);
        if (as_json)
            out << json_text(file_json(r, fs, file_rc)) << "\n";
        else
            file_text(r, fs, file_rc, out);
    }
    return rc;
}

}  // namespace brepscope::cli
