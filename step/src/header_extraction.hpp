#pragma once

#include <vector>

#include "brepscope/step/header.hpp"
#include "parser.hpp"

namespace brepscope::step::detail {

/// Reads FILE_DESCRIPTION, FILE_NAME and FILE_SCHEMA from the parsed header instances,
/// reporting missing ones (errors) and ill-typed attributes (warnings).
Header extract_header(const TableStorage& storage, const ParseSummary& summary,
                      DiagnosticSink& sink);

}  // namespace brepscope::step::detail
