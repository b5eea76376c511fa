#include "brepscope/step/part21_writer.hpp"

#include <charconv>

#include "brepscope/step/string_codec.hpp"

namespace brepscope::step {

std::string format_real(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, r.ptr);
    // to_chars gives `1`, `0.5`, `1e+20`, `1.5e-07`; Part 21 needs a point and an upper E.
    const std::size_t e = s.find('e');
    std::string mantissa = s.substr(0, e);
    std::string exponent = e == std::string::npos ? "" : "E" + s.substr(e + 1);
    if (mantissa.find('.') == std::string::npos)
        mantissa += '.';
    return mantissa + exponent;
}

void write_value(const Value& value, std::string& out) {
    // Iterative, so a million nested lists or typed parameters cost heap, not stack: a work
    // stack of values still to write and of punctuation still to emit.
    struct Item {
        Value value;
        char punctuation;  // 0: write `value`
    };
    std::vector<Item> work{{value, 0}};
    const Value none = value;
    while (!work.empty()) {
        const Item item = work.back();
        work.pop_back();
        if (item.punctuation != 0) {
            out += item.punctuation;
            continue;
        }
        const Value& v = item.value;
        switch (v.kind()) {
            case ValueKind::integer:
                out += std::to_string(v.as_integer());
                break;
            case ValueKind::real:
                out += format_real(v.as_real());
                break;
            case ValueKind::string:
                out += encode_part21_string(v.as_string());
                break;
            case ValueKind::enumeration:
                out += '.';
                out += v.as_enumeration();
                out += '.';
                break;
            case ValueKind::binary:
                out += '"';
                out += v.as_binary();
                out += '"';
                break;
            case ValueKind::reference:
                out += '#';
                out += std::to_string(v.reference_id());
                break;
            case ValueKind::omitted:
                out += '$';
                break;
            case ValueKind::derived:
                out += '*';
                break;
            case ValueKind::list: {
                const List list = v.as_list();
                out += '(';
                work.push_back({none, ')'});
                for (std::size_t i = list.size(); i-- > 0;) {
                    work.push_back({list[i], 0});
                    if (i != 0)
                        work.push_back({none, ','});
                }
                break;
            }
            case ValueKind::typed:
                out += v.typed_name();
                out += '(';
                work.push_back({none, ')'});
                work.push_back({v.typed_value(), 0});
                break;
        }
    }
}

namespace {
void write_parameters(const List& params, std::string& out) {
    out += '(';
    for (std::size_t i = 0; i < params.size(); ++i) {
        if (i)
            out += ',';
        write_value(params[i], out);
    }
    out += ')';
}
}  // namespace

void write_entity(const Entity& e, std::string& out) {
    out += '#';
    out += std::to_string(e.id());
    out += '=';
    if (e.is_complex()) {
        out += '(';
        for (std::size_t i = 0; i < e.partial_count(); ++i) {
            const Partial p = e.partial(i);
            out += p.type_name;
            write_parameters(p.parameters, out);
        }
        out += ')';
    } else {
        out += e.partial_count() == 0 ? std::string_view("MALFORMED_ENTITY") : e.type();
        write_parameters(e.parameters(), out);
    }
    out += ";\n";
}

std::string write_part21(const Header& h, const EntityTable& entities) {
    std::string out = "ISO-10303-21;\nHEADER;\n";
    auto strings = [&](const std::vector<std::string>& v) {
        out += '(';
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (i)
                out += ',';
            out += encode_part21_string(v[i]);
        }
        out += ')';
    };
    out += "FILE_DESCRIPTION(";
    strings(h.description);
    out += ',' + encode_part21_string(h.implementation_level) + ");\n";
    out += "FILE_NAME(" + encode_part21_string(h.name) + ',' + encode_part21_string(h.time_stamp) +
           ',';
    strings(h.author);
    out += ',';
    strings(h.organization);
    out += ',' + encode_part21_string(h.preprocessor_version) + ',' +
           encode_part21_string(h.originating_system) + ',' +
           encode_part21_string(h.authorization) + ");\n";
    std::vector<std::string> schemas;
    for (const SchemaName& s : h.schemas)
        schemas.push_back(s.text);
    out += "FILE_SCHEMA(";
    strings(schemas);
    out += ");\nENDSEC;\nDATA;\n";
    for (Entity e : entities)
        write_entity(e, out);
    out += "ENDSEC;\nEND-ISO-10303-21;\n";
    return out;
}

}  // namespace brepscope::step
