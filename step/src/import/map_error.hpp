#pragma once

// Why an entity could not be mapped: thrown by the mapping of one entity, caught by
// Importer::guarded, which turns it into that entity's one diagnostic.

#include <charconv>
#include <optional>
#include <string>

#include "brepscope/step/import.hpp"

namespace brepscope::step::import_detail {

struct MapError {
    ImportDiagnosticKind kind;
    std::string message;
    /// A follow-on: the entity whose own failure is the cause (the first that failed).
    std::optional<EntityId> root = std::nullopt;
};

// A number as its shortest round-trip text (20, 0.1), for messages.
inline std::string shortest(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace brepscope::step::import_detail
