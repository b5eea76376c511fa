#include "brepscope/step/header.hpp"

#include "brepscope/step/value.hpp"
#include "header_extraction.hpp"

namespace brepscope::step {

SchemaName parse_schema_name(std::string_view text) {
    SchemaName s;
    s.text = std::string(text);
    std::size_t b = 0;
    while (b < text.size() && text[b] == ' ')
        ++b;
    std::size_t e = b;
    while (e < text.size() && text[e] != ' ' && text[e] != '{')
        ++e;
    s.name = std::string(text.substr(b, e - b));
    const std::size_t brace = text.find('{', e);
    if (brace != std::string_view::npos) {
        const std::size_t close = text.find('}', brace);
        s.object_identifier = std::string(text.substr(
            brace, close == std::string_view::npos ? std::string_view::npos : close - brace + 1));
    }
    return s;
}

namespace detail {

namespace {

class HeaderReader {
  public:
    HeaderReader(const TableStorage& st, DiagnosticSink& sink) : st_(st), sink_(sink) {}

    void warn(const HeaderInstance& h, std::string message) {
        sink_.add(DiagnosticKind::header_error, Severity::warning, h.offset, std::nullopt,
                  std::string(st_.symbols.name(h.type)) + ": " + message);
    }

    List params(const HeaderInstance& h) { return Value(&st_, h.list_word).as_list(); }

    // A STRING attribute; `$` reads as empty.
    std::string text(const HeaderInstance& h, List p, std::size_t i, const char* what) {
        if (i >= p.size()) {
            warn(h, std::string("missing ") + what);
            return {};
        }
        const Value v = p[i];
        if (v.is_string())
            return std::string(v.as_string());
        if (!v.is_omitted())
            warn(h, std::string(what) + " should be a string, not " +
                        std::string(to_string(v.kind())));
        return {};
    }

    // A LIST OF STRING attribute.
    std::vector<std::string> texts(const HeaderInstance& h, List p, std::size_t i,
                                   const char* what) {
        std::vector<std::string> out;
        if (i >= p.size()) {
            warn(h, std::string("missing ") + what);
            return out;
        }
        const Value v = p[i];
        if (v.is_omitted())
            return out;
        if (!v.is_list()) {
            warn(h, std::string(what) + " should be a list of strings, not " +
                        std::string(to_string(v.kind())));
            return out;
        }
        for (Value e : v.as_list()) {
            if (e.is_string())
                out.emplace_back(e.as_string());
            else
                warn(h, std::string(what) + " should hold only strings");
        }
        return out;
    }

  private:
    const TableStorage& st_;
    DiagnosticSink& sink_;
};

}  // namespace

Header extract_header(const TableStorage& st, const ParseSummary& summary, DiagnosticSink& sink) {
    const std::vector<HeaderInstance>& header = summary.header;
    Header out;
    HeaderReader r(st, sink);
    std::uint64_t last_offset = 0;
    for (const HeaderInstance& h : header) {
        last_offset = h.offset;
        const std::string_view type = st.symbols.name(h.type);
        const List p = r.params(h);
        if (type == "FILE_DESCRIPTION" && !out.has_file_description) {
            out.has_file_description = true;
            out.description = r.texts(h, p, 0, "description");
            out.implementation_level = r.text(h, p, 1, "implementation_level");
        } else if (type == "FILE_NAME" && !out.has_file_name) {
            out.has_file_name = true;
            out.name = r.text(h, p, 0, "name");
            out.time_stamp = r.text(h, p, 1, "time_stamp");
            out.author = r.texts(h, p, 2, "author");
            out.organization = r.texts(h, p, 3, "organization");
            out.preprocessor_version = r.text(h, p, 4, "preprocessor_version");
            out.originating_system = r.text(h, p, 5, "originating_system");
            out.authorization = r.text(h, p, 6, "authorization");
        } else if (type == "FILE_SCHEMA" && !out.has_file_schema) {
            out.has_file_schema = true;
            for (const std::string& s : r.texts(h, p, 0, "schema_identifiers"))
                out.schemas.push_back(parse_schema_name(s));
        }
    }
    auto missing = [&](bool has, const char* name) {
        if (!has)
            sink.add(DiagnosticKind::header_error, Severity::error, last_offset, std::nullopt,
                     std::string("the HEADER section has no ") + name);
    };
    if (summary.header_section) {
        missing(out.has_file_description, "FILE_DESCRIPTION");
        missing(out.has_file_name, "FILE_NAME");
        missing(out.has_file_schema, "FILE_SCHEMA");
    }
    return out;
}

}  // namespace detail

}  // namespace brepscope::step
