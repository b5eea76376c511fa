#pragma once

#include <cstdint>
#include <string_view>

namespace brepscope::analysis {

/// The symmetry paper's face classes (its Section 3.2).
enum class FaceClass : std::uint8_t {
    axisymmetric,         ///< axisymmetric surface bounded only by axisymmetric loops
    pseudo_axisymmetric,  ///< axisymmetric surface and outer boundary, with inner loops
    cyclic,               ///< equivalent to other faces (or to itself) by a rotation
    non_axisymmetric,
};
/// "axisymmetric", "pseudo_axisymmetric", "cyclic", "non_axisymmetric".
std::string_view to_string(FaceClass c);

}  // namespace brepscope::analysis
