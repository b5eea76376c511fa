#include "brepscope/step/schema.hpp"

#include <algorithm>
#include <array>

namespace brepscope::step {

std::span<const std::string_view> supported_schemas() {
    static constexpr std::array<std::string_view, 4> kSchemas = {
        "CONFIG_CONTROL_DESIGN",  // AP203 edition 1
        "AP203_CONFIGURATION_CONTROLLED_3D_DESIGN_OF_MECHANICAL_PARTS_AND_ASSEMBLIES_MIM_LF",
        "AUTOMOTIVE_DESIGN",  // AP214
        "AP242_MANAGED_MODEL_BASED_3D_ENGINEERING_MIM_LF",
    };
    return kSchemas;
}

bool is_supported_schema(std::string_view name) {
    auto upper = [](char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; };
    for (std::string_view s : supported_schemas()) {
        if (s.size() == name.size() && std::equal(s.begin(), s.end(), name.begin(),
                                                  [&](char a, char b) { return a == upper(b); }))
            return true;
    }
    return false;
}

}  // namespace brepscope::step
