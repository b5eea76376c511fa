#pragma once

#include <span>
#include <string_view>

namespace brepscope::step {

/// The STEP application protocols whose geometry and topology subset brepscope reads.
std::span<const std::string_view> supported_schemas();

/// Whether a FILE_SCHEMA name (without its `{ ... }` object identifier) is one of
/// supported_schemas(), ignoring case as EXPRESS does.
bool is_supported_schema(std::string_view name);

}  // namespace brepscope::step
