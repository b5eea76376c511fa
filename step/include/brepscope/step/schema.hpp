#pragma once

#include <span>
#include <string_view>

namespace brepscope::step {

/// The STEP application protocols whose geometry and topology subset brepscope reads.
std::span<const std::string_view> supported_schemas();

}  // namespace brepscope::step
