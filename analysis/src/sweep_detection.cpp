#include "brepscope/analysis/sweep_detection.hpp"

namespace brepscope::analysis {

std::string_view to_string(Primitive p) {
    switch (p) {
        case Primitive::none:
            return "none";
        case Primitive::sphere:
            return "sphere";
        case Primitive::half_sphere:
            return "half_sphere";
        case Primitive::torus:
            return "torus";
        case Primitive::tetrahedron:
            return "tetrahedron";
        case Primitive::cone:
            return "cone";
    }
    return "none";
}

std::string_view to_string(FaceScheme s) {
    switch (s) {
        case FaceScheme::submappable:
            return "submappable";
        case FaceScheme::band:
            return "band";
        case FaceScheme::rectangle:
            return "rectangle";
        case FaceScheme::unstructured:
            return "unstructured";
    }
    return "unstructured";
}

// PLACEHOLDER (API published early for issue #9): auto sweep detection, primitives and
// the partial sweep land in the next commits; until then B2 is 0 with this reason.
SweepResult detect_sweep(const topology::Model&, topology::SolidId, const Tolerance&) {
    SweepResult r;
    r.reason = "not implemented yet";
    return r;
}

}  // namespace brepscope::analysis
