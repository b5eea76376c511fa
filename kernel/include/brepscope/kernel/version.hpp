#pragma once

#include <string_view>

namespace brepscope {

/// Project version, taken from CMake's project() at configure time.
std::string_view version();

}  // namespace brepscope
