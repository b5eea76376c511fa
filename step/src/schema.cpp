#include "brepscope/step/schema.hpp"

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

}  // namespace brepscope::step
