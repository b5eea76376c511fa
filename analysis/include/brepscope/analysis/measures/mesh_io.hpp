#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "brepscope/analysis/measures/tessellation.hpp"

namespace brepscope::analysis::measures {

/// Wavefront OBJ: `v x y z` (17 significant digits), then for each face in order of first
/// appearance a group `g face_<id>` with its triangles `f a b c` (1-based). Byte-identical
/// for the same mesh.
void write_obj(std::ostream& out, const Mesh& mesh);

/// Binary glTF 2.0 (.glb): one buffer with float32 positions and uint32 indices; one mesh
/// with one triangle primitive per B-Rep face, all sharing the POSITION accessor (so the
/// mesh stays watertight); each primitive's `extras.face_id` is the B-Rep face id.
/// Deterministic bytes.
std::vector<std::uint8_t> glb_bytes(const Mesh& mesh);
void write_glb(std::ostream& out, const Mesh& mesh);

}  // namespace brepscope::analysis::measures
