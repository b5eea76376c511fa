#include "brepscope/step/diagnostic.hpp"

namespace brepscope::step {

std::string_view to_string(DiagnosticKind kind) {
    switch (kind) {
        case DiagnosticKind::io_error:
            return "io_error";
        case DiagnosticKind::not_step:
            return "not_step";
        case DiagnosticKind::syntax_error:
            return "syntax_error";
        case DiagnosticKind::unexpected_end:
            return "unexpected_end";
        case DiagnosticKind::unterminated_string:
            return "unterminated_string";
        case DiagnosticKind::unterminated_comment:
            return "unterminated_comment";
        case DiagnosticKind::invalid_string_encoding:
            return "invalid_string_encoding";
        case DiagnosticKind::invalid_binary:
            return "invalid_binary";
        case DiagnosticKind::number_out_of_range:
            return "number_out_of_range";
        case DiagnosticKind::id_out_of_range:
            return "id_out_of_range";
        case DiagnosticKind::nesting_too_deep:
            return "nesting_too_deep";
        case DiagnosticKind::token_too_long:
            return "token_too_long";
        case DiagnosticKind::duplicate_id:
            return "duplicate_id";
        case DiagnosticKind::dangling_reference:
            return "dangling_reference";
        case DiagnosticKind::reference_cycle:
            return "reference_cycle";
        case DiagnosticKind::header_error:
            return "header_error";
        case DiagnosticKind::unsupported_section:
            return "unsupported_section";
        case DiagnosticKind::trailing_data:
            return "trailing_data";
        case DiagnosticKind::too_many_diagnostics:
            return "too_many_diagnostics";
    }
    return "unknown";
}

std::string_view to_string(Severity severity) {
    return severity == Severity::error ? "error" : "warning";
}

std::string to_string(const Diagnostic& d) {
    std::string out;
    if (!d.file.empty()) {
        out += d.file;
        out += ':';
    }
    if (d.line != 0) {
        out += std::to_string(d.line);
        out += ':';
        out += std::to_string(d.column);
        out += ':';
    }
    if (!out.empty())
        out += ' ';
    out += to_string(d.severity);
    out += ": ";
    if (d.entity) {
        out += '#';
        out += std::to_string(*d.entity);
        out += ": ";
    }
    out += d.message;
    return out;
}

}  // namespace brepscope::step
