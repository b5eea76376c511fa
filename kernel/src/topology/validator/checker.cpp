#include "checker.hpp"

#include <utility>

namespace brepscope::topology::detail {

std::vector<Diagnostic> Checker::run(bool geometry) {
    references();
    build_uses();
    radial_cycles();
    loop_cycles();
    vertex_gaps();
    disk_cycles();
    lists();
    if (geometry) {
        vertices_on_curves();
        edges_on_surfaces();
        pcurves();
        degenerate_and_short_edges();
        orientation();
        closed_shells();
        uv_rules();
        shells_inverted();
        nurbs();
    }
    for (Diagnostic& d : out_) {
        d.step_id = m_.source_id(d.entity);
    }
    return std::move(out_);
}

void Checker::emit(DiagnosticKind kind, EntityRef entity, std::vector<EntityRef> related,
                   std::optional<double> deviation, std::string message, Severity severity) {
    Diagnostic d;
    d.kind = kind;
    d.severity = severity;
    d.entity = entity;
    d.related = std::move(related);
    d.deviation = deviation;
    d.message = std::move(message);
    out_.push_back(std::move(d));
}

}  // namespace brepscope::topology::detail

namespace brepscope::topology {

std::vector<Diagnostic> check(const Model& model, const Tolerance& tol,
                              const CheckOptions& options) {
    return detail::Checker(model, tol, options).run(options.geometry);
}

std::vector<Diagnostic> check_structure(const Model& model) {
    if (structure_is_sound(model)) {
        return {};
    }
    const CheckOptions options;
    return detail::Checker(model, Tolerance{}, options).run(false);
}

}  // namespace brepscope::topology
