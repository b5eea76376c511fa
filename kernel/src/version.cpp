#include "brepscope/kernel/version.hpp"

namespace brepscope {

std::string_view version() {
    return BREPSCOPE_VERSION;
}

}  // namespace brepscope
