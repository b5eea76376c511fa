#include "entity_classifier.hpp"

#include <array>

namespace brepscope::step::import_detail {

namespace {

struct NamedKind {
    std::string_view name;
    K kind;
};

// Simple-instance type names and what they map to.
constexpr std::array kSimpleKinds = {
    NamedKind{"CARTESIAN_POINT", K::cartesian_point},
    NamedKind{"DIRECTION", K::direction},
    NamedKind{"VECTOR", K::vector},
    NamedKind{"AXIS1_PLACEMENT", K::axis1_placement},
    NamedKind{"AXIS2_PLACEMENT_2D", K::axis2_placement_2d},
    NamedKind{"AXIS2_PLACEMENT_3D", K::axis2_placement_3d},
    NamedKind{"LINE", K::line},
    NamedKind{"CIRCLE", K::circle},
    NamedKind{"ELLIPSE", K::ellipse},
    NamedKind{"PARABOLA", K::parabola},
    NamedKind{"HYPERBOLA", K::hyperbola},
    NamedKind{"B_SPLINE_CURVE_WITH_KNOTS", K::bspline_curve},
    NamedKind{"BEZIER_CURVE", K::bspline_curve},
    NamedKind{"UNIFORM_CURVE", K::bspline_curve},
    NamedKind{"QUASI_UNIFORM_CURVE", K::bspline_curve},
    NamedKind{"TRIMMED_CURVE", K::trimmed_curve},
    NamedKind{"POLYLINE", K::polyline},
    NamedKind{"SURFACE_CURVE", K::surface_curve},
    NamedKind{"SEAM_CURVE", K::surface_curve},
    NamedKind{"INTERSECTION_CURVE", K::surface_curve},
    NamedKind{"BOUNDED_SURFACE_CURVE", K::surface_curve},
    NamedKind{"COMPOSITE_CURVE", K::composite_curve},
    NamedKind{"PLANE", K::plane},
    NamedKind{"CYLINDRICAL_SURFACE", K::cylindrical_surface},
    NamedKind{"CONICAL_SURFACE", K::conical_surface},
    NamedKind{"SPHERICAL_SURFACE", K::spherical_surface},
    NamedKind{"TOROIDAL_SURFACE", K::toroidal_surface},
    NamedKind{"DEGENERATE_TOROIDAL_SURFACE", K::degenerate_toroidal_surface},
    NamedKind{"B_SPLINE_SURFACE_WITH_KNOTS", K::bspline_surface},
    NamedKind{"BEZIER_SURFACE", K::bspline_surface},
    NamedKind{"UNIFORM_SURFACE", K::bspline_surface},
    NamedKind{"QUASI_UNIFORM_SURFACE", K::bspline_surface},
    NamedKind{"SURFACE_OF_REVOLUTION", K::surface_of_revolution},
    NamedKind{"SURFACE_OF_LINEAR_EXTRUSION", K::surface_of_linear_extrusion},
    NamedKind{"OFFSET_SURFACE", K::offset_surface},
    NamedKind{"RECTANGULAR_TRIMMED_SURFACE", K::rectangular_trimmed_surface},
    NamedKind{"VERTEX_POINT", K::vertex_point},
    NamedKind{"EDGE_CURVE", K::edge_curve},
    NamedKind{"ORIENTED_EDGE", K::oriented_edge},
    NamedKind{"EDGE_LOOP", K::edge_loop},
    NamedKind{"VERTEX_LOOP", K::vertex_loop},
    NamedKind{"POLY_LOOP", K::poly_loop},
    NamedKind{"FACE_BOUND", K::face_bound},
    NamedKind{"FACE_OUTER_BOUND", K::face_outer_bound},
    NamedKind{"ADVANCED_FACE", K::advanced_face},
    NamedKind{"FACE_SURFACE", K::advanced_face},
    NamedKind{"CLOSED_SHELL", K::closed_shell},
    NamedKind{"OPEN_SHELL", K::open_shell},
    NamedKind{"ORIENTED_CLOSED_SHELL", K::oriented_closed_shell},
    NamedKind{"ORIENTED_OPEN_SHELL", K::oriented_open_shell},
    NamedKind{"MANIFOLD_SOLID_BREP", K::manifold_solid_brep},
    NamedKind{"BREP_WITH_VOIDS", K::brep_with_voids},
    NamedKind{"FACETED_BREP", K::faceted_brep},
    NamedKind{"SHELL_BASED_SURFACE_MODEL", K::shell_based_surface_model},
    NamedKind{"MAPPED_ITEM", K::mapped_item},
    NamedKind{"REPRESENTATION_MAP", K::representation_map},
    NamedKind{"ITEM_DEFINED_TRANSFORMATION", K::item_defined_transformation},
    NamedKind{"SHAPE_REPRESENTATION_RELATIONSHIP", K::representation_relationship},
    NamedKind{"REPRESENTATION_RELATIONSHIP", K::representation_relationship},
    NamedKind{"SHAPE_DEFINITION_REPRESENTATION", K::shape_definition_representation},
    NamedKind{"PRODUCT_DEFINITION_SHAPE", K::product_definition_shape},
    NamedKind{"PRODUCT_DEFINITION", K::product_definition},
    NamedKind{"PRODUCT_DEFINITION_WITH_ASSOCIATED_DOCUMENTS", K::product_definition},
    NamedKind{"PRODUCT_DEFINITION_FORMATION", K::product_definition_formation},
    NamedKind{"PRODUCT_DEFINITION_FORMATION_WITH_SPECIFIED_SOURCE",
              K::product_definition_formation},
    NamedKind{"PRODUCT", K::product},
    NamedKind{"LENGTH_MEASURE_WITH_UNIT", K::measure_with_unit},
    NamedKind{"PLANE_ANGLE_MEASURE_WITH_UNIT", K::measure_with_unit},
    NamedKind{"MEASURE_WITH_UNIT", K::measure_with_unit},
    NamedKind{"UNCERTAINTY_MEASURE_WITH_UNIT", K::uncertainty},
    NamedKind{"PCURVE", K::pcurve},
    NamedKind{"DEFINITIONAL_REPRESENTATION", K::definitional_representation},
    NamedKind{"NEXT_ASSEMBLY_USAGE_OCCURRENCE", K::next_assembly_usage_occurrence},
    NamedKind{"CONTEXT_DEPENDENT_SHAPE_REPRESENTATION", K::context_dependent_shape_representation},
};

}  // namespace

EntityClassifier::EntityClassifier(const EntityTable& table) {
    kinds_.assign(table.symbols().size(), K::other);
    for (const NamedKind& nk : kSimpleKinds) {
        if (auto s = table.symbol(nk.name))
            kinds_[s->index] = nk.kind;
    }
}

}  // namespace brepscope::step::import_detail
