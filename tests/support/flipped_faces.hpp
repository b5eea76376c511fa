#pragma once
// Faces written with their same_sense flag against their loops, as some exporters do.

#include <cstddef>
#include <variant>

#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::test_support {

/// Flips the same_sense flag of every face on a surface of kind S; returns how many.
template <class S>
std::size_t flip_sense_of(topology::Model& m) {
    std::size_t flipped = 0;
    for (const topology::FaceId f : m.faces()) {
        if (std::holds_alternative<S>(m.face_surface(f))) {
            m.set_face_sense(f, !m.face(f).same_sense);
            ++flipped;
        }
    }
    return flipped;
}

}  // namespace brepscope::test_support
