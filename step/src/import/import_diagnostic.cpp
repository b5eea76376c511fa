// An import diagnostic as text: its kind's name, and the one-line form the CLI prints.

#include <string>

#include "brepscope/step/import.hpp"

namespace brepscope::step {

std::string_view to_string(ImportDiagnosticKind kind) {
    switch (kind) {
        case ImportDiagnosticKind::read_error:
            return "read_error";
        case ImportDiagnosticKind::wrong_parameter:
            return "wrong_parameter";
        case ImportDiagnosticKind::dangling_reference:
            return "dangling_reference";
        case ImportDiagnosticKind::wrong_entity_type:
            return "wrong_entity_type";
        case ImportDiagnosticKind::invalid_geometry:
            return "invalid_geometry";
        case ImportDiagnosticKind::invalid_nurbs:
            return "invalid_nurbs";
        case ImportDiagnosticKind::unsupported_entity:
            return "unsupported_entity";
        case ImportDiagnosticKind::units:
            return "units";
        case ImportDiagnosticKind::structure:
            return "structure";
        case ImportDiagnosticKind::no_brep:
            return "no_brep";
        case ImportDiagnosticKind::native_format:
            return "native_format";
    }
    return "unknown";
}

std::string_view ImportDiagnostic::kind_name() const {
    return kind == ImportDiagnosticKind::read_error ? to_string(reader_kind) : to_string(kind);
}

std::string to_string(const ImportDiagnostic& d) {
    std::string s = d.file.empty() ? std::string("<input>") : d.file;
    if (d.line != 0) {
        s += ":" + std::to_string(d.line);
        if (d.column != 0)
            s += ":" + std::to_string(d.column);
    }
    s += ": ";
    s += to_string(d.severity);
    s += ": ";
    if (d.step_id)
        s += "#" + std::to_string(*d.step_id) + ": ";
    s += d.kind_name();
    s += ": ";
    s += d.message;
    if (d.root_cause && d.root_cause != d.step_id)
        s += " (follow-on of #" + std::to_string(*d.root_cause) + ")";
    return s;
}

}  // namespace brepscope::step
