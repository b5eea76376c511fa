#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace brepscope::cli {

/// `brepscope tessellate FILE -o OUT.glb|OUT.obj`: a triangle mesh of every face, watertight
/// across shared edges, with the face of each triangle (glTF: one primitive per face with
/// `extras.face_id`; OBJ: one `g face_<id>` group per face). Returns 0 when the mesh was
/// written, 1 when the file could not be read as a B-Rep or the output not written, 2 on
/// usage errors.
int run_tessellate(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brepscope::cli
