#pragma once

// Parameter access: an entity's parameters read as what the mapping expects (a number, a
// list, .T./.F., ...), or a MapError saying what was found instead.

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "brepscope/step/entity.hpp"
#include "map_error.hpp"

namespace brepscope::step::import_detail {

inline List params(const Entity& e, std::size_t min_count) {
    if (e.is_complex())
        throw MapError{ImportDiagnosticKind::wrong_parameter,
                       "complex instance where a simple one was expected"};
    List l = e.parameters();
    if (l.size() < min_count)
        throw MapError{ImportDiagnosticKind::wrong_parameter,
                       "expected at least " + std::to_string(min_count) + " parameters, found " +
                           std::to_string(l.size())};
    return l;
}
inline List partial_params(const Entity& e, std::string_view type, std::size_t min_count) {
    if (!e.is_complex()) {
        if (e.type() == type)
            return params(e, min_count);
        throw MapError{ImportDiagnosticKind::wrong_parameter,
                       "no " + std::string(type) + " in this instance"};
    }
    auto p = e.find_partial(type);
    if (!p)
        throw MapError{ImportDiagnosticKind::wrong_parameter,
                       "complex instance has no " + std::string(type) + " part"};
    if (p->parameters.size() < min_count)
        throw MapError{ImportDiagnosticKind::wrong_parameter,
                       std::string(type) + " needs " + std::to_string(min_count) +
                           " parameters, found " + std::to_string(p->parameters.size())};
    return p->parameters;
}
inline double number(const Value& v, std::string_view what) {
    Value x = v;
    if (x.is_typed())
        x = x.typed_value();
    if (!x.is_number())
        throw MapError{
            ImportDiagnosticKind::wrong_parameter,
            std::string(what) + ": expected a number, found " + std::string(to_string(x.kind()))};
    const double d = x.as_number();
    if (!std::isfinite(d))
        throw MapError{ImportDiagnosticKind::wrong_parameter, std::string(what) + ": not finite"};
    return d;
}
inline std::int64_t integer(const Value& v, std::string_view what) {
    if (!v.is_integer())
        throw MapError{
            ImportDiagnosticKind::wrong_parameter,
            std::string(what) + ": expected an integer, found " + std::string(to_string(v.kind()))};
    return v.as_integer();
}
inline bool boolean(const Value& v, std::string_view what) {
    if (v.is_enumeration()) {
        if (auto l = v.as_logical()) {
            if (*l == Logical::true_value)
                return true;
            if (*l == Logical::false_value)
                return false;
        }
    }
    throw MapError{ImportDiagnosticKind::wrong_parameter,
                   std::string(what) + ": expected .T. or .F."};
}
inline List list(const Value& v, std::string_view what) {
    if (!v.is_list())
        throw MapError{
            ImportDiagnosticKind::wrong_parameter,
            std::string(what) + ": expected a list, found " + std::string(to_string(v.kind()))};
    return v.as_list();
}
inline std::string text(const Value& v) {
    return v.is_string() ? std::string(v.as_string()) : std::string();
}

}  // namespace brepscope::step::import_detail
