#pragma once

// Entity classification: what each entity of a file maps to (a point, an edge, a
// representation, a unit, ...), decided once per type symbol so that asking costs one
// table lookup per entity.

#include <cstdint>
#include <string_view>
#include <vector>

#include "brepscope/step/entity.hpp"
#include "brepscope/step/entity_table.hpp"

namespace brepscope::step::import_detail {

// What an entity maps to. Decided by its type symbol alone (a table lookup) except for
// complex instances and representations, whose parameters or partials decide.
enum class K : std::uint8_t {
    other,
    // geometry
    cartesian_point,
    direction,
    vector,
    axis1_placement,
    axis2_placement_2d,
    axis2_placement_3d,
    line,
    circle,
    ellipse,
    parabola,
    hyperbola,
    bspline_curve,  // any B-spline curve form, simple or complex
    trimmed_curve,
    polyline,
    surface_curve,  // SURFACE_CURVE, SEAM_CURVE, INTERSECTION_CURVE, BOUNDED_SURFACE_CURVE
    composite_curve,
    plane,
    cylindrical_surface,
    conical_surface,
    spherical_surface,
    toroidal_surface,
    degenerate_toroidal_surface,
    bspline_surface,
    surface_of_revolution,
    surface_of_linear_extrusion,
    offset_surface,
    rectangular_trimmed_surface,
    // topology
    vertex_point,
    edge_curve,
    oriented_edge,
    edge_loop,
    vertex_loop,
    poly_loop,
    face_bound,
    face_outer_bound,
    advanced_face,  // ADVANCED_FACE, FACE_SURFACE
    closed_shell,
    open_shell,
    oriented_closed_shell,
    oriented_open_shell,
    manifold_solid_brep,
    brep_with_voids,
    faceted_brep,
    shell_based_surface_model,
    // structure
    mapped_item,
    representation_map,
    item_defined_transformation,
    representation_relationship,
    shape_definition_representation,
    product_definition_shape,
    product_definition,
    product_definition_formation,
    product,
    representation,  // any *SHAPE_REPRESENTATION with (name, items, context)
    context,         // a representation context (units, uncertainty)
    unit,
    measure_with_unit,
    uncertainty,
    pcurve,
    definitional_representation,
    next_assembly_usage_occurrence,
    context_dependent_shape_representation,
};

class EntityClassifier {
  public:
    /// Interns nothing: a type name the file does not use has no symbol and no slot.
    explicit EntityClassifier(const EntityTable& table);

    K of(const Entity& e) const {
        if (e.is_malformed())
            return K::other;
        if (!e.is_complex()) {
            const K k = simple_kind(e.type_symbol());
            if (k == K::other && is_representation_type(e.type(), e.parameters()))
                return K::representation;
            return k;
        }
        // Complex instances: the partial that decides what the instance is.
        bool rep = false, ctx = false, unit = false, rel = false, mwu = false;
        for (std::size_t i = 0; i < e.partial_count(); ++i) {
            const Partial p = e.partial(i);
            const K k = simple_kind(p.type);
            switch (k) {
                case K::bspline_curve:
                case K::bspline_surface:
                    return k;
                case K::representation_relationship:
                    rel = true;
                    break;
                case K::measure_with_unit:
                    mwu = true;
                    break;
                default:
                    break;
            }
            const std::string_view n = p.type_name;
            if (n == "B_SPLINE_CURVE")
                return K::bspline_curve;
            if (n == "B_SPLINE_SURFACE")
                return K::bspline_surface;
            if (n == "GLOBAL_UNIT_ASSIGNED_CONTEXT" || n == "GEOMETRIC_REPRESENTATION_CONTEXT")
                ctx = true;
            if (n == "NAMED_UNIT" || n == "SI_UNIT" || n == "CONVERSION_BASED_UNIT")
                unit = true;
            if (n == "REPRESENTATION" && p.parameters.size() == 3)
                rep = true;
        }
        if (rel)
            return K::representation_relationship;
        if (ctx)
            return K::context;
        if (unit)
            return K::unit;
        if (mwu)
            return K::measure_with_unit;
        if (rep)
            return K::representation;
        return K::other;
    }
    static bool is_representation_type(std::string_view type, const List& params) {
        if (type.find("SHAPE_REPRESENTATION") == std::string_view::npos && type != "REPRESENTATION")
            return false;
        if (type == "SHAPE_DEFINITION_REPRESENTATION" ||
            type == "CONTEXT_DEPENDENT_SHAPE_REPRESENTATION" ||
            type.find("RELATIONSHIP") != std::string_view::npos)
            return false;
        return params.size() == 3 && params[1].is_list() && params[2].is_reference();
    }

  private:
    K simple_kind(Symbol s) const { return s.index < kinds_.size() ? kinds_[s.index] : K::other; }

    std::vector<K> kinds_;  // by symbol index
};

}  // namespace brepscope::step::import_detail
