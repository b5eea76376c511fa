#include <algorithm>
#include <catch2/catch.hpp>

#include "brepscope/step/schema.hpp"

TEST_CASE("the reader names AP203, AP214 and AP242 among its schemas", "[step]") {
    const auto schemas = brepscope::step::supported_schemas();
    auto has = [&](std::string_view s) {
        return std::find(schemas.begin(), schemas.end(), s) != schemas.end();
    };
    CHECK(has("CONFIG_CONTROL_DESIGN"));
    CHECK(has("AUTOMOTIVE_DESIGN"));
    CHECK(has("AP242_MANAGED_MODEL_BASED_3D_ENGINEERING_MIM_LF"));
}
