// STEP (AP203 / AP214 / AP242) B-Rep → kernel mapping.
//
// One Importer per file. Entities are classified once by interned type symbol (O(1) per
// entity); every mapped entity is cached by its EntityTable index, so a shared point,
// curve, edge or surface is mapped once. Errors in one entity become one diagnostic naming
// its #id and line; dependants skip what they cannot use and go on.

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "../table_access.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/knot_vector.hpp"
#include "brepscope/kernel/native/native_file.hpp"
#include "brepscope/kernel/native/prefault.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/natural_boundary.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/kernel/topology/validator.hpp"
#include "brepscope/step/entity.hpp"
#include "brepscope/step/import.hpp"
#include "brepscope/step/mapped_file.hpp"
#include "brepscope/step/native_document.hpp"

namespace brepscope::step {

namespace {

using topology::Coedge;
using topology::CurveId;
using topology::EdgeId;
using topology::EntityKind;
using topology::FaceId;
using topology::Model;
using topology::ShellId;
using topology::SolidId;
using topology::SurfaceId;
using topology::VertexId;

// Longest chain of nested representations (assembly depth) or unit conversions followed;
// real assemblies are under 20 deep, so this only stops cycles and hostile files.
constexpr int kMaxNestingDepth = 64;
// A vertex farther than this multiple of the linear tolerance from its edge's curve.
constexpr double kMaxVertexOffCurveFactor = 1000.0;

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

struct MapError {
    ImportDiagnosticKind kind;
    std::string message;
    /// A follow-on: the entity whose own failure is the cause (the first that failed).
    std::optional<EntityId> root = std::nullopt;
};

// A number as its shortest round-trip text (20, 0.1), for messages.
std::string shortest(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

// The si_unit_name values of ISO 10303-41.
bool is_si_unit_name(std::string_view n) {
    static constexpr std::array<std::string_view, 28> kNames = {
        "METRE",   "GRAM",           "SECOND", "AMPERE", "KELVIN",    "MOLE",  "CANDELA",
        "RADIAN",  "STERADIAN",      "HERTZ",  "NEWTON", "PASCAL",    "JOULE", "WATT",
        "COULOMB", "VOLT",           "FARAD",  "OHM",    "SIEMENS",   "WEBER", "TESLA",
        "HENRY",   "DEGREE_CELSIUS", "LUMEN",  "LUX",    "BECQUEREL", "GRAY",  "SIEVERT"};
    return std::find(kNames.begin(), kNames.end(), n) != kNames.end();
}

double si_prefix(std::string_view p) {
    static constexpr std::pair<std::string_view, double> kPrefixes[] = {
        {"EXA", 1e18},  {"PETA", 1e15},  {"TERA", 1e12},   {"GIGA", 1e9},
        {"MEGA", 1e6},  {"KILO", 1e3},   {"HECTO", 1e2},   {"DECA", 1e1},
        {"DECI", 1e-1}, {"CENTI", 1e-2}, {"MILLI", 1e-3},  {"MICRO", 1e-6},
        {"NANO", 1e-9}, {"PICO", 1e-12}, {"FEMTO", 1e-15}, {"ATTO", 1e-18}};
    for (const auto& [name, f] : kPrefixes) {
        if (name == p)
            return f;
    }
    throw MapError{ImportDiagnosticKind::units, "unknown SI prefix ." + std::string(p) + "."};
}

std::string length_unit_label(double metres) {
    struct Named {
        double m;
        const char* name;
    };
    // Exact values of the units exporters use; compared relatively because a file's
    // conversion factor (25.4 mm) goes through one multiplication.
    static constexpr Named kNames[] = {
        {1.0, "metre"},   {1e-2, "centimetre"}, {1e-3, "millimetre"}, {1e-6, "micrometre"},
        {0.0254, "inch"}, {0.3048, "foot"},     {1e3, "kilometre"}};
    constexpr double kRelative = 1e-9;  // far above one rounding, far below any unit ratio
    for (const Named& n : kNames) {
        if (std::abs(metres - n.m) <= kRelative * n.m)
            return n.name;
    }
    return "unit of " + std::to_string(metres) + " m";
}

enum class UnitKind : std::uint8_t { none, length, angle, solid_angle, other };

std::string_view unit_kind_name(UnitKind k) {
    switch (k) {
        case UnitKind::length:
            return "length";
        case UnitKind::angle:
            return "plane angle";
        case UnitKind::solid_angle:
            return "solid angle";
        default:
            return "other";
    }
}

struct Unit {
    UnitKind kind = UnitKind::none;
    double factor = 1.0;  // metres or radians per unit
    std::string name;
};

struct RepNode {
    EntityIndex entity;
    std::vector<EntityIndex> breps;  // solids and shell models among its items
    std::size_t group = 0;
};

struct Child {
    std::size_t child_group;
    Transform placement;  // child coordinates → parent coordinates
    std::string name;
    EntityIndex via = 0;   // the MAPPED_ITEM or relationship that places it
    bool dropped = false;  // it closes a cycle
};

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
    return a > std::numeric_limits<std::uint64_t>::max() - b
               ? std::numeric_limits<std::uint64_t>::max()
               : a + b;
}

class Importer {
  public:
    Importer(const EntityTable& table, std::string file, const ImportOptions& options,
             ImportResult& result)
        : t_(table),
          file_(std::move(file)),
          options_(options),
          r_(result),
          state_(table.size(), kUnmapped),
          used_(table.size(), 0),
          failure_root_(table.size(), 0) {
        kinds_.assign(table.symbols().size(), K::other);
        for (const NamedKind& nk : kSimpleKinds) {
            if (auto s = table.symbol(nk.name))
                kinds_[s->index] = nk.kind;
        }
    }

    void run();

  private:
    static constexpr std::uint32_t kUnmapped = 0xFFFFFFFFu;
    static constexpr std::uint32_t kFailed = 0xFFFFFFFEu;
    static constexpr std::uint32_t kInProgress = 0xFFFFFFFDu;
    static constexpr EntityIndex kNoGeometry = std::numeric_limits<EntityIndex>::max();

    // ---- diagnostics ---------------------------------------------------------------
    void diag(ImportDiagnosticKind kind, Severity sev, std::optional<Entity> e, std::string message,
              std::optional<EntityId> root = std::nullopt) {
        if (r_.diagnostics.size() >= options_.max_diagnostics) {
            ++r_.suppressed_diagnostics;
            return;
        }
        // The same finding reached again (a context read for its units and again for its
        // uncertainty) is told once.
        if (!reported_.insert({static_cast<int>(kind), e ? e->id() : EntityId{0}, message}).second)
            return;
        ImportDiagnostic d;
        d.kind = kind;
        d.severity = sev;
        d.file = file_;
        if (e) {
            d.line = e->line();
            d.step_id = e->id();
        }
        d.message = std::move(message);
        d.root_cause = root;
        r_.diagnostics.push_back(std::move(d));
    }
    // Every mapped entity's kernel id shares state_, so an entity referenced where another
    // kind stands (a hostile or broken file) is refused before its id is read as this kind's.
    void require_kind(const Entity& e, bool ok, const char* what) {
        if (!ok)
            throw MapError{ImportDiagnosticKind::wrong_entity_type,
                           ref_name(e) + " stands where " + what + " is expected"};
    }
    // The error of an entity that cannot be mapped because `failed` was not: it names the
    // first failure down the chain, so that one bad point reads as one problem.
    MapError follow_on(const Entity& failed, std::string message) const {
        const EntityId root = failure_root_[failed.index()];
        return MapError{ImportDiagnosticKind::invalid_geometry, std::move(message),
                        root != 0 ? root : failed.id()};
    }
    static std::string ref_name(const Entity& e) {
        return "#" + std::to_string(e.id()) + " " + std::string(e.type());
    }

    // ---- classification -------------------------------------------------------------
    K simple_kind(Symbol s) const { return s.index < kinds_.size() ? kinds_[s.index] : K::other; }
    K kind_of(const Entity& e) {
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

    // ---- parameter access ------------------------------------------------------------
    List params(const Entity& e, std::size_t min_count) {
        if (e.is_complex())
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           "complex instance where a simple one was expected"};
        List l = e.parameters();
        if (l.size() < min_count)
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           "expected at least " + std::to_string(min_count) +
                               " parameters, found " + std::to_string(l.size())};
        return l;
    }
    List partial_params(const Entity& e, std::string_view type, std::size_t min_count) {
        if (!e.is_complex()) {
            if (e.type() == type)
                return params(e, min_count);
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           "no " + std::string(type) + " in this instance"};
        }
        auto p = e.find_partial(type);
        if (!p)
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           "complex instance has no " + std::string(type) + " part"};
        if (p->parameters.size() < min_count)
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           std::string(type) + " needs " + std::to_string(min_count) +
                               " parameters, found " + std::to_string(p->parameters.size())};
        return p->parameters;
    }
    Entity deref(const Value& v, std::string_view what) {
        if (!v.is_reference())
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           std::string(what) + ": expected a reference, found " +
                               std::string(to_string(v.kind()))};
        auto e = v.referenced_entity();
        if (!e)
            throw MapError{
                ImportDiagnosticKind::dangling_reference,
                std::string(what) + ": #" + std::to_string(v.reference_id()) + " does not exist"};
        used_[e->index()] = 1;
        return *e;
    }
    static double number(const Value& v, std::string_view what) {
        Value x = v;
        if (x.is_typed())
            x = x.typed_value();
        if (!x.is_number())
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           std::string(what) + ": expected a number, found " +
                               std::string(to_string(x.kind()))};
        const double d = x.as_number();
        if (!std::isfinite(d))
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           std::string(what) + ": not finite"};
        return d;
    }
    static std::int64_t integer(const Value& v, std::string_view what) {
        if (!v.is_integer())
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           std::string(what) + ": expected an integer, found " +
                               std::string(to_string(v.kind()))};
        return v.as_integer();
    }
    static bool boolean(const Value& v, std::string_view what) {
        if (v.is_enumeration()) {
            if (auto l = v.as_logical()) {
                if (*l == Logical::true_value)
                    return true;
                if (*l == Logical::false_value)
                    return false;
            }
        }
        throw MapError{ImportDiagnosticKind::wrong_parameter,
                       std::string(what) + ": expected .T. or .F."};
    }
    static List list(const Value& v, std::string_view what) {
        if (!v.is_list())
            throw MapError{
                ImportDiagnosticKind::wrong_parameter,
                std::string(what) + ": expected a list, found " + std::string(to_string(v.kind()))};
        return v.as_list();
    }
    static std::string text(const Value& v) {
        return v.is_string() ? std::string(v.as_string()) : std::string();
    }
    void expect(const Entity& e, K k, std::string_view what) {
        if (kind_of(e) != k)
            throw MapError{ImportDiagnosticKind::wrong_entity_type,
                           std::string(what) + ": " + ref_name(e) + " cannot stand here"};
    }

    // Runs `f` for entity `e` with its error handling: a MapError or kernel exception is one
    // diagnostic at `e`, and the entity is marked failed. Returns false on failure.
    template <class F>
    bool guarded(const Entity& e, F&& f) {
        try {
            f();
            return true;
        } catch (const MapError& m) {
            diag(m.kind, Severity::error, e, m.message, m.root);
            failure_root_[e.index()] = m.root ? *m.root : e.id();
            return false;
        } catch (const GeometryError& g) {
            diag(g.kind() == GeometryErrorKind::invalid_knots ||
                         g.kind() == GeometryErrorKind::invalid_poles ||
                         g.kind() == GeometryErrorKind::invalid_weights ||
                         g.kind() == GeometryErrorKind::unsupported_degree
                     ? ImportDiagnosticKind::invalid_nurbs
                     : ImportDiagnosticKind::invalid_geometry,
                 Severity::error, e, g.what());
        } catch (const topology::TopologyError& te) {
            diag(ImportDiagnosticKind::invalid_geometry, Severity::error, e, te.what());
        } catch (const ValueKindError& ve) {
            diag(ImportDiagnosticKind::wrong_parameter, Severity::error, e, ve.what());
        } catch (const std::out_of_range& oe) {
            diag(ImportDiagnosticKind::wrong_parameter, Severity::error, e, oe.what());
        }
        failure_root_[e.index()] = e.id();
        return false;
    }

    // ---- units ---------------------------------------------------------------------
    Unit unit(const Entity& e, int depth);
    double measure(const Entity& mwu, UnitKind expected, int depth);
    void resolve_context(const Entity& ctx);

    // ---- geometry ------------------------------------------------------------------
    Point3 point(const Entity& e);
    Vector3 direction(const Entity& e);
    Frame frame(const Entity& e);
    Axis axis1(const Entity& e);
    CurveId curve(const Entity& e);
    Curve make_curve(const Entity& e);
    Curve make_bspline_curve(const Entity& e);
    SurfaceId surface(const Entity& e);
    Surface make_surface(const Entity& e);
    Surface make_bspline_surface(const Entity& e);
    // Coordinates, radii, distances and magnitudes beyond resolved_length_limit() cannot be
    // compared at the file's own tolerance (see import.hpp).
    double resolved_limit() const { return resolved_length_limit(r_.tolerance, r_.length_unit_m); }
    std::string beyond_limit(std::string_view what, double value) const {
        return std::string(what) + " " + shortest(value) + " lies beyond " +
               shortest(resolved_limit()) + ", where doubles no longer resolve the linear " +
               "tolerance " + shortest(r_.tolerance.linear());
    }
    double length(const Value& v, std::string_view what) {
        const double x = number(v, what) * scale_;
        if (!(std::abs(x) <= resolved_limit()))
            throw MapError{ImportDiagnosticKind::invalid_geometry, beyond_limit(what, x)};
        return x;
    }
    double angle(const Value& v, std::string_view what) { return number(v, what) * angle_; }

    // ---- topology ------------------------------------------------------------------
    VertexId vertex(const Entity& e);
    VertexId vertex_at_point(const Entity& point_entity);
    EdgeId edge(const Entity& e);
    std::optional<Interval> trimmed_range(const Entity& trimmed, const Curve& basis, bool& sense);
    double parameter_on(const Curve& c, const Point3& p);
    void face(const Entity& e, ShellId shell, bool flip);
    void repair_edge_directions(const Entity& loop, std::vector<Coedge>& coedges);
    void add_bound(const Entity& bound, FaceId f, bool flip, bool only_bound,
                   EntityIndex surface_entity);
    void attach_pcurves(topology::LoopId loop, EntityIndex surface_entity);
    std::optional<topology::PCurve> pcurve_2d(const Entity& c2d, const Surface& s,
                                              const Curve& c3d);
    std::pair<double, double> uv_scale(const Surface& s) const;
    double param_scale(const Curve& c) const {
        return std::holds_alternative<Circle>(c) || std::holds_alternative<Ellipse>(c) ? angle_
                                                                                       : 1.0;
    }
    ShellId shell(const Entity& e, SolidId solid, bool is_void, bool flip);
    SolidId solid(const Entity& e);
    std::vector<ShellId> shell_model(const Entity& e);

    // ---- structure -----------------------------------------------------------------
    void collect_structure();
    std::string product_name(const Entity& pds_or_pd);
    void count_placements();
    std::vector<std::size_t> build_assembly(const std::vector<std::size_t>& roots);
    void place(std::size_t group, const Transform& placement, std::string_view name, int depth,
               bool first_only);
    Transform transformation(const Entity& from_item, const Entity& to_item);
    std::size_t find(std::size_t g) {
        while (parent_[g] != g) {
            parent_[g] = parent_[parent_[g]];
            g = parent_[g];
        }
        return g;
    }

    void finish_report();

    const EntityTable& t_;
    std::string file_;
    const ImportOptions& options_;
    ImportResult& r_;
    std::vector<K> kinds_;
    std::vector<std::uint32_t> state_;    // per entity: kernel id / kFailed / kUnmapped
    std::vector<std::uint8_t> used_;      // per entity: read by the importer
    std::vector<EntityId> failure_root_;  // per entity: the first failure it failed by (0 none)
    std::set<std::tuple<int, EntityId, std::string>> reported_;  // diagnostics given
    std::vector<Point3> points_;  // mapped CARTESIAN_POINTs (state_ indexes these)

    double scale_ = 1.0;  // file length unit → model length unit
    double angle_ = 1.0;  // file angle unit → radians
    bool units_resolved_ = false;
    std::optional<double> context_length_m_, context_angle_rad_;

    std::vector<RepNode> reps_;
    std::vector<std::uint32_t> rep_of_entity_;  // entity index → reps_ index + 1 (0 none)
    std::vector<std::size_t> parent_;           // union-find over reps_
    std::vector<std::vector<Child>> children_;  // by group root
    std::vector<std::uint8_t> has_parent_;
    std::vector<std::uint8_t> product_rep_;  // by reps_ index: the shape of a product
    std::vector<std::string> group_name_;
    std::vector<std::vector<EntityIndex>> group_breps_;  // by group root
    std::vector<std::uint64_t> placements_;  // by group root: B-Reps placed by expanding it
    std::vector<std::uint8_t> expanded_;     // by group root, when placing first uses only
    bool too_deep_reported_ = false;
    std::map<std::uint32_t, SolidId> solid_defs_;    // entity index → solid (ordered)
    std::vector<std::uint8_t> brep_placed_;          // per entity index
    std::map<EntityIndex, VertexId> poly_vertices_;  // POLY_LOOP points → vertices
    std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeId> poly_edges_;  // facet edges
    std::vector<Coedge> coedge_buffer_;
    std::vector<EntityIndex> edge_geometry_;  // by edge index: its EDGE_CURVE's geometry
};

// ---------------------------------------------------------------------------------------
// Units
// ---------------------------------------------------------------------------------------

Unit Importer::unit(const Entity& e, int depth) {
    if (depth > kMaxNestingDepth)
        throw MapError{ImportDiagnosticKind::units, "unit conversion chain too deep (a cycle?)"};
    used_[e.index()] = 1;
    Unit u;
    auto has = [&](std::string_view type) {
        if (!e.is_complex())
            return e.type() == type;
        return e.find_partial(type).has_value();
    };
    if (has("LENGTH_UNIT"))
        u.kind = UnitKind::length;
    else if (has("PLANE_ANGLE_UNIT"))
        u.kind = UnitKind::angle;
    else if (has("SOLID_ANGLE_UNIT"))
        u.kind = UnitKind::solid_angle;
    else
        u.kind = UnitKind::other;
    if (has("SI_UNIT")) {
        const List p = partial_params(e, "SI_UNIT", 2);
        const double prefix = p[0].is_enumeration() ? si_prefix(p[0].as_enumeration()) : 1.0;
        if (!p[1].is_enumeration())
            throw MapError{ImportDiagnosticKind::units, "SI_UNIT name is not an enumeration"};
        const std::string_view name = p[1].as_enumeration();
        if (!is_si_unit_name(name))
            throw MapError{ImportDiagnosticKind::units,
                           "unknown SI unit name ." + std::string(name) + "."};
        // A unit declared a length (or plane angle) unit must be the metre (radian): a
        // .MILLI. prefix on another name is no millimetre.
        if ((u.kind == UnitKind::length && name != "METRE") ||
            (u.kind == UnitKind::angle && name != "RADIAN") ||
            (u.kind == UnitKind::solid_angle && name != "STERADIAN"))
            throw MapError{ImportDiagnosticKind::units, "a " + std::string(unit_kind_name(u.kind)) +
                                                            " unit named ." + std::string(name) +
                                                            "."};
        if (name == "METRE") {
            u.kind = UnitKind::length;
        } else if (name == "RADIAN") {
            u.kind = UnitKind::angle;
        } else if (name == "STERADIAN") {
            u.kind = UnitKind::solid_angle;
        }
        u.factor = prefix;
        u.name = std::string(name);
        return u;
    }
    if (has("CONVERSION_BASED_UNIT")) {
        const List p = partial_params(e, "CONVERSION_BASED_UNIT", 2);
        u.name = text(p[0]);
        const Entity m = deref(p[1], "conversion_factor");
        u.factor = measure(m, u.kind, depth + 1);
        if (!(u.factor > 0.0) || !std::isfinite(u.factor))
            throw MapError{ImportDiagnosticKind::units,
                           "conversion factor of unit '" + u.name + "' is not a positive number"};
        return u;
    }
    throw MapError{ImportDiagnosticKind::units,
                   "unit " + ref_name(e) + " is neither SI nor conversion based"};
}

double Importer::measure(const Entity& m, UnitKind expected, int depth) {
    used_[m.index()] = 1;
    List p = m.is_complex() ? partial_params(m, "MEASURE_WITH_UNIT", 2) : params(m, 2);
    const double value = number(p[0], "value_component");
    const Unit u = unit(deref(p[1], "unit_component"), depth + 1);
    if (expected != UnitKind::none && u.kind != expected && u.kind != UnitKind::other)
        throw MapError{ImportDiagnosticKind::units, "measure of the wrong unit kind"};
    return value * u.factor;
}

void Importer::resolve_context(const Entity& ctx) {
    used_[ctx.index()] = 1;
    if (!ctx.is_complex())
        return;
    std::optional<double> len, ang;
    bool unreadable = false;
    if (auto p = ctx.find_partial("GLOBAL_UNIT_ASSIGNED_CONTEXT"); p && !p->parameters.empty()) {
        for (const Value v : list(p->parameters[0], "units")) {
            unreadable |= !guarded(ctx, [&] {
                const Unit u = unit(deref(v, "unit"), 0);
                if (u.kind == UnitKind::length)
                    len = u.factor;
                else if (u.kind == UnitKind::angle)
                    ang = u.factor;
            });
        }
    }
    if (!units_resolved_) {
        units_resolved_ = true;
        const double file_m = len.value_or(1e-3);
        if (!len)
            diag(ImportDiagnosticKind::units, Severity::warning, ctx,
                 unreadable ? "its length unit could not be read (the error above); lengths "
                              "are taken as millimetres"
                            : "no LENGTH_UNIT in the representation context; assuming "
                              "millimetres");
        const double model_m = options_.target_length_unit_m.value_or(file_m);
        scale_ = file_m / model_m;
        r_.length_unit_m = model_m;
        r_.length_unit_name = length_unit_label(model_m);
        angle_ = ang.value_or(1.0);
        r_.file_angle_unit_rad = angle_;
        context_length_m_ = file_m;
        context_angle_rad_ = angle_;
        if (auto p = ctx.find_partial("GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT");
            p && !p->parameters.empty()) {
            for (const Value v : list(p->parameters[0], "uncertainty")) {
                guarded(ctx, [&] {
                    const Entity um = deref(v, "uncertainty");
                    if (kind_of(um) != K::uncertainty)
                        return;
                    const double metres = measure(um, UnitKind::length, 0);
                    if (!(metres > 0.0))
                        throw MapError{ImportDiagnosticKind::units, "uncertainty not positive"};
                    if (!r_.tolerance_from_file) {
                        r_.tolerance = r_.tolerance.with_linear(metres / model_m);
                        r_.tolerance_from_file = true;
                    }
                });
            }
        }
        return;
    }
    // Another context: warn when it disagrees (geometry is mapped with the first).
    constexpr double kRelative = 1e-9;  // unit factors agree exactly or differ by >= 10x
    if (len && context_length_m_ && std::abs(*len - *context_length_m_) > kRelative * *len)
        diag(ImportDiagnosticKind::units, Severity::warning, ctx,
             "representation context with a different length unit; geometry uses the first "
             "context's unit");
    if (ang && context_angle_rad_ && std::abs(*ang - *context_angle_rad_) > kRelative * *ang)
        diag(ImportDiagnosticKind::units, Severity::warning, ctx,
             "representation context with a different angle unit; geometry uses the first "
             "context's unit");
}

// ---------------------------------------------------------------------------------------
// Geometry
// ---------------------------------------------------------------------------------------

Point3 Importer::point(const Entity& e) {
    require_kind(e, kind_of(e) == K::cartesian_point, "a CARTESIAN_POINT");
    std::uint32_t& s = state_[e.index()];
    if (s < kInProgress)
        return points_[s];
    if (s == kFailed)
        throw follow_on(e, "uses failed point #" + std::to_string(e.id()));
    Point3 p = Point3::Zero();
    const bool ok = guarded(e, [&] {
        expect(e, K::cartesian_point, "point");
        const List c = list(params(e, 2)[1], "coordinates");
        if (c.empty() || c.size() > 3)
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           "a point needs 1 to 3 coordinates"};
        for (std::size_t i = 0; i < c.size(); ++i)
            p[static_cast<Eigen::Index>(i)] = number(c[i], "coordinate") * scale_;
        if (!(p.cwiseAbs().maxCoeff() <= resolved_limit()))
            throw MapError{ImportDiagnosticKind::invalid_geometry,
                           beyond_limit("coordinate", p.cwiseAbs().maxCoeff())};
    });
    if (!ok) {
        s = kFailed;
        throw follow_on(e, "uses failed point #" + std::to_string(e.id()));
    }
    s = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p);
    ++r_.brep_entities;
    return p;
}

Vector3 Importer::direction(const Entity& e) {
    used_[e.index()] = 1;
    expect(e, K::direction, "direction");
    const List c = list(params(e, 2)[1], "direction_ratios");
    if (c.empty() || c.size() > 3)
        throw MapError{ImportDiagnosticKind::wrong_parameter, "a direction needs 1 to 3 ratios"};
    Vector3 d = Vector3::Zero();
    for (std::size_t i = 0; i < c.size(); ++i)
        d[static_cast<Eigen::Index>(i)] = number(c[i], "direction ratio");
    const double n = d.norm();
    if (!(n > 0.0))
        throw MapError{ImportDiagnosticKind::invalid_geometry, "zero direction " + ref_name(e)};
    return d / n;
}

Frame Importer::frame(const Entity& e) {
    used_[e.index()] = 1;
    const K k = kind_of(e);
    if (k == K::axis2_placement_3d) {
        const List p = params(e, 4);
        const Point3 o = point(deref(p[1], "location"));
        const Vector3 z = p[2].is_omitted() ? Vector3::UnitZ() : direction(deref(p[2], "axis"));
        Vector3 x;
        if (p[3].is_omitted()) {
            // ISO 10303-42 first_proj_axis: (1, 0, 0) unless the axis is along it.
            const Tolerance tol;
            x = tol.parallel(z, Vector3::UnitX()) ? Vector3::UnitZ() : Vector3::UnitX();
        } else {
            x = direction(deref(p[3], "ref_direction"));
        }
        return Frame(o, z, x);
    }
    if (k == K::axis2_placement_2d) {
        const List p = params(e, 3);
        const Point3 o = point(deref(p[1], "location"));
        const Vector3 x =
            p[2].is_omitted() ? Vector3::UnitX() : direction(deref(p[2], "ref_direction"));
        return Frame(o, Vector3::UnitZ(), x);
    }
    throw MapError{ImportDiagnosticKind::wrong_entity_type,
                   "placement: " + ref_name(e) + " is not an AXIS2_PLACEMENT"};
}

Axis Importer::axis1(const Entity& e) {
    used_[e.index()] = 1;
    expect(e, K::axis1_placement, "axis");
    const List p = params(e, 3);
    const Point3 o = point(deref(p[1], "location"));
    const Vector3 d = p[2].is_omitted() ? Vector3::UnitZ() : direction(deref(p[2], "axis"));
    return Axis::make(o, d);
}

CurveId Importer::curve(const Entity& e) {
    const K ck = kind_of(e);
    require_kind(e, ck == K::other || (ck >= K::line && ck <= K::composite_curve), "a curve");
    std::uint32_t& s = state_[e.index()];
    if (s < kInProgress)
        return CurveId(s);
    if (s == kFailed || s == kInProgress)
        return CurveId();
    s = kInProgress;
    used_[e.index()] = 1;
    CurveId id;
    const bool ok = guarded(e, [&] {
        const K k = kind_of(e);
        if (k == K::surface_curve) {
            const List p = params(e, 2);
            const Entity c3e = deref(p[1], "curve_3d");
            const CurveId c3 = curve(c3e);
            if (!c3.valid())
                throw follow_on(c3e, "its 3D curve " + ref_name(c3e) + " failed");
            id = c3;
            // The associated p-curves are read for the record (their 2D geometry is not
            // attached yet: see the import note).
            if (p.size() > 2 && p[2].is_list()) {
                for (const Value v : p[2].as_list()) {
                    if (!v.is_reference())
                        continue;
                    auto pc = v.referenced_entity();
                    if (!pc)
                        continue;
                    used_[pc->index()] = 1;
                    // A p-curve must lie on a surface; one "on" a curve or a point is named
                    // (and never attached to a face).
                    if (kind_of(*pc) != K::pcurve || pc->is_complex() ||
                        pc->parameters().size() < 2 || !pc->parameters()[1].is_reference())
                        continue;
                    const auto basis = pc->parameters()[1].referenced_entity();
                    if (!basis)
                        continue;
                    const K bk = kind_of(*basis);
                    if (bk != K::other && (bk < K::plane || bk > K::rectangular_trimmed_surface))
                        diag(ImportDiagnosticKind::wrong_entity_type, Severity::warning, *pc,
                             "its basis surface " + ref_name(*basis) +
                                 " is not a surface; the p-curve is ignored");
                }
            }
            return;
        }
        if (k == K::trimmed_curve) {
            const List p = params(e, 6);
            const Entity be = deref(p[1], "basis_curve");
            id = curve(be);
            if (!id.valid())
                throw follow_on(be, "its basis curve " + ref_name(be) + " failed");
            return;
        }
        id = r_.model.add_curve(make_curve(e));
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        ++r_.brep_entities;
    });
    s = ok ? id.value() : kFailed;
    return ok ? id : CurveId();
}

Curve Importer::make_curve(const Entity& e) {
    const K k = kind_of(e);
    switch (k) {
        case K::line: {
            const List p = params(e, 3);
            const Point3 o = point(deref(p[1], "pnt"));
            const Entity ve = deref(p[2], "dir");
            expect(ve, K::vector, "dir");
            const List vp = params(ve, 3);
            const Vector3 d = direction(deref(vp[1], "orientation"));
            return Line(o, d * length(vp[2], "magnitude"));
        }
        case K::circle: {
            const List p = params(e, 3);
            return Circle(frame(deref(p[1], "position")), length(p[2], "radius"));
        }
        case K::ellipse: {
            const List p = params(e, 4);
            return Ellipse(frame(deref(p[1], "position")), length(p[2], "semi_axis_1"),
                           length(p[3], "semi_axis_2"));
        }
        case K::parabola: {
            const List p = params(e, 3);
            return Parabola(frame(deref(p[1], "position")), length(p[2], "focal_dist"));
        }
        case K::hyperbola: {
            const List p = params(e, 4);
            return Hyperbola(frame(deref(p[1], "position")), length(p[2], "semi_axis"),
                             length(p[3], "semi_imag_axis"));
        }
        case K::bspline_curve:
            return make_bspline_curve(e);
        case K::polyline: {
            const List pts = list(params(e, 2)[1], "points");
            if (pts.size() < 2)
                throw MapError{ImportDiagnosticKind::invalid_geometry, "a polyline needs 2 points"};
            std::vector<Point3> poles;
            poles.reserve(pts.size());
            for (const Value v : pts)
                poles.push_back(point(deref(v, "point")));
            // ISO 10303-42: segment i is parametrised over [i - 1, i].
            std::vector<double> kn;
            kn.reserve(poles.size() + 2);
            kn.push_back(0.0);
            for (std::size_t i = 0; i < poles.size(); ++i)
                kn.push_back(static_cast<double>(i));
            kn.push_back(static_cast<double>(poles.size() - 1));
            return BSplineCurve(1, std::move(kn), std::move(poles));
        }
        case K::composite_curve:
            throw MapError{ImportDiagnosticKind::unsupported_entity,
                           "COMPOSITE_CURVE as edge geometry is not supported"};
        default:
            break;
    }
    throw MapError{e.is_complex() || kind_of(e) != K::other
                       ? ImportDiagnosticKind::wrong_entity_type
                       : ImportDiagnosticKind::unsupported_entity,
                   "curve: " + ref_name(e) + " is not a supported curve"};
}

namespace {
// Knots of the B-spline forms whose knot vector is implied (ISO 10303-42 4.3.6-4.3.8).
std::vector<double> implied_knots(std::string_view form, int degree, std::size_t poles) {
    const auto n = static_cast<long>(poles) - 1;
    std::vector<double> k;
    if (form == "BEZIER") {
        k.assign(static_cast<std::size_t>(degree + 1), 0.0);
        k.insert(k.end(), static_cast<std::size_t>(degree + 1), 1.0);
    } else if (form == "UNIFORM") {
        for (long i = -degree; i <= n + 1; ++i)
            k.push_back(static_cast<double>(i));
    } else {  // QUASI_UNIFORM
        k.assign(static_cast<std::size_t>(degree + 1), 0.0);
        for (long i = 1; i <= n - degree; ++i)
            k.push_back(static_cast<double>(i));
        k.insert(k.end(), static_cast<std::size_t>(degree + 1),
                 static_cast<double>(n - degree + 1));
    }
    return k;
}

std::string_view bspline_form(const Entity& e, std::string_view simple_knots,
                              std::string_view bezier, std::string_view uniform,
                              std::string_view quasi) {
    auto is = [&](std::string_view type) {
        return e.is_complex() ? e.find_partial(type).has_value() : e.type() == type;
    };
    if (is(simple_knots))
        return "KNOTS";
    if (is(bezier))
        return "BEZIER";
    if (is(uniform))
        return "UNIFORM";
    if (is(quasi))
        return "QUASI_UNIFORM";
    return {};
}
}  // namespace

Curve Importer::make_bspline_curve(const Entity& e) {
    const std::string_view form = bspline_form(e, "B_SPLINE_CURVE_WITH_KNOTS", "BEZIER_CURVE",
                                               "UNIFORM_CURVE", "QUASI_UNIFORM_CURVE");
    if (form.empty())
        throw MapError{ImportDiagnosticKind::unsupported_entity,
                       "B-spline curve without a knot form"};
    // Simple: (name, degree, poles, form, closed, self_intersect, [mults, knots, spec]).
    // Complex: B_SPLINE_CURVE(degree, poles, form, closed, si) + the form's partial.
    List base;
    std::size_t o = 0;
    if (e.is_complex()) {
        base = partial_params(e, "B_SPLINE_CURVE", 5);
    } else {
        base = params(e, form == "KNOTS" ? 9 : 6);
        o = 1;
    }
    const std::int64_t degree = integer(base[o], "degree");
    if (degree < 1 || degree > kMaxBSplineDegree)
        throw MapError{ImportDiagnosticKind::invalid_nurbs,
                       "degree " + std::to_string(degree) + " out of range"};
    const List cps = list(base[o + 1], "control_points_list");
    std::vector<Point3> poles;
    poles.reserve(cps.size());
    for (const Value v : cps)
        poles.push_back(point(deref(v, "control point")));
    std::vector<double> kn;
    if (form == "KNOTS") {
        const List kp = e.is_complex() ? partial_params(e, "B_SPLINE_CURVE_WITH_KNOTS", 2) : base;
        const std::size_t ko = e.is_complex() ? 0 : 6;
        const List ml = list(kp[ko], "knot_multiplicities");
        const List kl = list(kp[ko + 1], "knots");
        if (ml.size() != kl.size())
            throw MapError{ImportDiagnosticKind::invalid_nurbs,
                           std::to_string(ml.size()) + " multiplicities for " +
                               std::to_string(kl.size()) + " knots"};
        std::vector<double> values;
        std::vector<int> mults;
        for (std::size_t i = 0; i < kl.size(); ++i) {
            values.push_back(number(kl[i], "knot"));
            const std::int64_t m = integer(ml[i], "multiplicity");
            if (m < 1 || m > degree + 1)
                throw MapError{ImportDiagnosticKind::invalid_nurbs,
                               "knot multiplicity " + std::to_string(m) + " out of range"};
            mults.push_back(static_cast<int>(m));
        }
        kn = knots::expand(values, mults);
    } else {
        kn = implied_knots(form, static_cast<int>(degree), poles.size());
    }
    std::vector<double> weights;
    if (e.is_complex() && e.find_partial("RATIONAL_B_SPLINE_CURVE")) {
        const List w = list(partial_params(e, "RATIONAL_B_SPLINE_CURVE", 1)[0], "weights_data");
        for (const Value v : w)
            weights.push_back(number(v, "weight"));
    }
    const auto problems =
        topology::check_bspline_curve_data(static_cast<int>(degree), kn, poles.size(), weights);
    if (!problems.empty())
        throw MapError{ImportDiagnosticKind::invalid_nurbs, problems.front().message};
    return BSplineCurve(static_cast<int>(degree), std::move(kn), std::move(poles),
                        std::move(weights));
}

SurfaceId Importer::surface(const Entity& e) {
    const K sk = kind_of(e);
    require_kind(e, sk == K::other || (sk >= K::plane && sk <= K::rectangular_trimmed_surface),
                 "a surface");
    std::uint32_t& s = state_[e.index()];
    if (s < kInProgress)
        return SurfaceId(s);
    if (s == kFailed || s == kInProgress)
        return SurfaceId();
    s = kInProgress;
    used_[e.index()] = 1;
    SurfaceId id;
    const bool ok = guarded(e, [&] {
        if (kind_of(e) == K::rectangular_trimmed_surface) {
            // The face's loops bound it; the trim box is implied by them.
            const Entity be = deref(params(e, 2)[1], "basis_surface");
            id = surface(be);
            if (!id.valid())
                throw follow_on(be, "its basis surface " + ref_name(be) + " failed");
            return;
        }
        id = r_.model.add_surface(make_surface(e));
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        ++r_.brep_entities;
    });
    s = ok ? id.value() : kFailed;
    return ok ? id : SurfaceId();
}

Surface Importer::make_surface(const Entity& e) {
    switch (kind_of(e)) {
        case K::plane:
            return Plane(frame(deref(params(e, 2)[1], "position")));
        case K::cylindrical_surface: {
            const List p = params(e, 3);
            return CylindricalSurface(frame(deref(p[1], "position")), length(p[2], "radius"));
        }
        case K::conical_surface: {
            const List p = params(e, 4);
            return ConicalSurface(frame(deref(p[1], "position")), length(p[2], "radius"),
                                  angle(p[3], "semi_angle"));
        }
        case K::spherical_surface: {
            const List p = params(e, 3);
            return SphericalSurface(frame(deref(p[1], "position")), length(p[2], "radius"));
        }
        case K::toroidal_surface:
        case K::degenerate_toroidal_surface: {
            const List p = params(e, 4);
            const double major = length(p[2], "major_radius");
            const double minor = length(p[3], "minor_radius");
            // A tube wider than its distance from the axis passes through itself (a spindle
            // torus); STEP writes it as a DEGENERATE_TOROIDAL_SURFACE, whose faces keep to
            // one side. One that just reaches the axis (a horn torus: a wire bent round a
            // point) is regular but there, like a sphere's pole.
            const bool degenerate = kind_of(e) == K::degenerate_toroidal_surface;
            const double lin = r_.tolerance.linear();
            if (!degenerate && minor - major > lin)
                diag(ImportDiagnosticKind::invalid_geometry, Severity::warning, e,
                     "torus minor radius " + shortest(minor) + " exceeds its major radius " +
                         shortest(major) +
                         ": the surface passes through itself (a DEGENERATE_TOROIDAL_SURFACE "
                         "is the entity for that)");
            else if (degenerate && !(minor - major > lin))
                diag(ImportDiagnosticKind::invalid_geometry, Severity::warning, e,
                     "degenerate torus minor radius " + shortest(minor) +
                         " does not exceed its major radius " + shortest(major) +
                         " (a TOROIDAL_SURFACE is the entity for that)");
            return ToroidalSurface(frame(deref(p[1], "position")), major, minor);
        }
        case K::bspline_surface:
            return make_bspline_surface(e);
        case K::surface_of_revolution: {
            const List p = params(e, 3);
            const Entity ce = deref(p[1], "swept_curve");
            const CurveId c = curve(ce);
            if (!c.valid())
                throw follow_on(ce, "its swept curve " + ref_name(ce) + " failed");
            return SurfaceOfRevolution(r_.model.curve(c), axis1(deref(p[2], "axis_position")));
        }
        case K::surface_of_linear_extrusion: {
            const List p = params(e, 3);
            const Entity ce = deref(p[1], "swept_curve");
            const CurveId c = curve(ce);
            if (!c.valid())
                throw follow_on(ce, "its swept curve " + ref_name(ce) + " failed");
            const Entity ve = deref(p[2], "extrusion_axis");
            expect(ve, K::vector, "extrusion_axis");
            const List vp = params(ve, 3);
            const Vector3 d = direction(deref(vp[1], "orientation"));
            return SurfaceOfExtrusion(r_.model.curve(c), d * length(vp[2], "magnitude"));
        }
        case K::offset_surface: {
            const List p = params(e, 3);
            const Entity be = deref(p[1], "basis_surface");
            const SurfaceId b = surface(be);
            if (!b.valid())
                throw follow_on(be, "its basis surface " + ref_name(be) + " failed");
            return offset(r_.model.surface(b), length(p[2], "distance"));
        }
        default:
            break;
    }
    throw MapError{ImportDiagnosticKind::unsupported_entity,
                   "surface: " + ref_name(e) + " is not a supported surface"};
}

Surface Importer::make_bspline_surface(const Entity& e) {
    const std::string_view form = bspline_form(e, "B_SPLINE_SURFACE_WITH_KNOTS", "BEZIER_SURFACE",
                                               "UNIFORM_SURFACE", "QUASI_UNIFORM_SURFACE");
    if (form.empty())
        throw MapError{ImportDiagnosticKind::unsupported_entity,
                       "B-spline surface without a knot form"};
    List base;
    std::size_t o = 0;
    if (e.is_complex()) {
        base = partial_params(e, "B_SPLINE_SURFACE", 7);
    } else {
        base = params(e, form == "KNOTS" ? 13 : 8);
        o = 1;
    }
    const std::int64_t ud = integer(base[o], "u_degree");
    const std::int64_t vd = integer(base[o + 1], "v_degree");
    if (ud < 1 || ud > kMaxBSplineDegree || vd < 1 || vd > kMaxBSplineDegree)
        throw MapError{ImportDiagnosticKind::invalid_nurbs, "degree out of range"};
    const List rows = list(base[o + 2], "control_points_list");
    const std::size_t nu = rows.size();
    std::size_t nv = 0;
    std::vector<Point3> poles;
    for (const Value row : rows) {
        const List r = list(row, "control point row");
        if (nv == 0)
            nv = r.size();
        if (r.size() != nv || nv == 0)
            throw MapError{ImportDiagnosticKind::invalid_nurbs,
                           "control point rows of unequal length"};
        for (const Value v : r)
            poles.push_back(point(deref(v, "control point")));
    }
    std::vector<double> uk, vk;
    if (form == "KNOTS") {
        const List kp = e.is_complex() ? partial_params(e, "B_SPLINE_SURFACE_WITH_KNOTS", 4) : base;
        const std::size_t ko = e.is_complex() ? 0 : 8;
        auto expand_one = [&](const Value& mv, const Value& kv, std::int64_t deg) {
            const List ml = list(mv, "multiplicities");
            const List kl = list(kv, "knots");
            if (ml.size() != kl.size())
                throw MapError{ImportDiagnosticKind::invalid_nurbs,
                               "multiplicity and knot counts differ"};
            std::vector<double> values;
            std::vector<int> mults;
            for (std::size_t i = 0; i < kl.size(); ++i) {
                values.push_back(number(kl[i], "knot"));
                const std::int64_t m = integer(ml[i], "multiplicity");
                if (m < 1 || m > deg + 1)
                    throw MapError{ImportDiagnosticKind::invalid_nurbs,
                                   "knot multiplicity out of range"};
                mults.push_back(static_cast<int>(m));
            }
            return knots::expand(values, mults);
        };
        uk = expand_one(kp[ko], kp[ko + 2], ud);
        vk = expand_one(kp[ko + 1], kp[ko + 3], vd);
    } else {
        uk = implied_knots(form, static_cast<int>(ud), nu);
        vk = implied_knots(form, static_cast<int>(vd), nv);
    }
    std::vector<double> weights;
    if (e.is_complex() && e.find_partial("RATIONAL_B_SPLINE_SURFACE")) {
        const List w = list(partial_params(e, "RATIONAL_B_SPLINE_SURFACE", 1)[0], "weights_data");
        if (w.size() != nu)
            throw MapError{ImportDiagnosticKind::invalid_nurbs,
                           "weight rows differ from pole rows"};
        for (const Value row : w) {
            const List r = list(row, "weight row");
            if (r.size() != nv)
                throw MapError{ImportDiagnosticKind::invalid_nurbs,
                               "weight row of the wrong length"};
            for (const Value v : r)
                weights.push_back(number(v, "weight"));
        }
    }
    const auto problems = topology::check_bspline_surface_data(
        static_cast<int>(ud), static_cast<int>(vd), uk, vk, nu, nv, weights);
    if (!problems.empty())
        throw MapError{ImportDiagnosticKind::invalid_nurbs, problems.front().message};
    return BSplineSurface(static_cast<int>(ud), static_cast<int>(vd), std::move(uk), std::move(vk),
                          static_cast<int>(nu), static_cast<int>(nv), std::move(poles),
                          std::move(weights));
}

// ---------------------------------------------------------------------------------------
// Topology
// ---------------------------------------------------------------------------------------

VertexId Importer::vertex(const Entity& e) {
    require_kind(e, kind_of(e) == K::vertex_point, "a VERTEX_POINT");
    std::uint32_t& s = state_[e.index()];
    if (s < kInProgress)
        return VertexId(s);
    if (s == kFailed)
        return VertexId();
    used_[e.index()] = 1;
    VertexId id;
    const bool ok = guarded(e, [&] {
        expect(e, K::vertex_point, "vertex");
        id = r_.model.add_vertex(point(deref(params(e, 2)[1], "vertex_geometry")));
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        ++r_.brep_entities;
    });
    s = ok ? id.value() : kFailed;
    return ok ? id : VertexId();
}

double Importer::parameter_on(const Curve& c, const Point3& p) {
    const Tolerance& tol = r_.tolerance;
    return std::visit(
        [&](const auto& g) -> double {
            using G = std::decay_t<decltype(g)>;
            if constexpr (std::is_same_v<G, Line> || std::is_same_v<G, Circle>) {
                return g.parameter_of(p);
            } else if constexpr (std::is_same_v<G, Ellipse>) {
                const Vector3 l = g.frame().to_local(p);
                double t = std::atan2(l.y() / g.semi_axis_2(), l.x() / g.semi_axis_1());
                if (t < 0.0)
                    t += 2.0 * std::numbers::pi;
                return t;
            } else if constexpr (std::is_same_v<G, Parabola>) {
                return g.frame().to_local(p).y() / (2.0 * g.focal_distance());
            } else if constexpr (std::is_same_v<G, Hyperbola>) {
                return std::asinh(g.frame().to_local(p).y() / g.semi_imag_axis());
            } else {
                // Vertices usually sit on the spline's ends: take the nearer end when it is
                // within tolerance (a short edge can have both ends within it).
                const Interval d = g.range();
                const Point3 a = g.point(d.lo), b = g.point(d.hi);
                const bool lo_nearer = (a - p).squaredNorm() <= (b - p).squaredNorm();
                if (tol.same_point(lo_nearer ? a : b, p))
                    return lo_nearer ? d.lo : d.hi;
                return project(c, p, tol).parameter;
            }
        },
        c);
}

std::optional<Interval> Importer::trimmed_range(const Entity& tc, const Curve& basis, bool& sense) {
    // TRIMMED_CURVE(name, basis, trim_1, trim_2, sense_agreement, master_representation):
    // each trim is a set of a CARTESIAN_POINT and/or a PARAMETER_VALUE; parameters of conics
    // are angles in the file's angle unit.
    const List p = params(tc, 6);
    sense = boolean(p[4], "sense_agreement");
    const bool conic =
        std::holds_alternative<Circle>(basis) || std::holds_alternative<Ellipse>(basis);
    const bool lengthy = std::holds_alternative<Line>(basis);
    auto trim = [&](const Value& v) -> std::optional<double> {
        std::optional<double> from_point;
        for (const Value x : list(v, "trim")) {
            if (x.is_typed() && x.typed_name() == "PARAMETER_VALUE") {
                double t = number(x, "parameter");
                if (conic)
                    t *= angle_;
                else if (lengthy)
                    t *= scale_;
                return t;
            }
            if (x.is_reference())
                from_point = parameter_on(basis, point(deref(x, "trim point")));
        }
        return from_point;
    };
    const auto t1 = trim(p[2]);
    const auto t2 = trim(p[3]);
    if (!t1 || !t2)
        return std::nullopt;
    double lo = sense ? *t1 : *t2;
    double hi = sense ? *t2 : *t1;
    if (is_periodic(basis)) {
        const double per = period(basis);
        while (hi <= lo)
            hi += per;
    }
    if (!(lo < hi))
        return std::nullopt;
    return Interval{lo, hi};
}

EdgeId Importer::edge(const Entity& e) {
    require_kind(e, kind_of(e) == K::edge_curve, "an EDGE_CURVE");
    std::uint32_t& s = state_[e.index()];
    if (s < kInProgress)
        return EdgeId(s);
    if (s == kFailed)
        return EdgeId();
    used_[e.index()] = 1;
    EdgeId id;
    const bool ok = guarded(e, [&] {
        expect(e, K::edge_curve, "edge");
        const List p = params(e, 5);
        const Entity ve1 = deref(p[1], "edge_start");
        const Entity ve2 = deref(p[2], "edge_end");
        const VertexId v1 = vertex(ve1);
        const VertexId v2 = vertex(ve2);
        if (!v1.valid() || !v2.valid()) {
            const Entity& bad = v1.valid() ? ve2 : ve1;
            throw follow_on(bad, "its end vertex " + ref_name(bad) + " failed");
        }
        const Entity ge = deref(p[3], "edge_geometry");
        const bool same_sense = boolean(p[4], "same_sense");
        const CurveId c = curve(ge);
        if (!c.valid())
            throw follow_on(ge, "its curve " + ref_name(ge) + " failed");
        const Curve& cv = r_.model.curve(c);
        const Point3 p1 = r_.model.vertex(v1).point;
        const Point3 p2 = r_.model.vertex(v2).point;
        // The edge runs v1 → v2: along the curve (lo → hi) when same_sense.
        double t1 = parameter_on(cv, p1);
        double t2 = parameter_on(cv, p2);
        // A vertex far off its edge's curve leaves the edge's extent unknown: its range,
        // found from the vertex, would run anywhere. Exporters' vertices sit within tens of
        // tolerances of their curves; a thousand is no such slack.
        for (const auto& [vp, t, ve] : {std::tuple{p1, t1, ve1}, std::tuple{p2, t2, ve2}}) {
            const double off = (brepscope::point(cv, t) - vp).norm();
            if (!(off <= kMaxVertexOffCurveFactor * r_.tolerance.linear()))
                throw MapError{ImportDiagnosticKind::invalid_geometry,
                               "its vertex " + ref_name(ve) + " lies " + shortest(off) +
                                   " off its curve " + ref_name(ge) +
                                   ", more than 1000 times the linear tolerance; edge dropped"};
        }
        if (kind_of(ge) == K::trimmed_curve) {
            bool sense = true;
            if (auto tr = trimmed_range(ge, cv, sense)) {
                // Use the trims when they agree with the vertices (they carry the exact
                // parameters; a degree file's angles come out in radians).
                const bool fwd = (sense == same_sense);
                const double a = fwd ? tr->lo : tr->hi, b = fwd ? tr->hi : tr->lo;
                if (r_.tolerance.same_point(brepscope::point(cv, a), p1) &&
                    r_.tolerance.same_point(brepscope::point(cv, b), p2)) {
                    t1 = a;
                    t2 = b;
                }
            }
        }
        double lo = same_sense ? t1 : t2;
        double hi = same_sense ? t2 : t1;
        if (is_periodic(cv)) {
            const double per = period(cv);
            if (v1 == v2 || ve1.index() == ve2.index()) {
                hi = lo + per;
            } else {
                while (hi <= lo)
                    hi += per;
                while (hi - lo > per)
                    hi -= per;
            }
        } else if (v1 == v2 && !(lo < hi)) {
            const Interval d = range(cv);  // a closed B-spline edge runs over the whole curve
            lo = d.lo;
            hi = d.hi;
        } else if (v1 != v2 && r_.tolerance.same_parameter(lo, hi)) {
            // Two vertices within tolerance of one curve end (an edge shorter than the
            // tolerance on a spline's last sliver of span) snapped to the same parameter:
            // project both finely to tell their order.
            const Tolerance fine = r_.tolerance.with_linear(r_.tolerance.linear() * 1e-6);
            const double f1 = project(cv, p1, fine).parameter;
            const double f2 = project(cv, p2, fine).parameter;
            lo = same_sense ? f1 : f2;
            hi = same_sense ? f2 : f1;
        }
        CurveId edge_curve = c;
        if (!(lo < hi) && v1 != v2) {
            // A closed B-spline written in its unclamped, non-periodic form (its ends meet):
            // an edge across the closure runs from near the end on over the start. Give it
            // the curve's periodic reading, whose parameter wraps.
            if (const auto* b = std::get_if<BSplineCurve>(&cv)) {
                const Interval d = b->range();
                if (!b->is_periodic() && r_.tolerance.same_point(b->point(d.lo), b->point(d.hi))) {
                    BSplineCurve wrapped(b->degree(), b->knots(), b->poles(), b->weights(), true);
                    hi += wrapped.period();
                    edge_curve = r_.model.add_curve(std::move(wrapped));
                }
            }
        }
        if (!(lo < hi)) {
            diag(
                ImportDiagnosticKind::invalid_geometry, Severity::warning, e,
                "edge runs against its curve's parameter (same_sense disagrees with the vertices); "
                "range reordered");
            std::swap(lo, hi);
        }
        if (!(lo < hi) || !Interval{lo, hi}.is_bounded())
            throw MapError{ImportDiagnosticKind::invalid_geometry,
                           "edge has an empty parameter range"};
        id = r_.model.add_edge(v1, v2, edge_curve, {lo, hi}, same_sense);
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        if (edge_geometry_.size() <= id.index())
            edge_geometry_.resize(id.index() + 1, kNoGeometry);
        edge_geometry_[id.index()] = ge.index();
        ++r_.brep_entities;
    });
    s = ok ? id.value() : kFailed;
    return ok ? id : EdgeId();
}

// Writers occasionally flag an ORIENTED_EDGE against its loop (a half circle written with
// .T. where the chain needs .F.), so the loop does not run end to start. When the loop as
// written is broken and exactly one choice of directions (keeping the file's wherever both
// connect, as for a closed edge) makes it a cycle, those directions are taken and the
// reversed uses are named in a warning; a loop that no choice mends is left as written.
void Importer::repair_edge_directions(const Entity& loop, std::vector<Coedge>& coedges) {
    const topology::Model& m = r_.model;
    auto start = [&](const Coedge& c) {
        return c.forward ? m.edge(c.edge).start : m.edge(c.edge).end;
    };
    auto end = [&](const Coedge& c) {
        return c.forward ? m.edge(c.edge).end : m.edge(c.edge).start;
    };
    const std::size_t n = coedges.size();
    bool connected = true;
    for (std::size_t i = 0; i < n && connected; ++i)
        connected = end(coedges[i]) == start(coedges[(i + 1) % n]);
    if (connected)
        return;
    std::optional<std::vector<Coedge>> mended;
    for (const bool flip_first : {false, true}) {
        std::vector<Coedge> c = coedges;
        if (flip_first)
            c[0].forward = !c[0].forward;
        bool ok = true;
        for (std::size_t i = 1; i < n && ok; ++i) {
            if (start(c[i]) != end(c[i - 1])) {
                c[i].forward = !c[i].forward;
                ok = start(c[i]) == end(c[i - 1]);
            }
        }
        if (!ok || end(c[n - 1]) != start(c[0]))
            continue;
        if (mended)
            return;  // two ways to mend it: the file does not say which
        mended = std::move(c);
    }
    if (!mended)
        return;
    std::string which;
    for (std::size_t i = 0; i < n; ++i) {
        if ((*mended)[i].forward != coedges[i].forward) {
            const auto id = m.source_id(topology::ref((*mended)[i].edge));
            which += std::string(which.empty() ? "" : ", ") + "#" +
                     (id ? std::to_string(*id) : std::string("?"));
        }
    }
    diag(ImportDiagnosticKind::invalid_geometry, Severity::warning, loop,
         "loop does not run end to start as written; the uses of EDGE_CURVE " + which +
             " reversed to close it");
    coedges = std::move(*mended);
}

VertexId Importer::vertex_at_point(const Entity& pe) {
    // POLY_LOOP vertices: one per CARTESIAN_POINT (shared by the facets that use it). The
    // point itself is cached in points_; the vertex is kept in a separate map.
    (void)point(pe);
    const auto it = poly_vertices_.find(pe.index());
    if (it != poly_vertices_.end())
        return it->second;
    const VertexId v = r_.model.add_vertex(point(pe));
    r_.model.set_source_id(topology::ref(v), static_cast<std::int64_t>(pe.id()));
    poly_vertices_.emplace(pe.index(), v);
    return v;
}

void Importer::add_bound(const Entity& bound, FaceId f, bool flip, bool only_bound,
                         EntityIndex surface_entity) {
    used_[bound.index()] = 1;
    const K bk = kind_of(bound);
    if (bk != K::face_bound && bk != K::face_outer_bound)
        throw MapError{ImportDiagnosticKind::wrong_entity_type,
                       "bound: " + ref_name(bound) + " is not a FACE_BOUND"};
    const List bp = params(bound, 3);
    const Entity le = deref(bp[1], "bound");
    const bool orientation = boolean(bp[2], "orientation") != flip;
    const bool outer = bk == K::face_outer_bound || only_bound;
    used_[le.index()] = 1;
    ++r_.brep_entities;
    const K lk = kind_of(le);
    if (lk == K::vertex_loop) {
        const Entity ve = deref(params(le, 2)[1], "loop_vertex");
        const VertexId v = vertex(ve);
        if (!v.valid())
            throw follow_on(ve, "its vertex " + ref_name(ve) + " failed");
        const auto l = r_.model.add_vertex_loop(f, v, outer);
        r_.model.set_source_id(topology::ref(l), static_cast<std::int64_t>(le.id()));
        return;
    }
    std::vector<Coedge>& coedges = coedge_buffer_;
    coedges.clear();
    if (lk == K::edge_loop) {
        for (const Value v : list(params(le, 2)[1], "edge_list")) {
            Entity oe = deref(v, "oriented edge");
            if (kind_of(oe) != K::oriented_edge) {
                diag(ImportDiagnosticKind::wrong_entity_type, Severity::error, le,
                     "edge_list member " + ref_name(oe) + " is not an ORIENTED_EDGE; skipped");
                continue;
            }
            EdgeId ed;
            bool fwd = true;
            guarded(oe, [&] {
                const List op = params(oe, 5);
                ed = edge(deref(op[3], "edge_element"));
                fwd = boolean(op[4], "orientation");
                ++r_.brep_entities;
            });
            if (ed.valid())
                coedges.push_back({ed, fwd, {}});
        }
    } else if (lk == K::poly_loop) {
        const List pts = list(params(le, 2)[1], "polygon");
        std::vector<VertexId> vs;
        for (const Value v : pts)
            vs.push_back(vertex_at_point(deref(v, "polygon point")));
        for (std::size_t i = 0; i < vs.size(); ++i) {
            const VertexId a = vs[i], b = vs[(i + 1) % vs.size()];
            if (a == b)
                continue;
            const std::pair<std::uint32_t, std::uint32_t> key =
                a.value() < b.value() ? std::pair{a.value(), b.value()}
                                      : std::pair{b.value(), a.value()};
            auto it = poly_edges_.find(key);
            EdgeId ed;
            if (it == poly_edges_.end()) {
                const Point3 pa = r_.model.vertex(a).point, pb = r_.model.vertex(b).point;
                const VertexId s0 = VertexId(key.first), s1 = VertexId(key.second);
                const Point3 q0 = r_.model.vertex(s0).point, q1 = r_.model.vertex(s1).point;
                (void)pa;
                (void)pb;
                const CurveId c = r_.model.add_curve(Line(q0, q1 - q0));
                ed = r_.model.add_edge(s0, s1, c, {0.0, 1.0}, true);
                r_.model.set_source_id(topology::ref(ed), static_cast<std::int64_t>(le.id()));
                poly_edges_.emplace(key, ed);
            } else {
                ed = it->second;
            }
            coedges.push_back({ed, a.value() == key.first, {}});
        }
    } else {
        throw MapError{ImportDiagnosticKind::unsupported_entity,
                       "loop " + ref_name(le) + " is not supported"};
    }
    if (coedges.empty()) {
        diag(ImportDiagnosticKind::invalid_geometry, Severity::error, le,
             "loop has no usable edges; dropped");
        return;
    }
    if (lk == K::edge_loop) {
        repair_edge_directions(le, coedges);
    }
    if (!orientation) {
        std::reverse(coedges.begin(), coedges.end());
        for (Coedge& c : coedges)
            c.forward = !c.forward;
    }
    const auto l = r_.model.add_loop(f, coedges, outer);
    r_.model.set_source_id(topology::ref(l), static_cast<std::int64_t>(le.id()));
    if (options_.attach_pcurves && lk == K::edge_loop)
        attach_pcurves(l, surface_entity);
}

// ---------------------------------------------------------------------------------------
// P-curves (ImportOptions::attach_pcurves)
// ---------------------------------------------------------------------------------------

std::pair<double, double> Importer::uv_scale(const Surface& s) const {
    // Factors from the file's (u, v) to the kernel's: angles to radians, lengths to the model
    // unit, B-spline parameters unchanged; a swept surface's u is its curve's parameter.
    return std::visit(
        [&](const auto& g) -> std::pair<double, double> {
            using G = std::decay_t<decltype(g)>;
            if constexpr (std::is_same_v<G, Plane>)
                return {scale_, scale_};
            else if constexpr (std::is_same_v<G, CylindricalSurface> ||
                               std::is_same_v<G, ConicalSurface>)
                return {angle_, scale_};
            else if constexpr (std::is_same_v<G, SphericalSurface> ||
                               std::is_same_v<G, ToroidalSurface>)
                return {angle_, angle_};
            else if constexpr (std::is_same_v<G, BSplineSurface>)
                return {1.0, 1.0};
            else if constexpr (std::is_same_v<G, SurfaceOfRevolution>)
                return {param_scale(g.swept_curve()), angle_};
            else if constexpr (std::is_same_v<G, SurfaceOfExtrusion>)
                return {param_scale(g.swept_curve()), scale_};
            else
                return uv_scale(basis(g));
        },
        s);
}

std::optional<topology::PCurve> Importer::pcurve_2d(const Entity& c2d, const Surface& s,
                                                    const Curve& c3d) {
    // The kernel evaluates p-curves at the edge's 3D parameter t; the file at its own, t_f,
    // with t = ps * t_f (conic parameters are angles in the file's unit).
    const std::pair<double, double> scale = uv_scale(s);
    const double su = scale.first, sv = scale.second;
    const double ps = param_scale(c3d);
    auto raw2 = [&](const Entity& e, K k) {
        expect(e, k, "2D point or direction");
        const List c = list(params(e, 2)[1], "coordinates");
        if (c.size() != 2)
            throw MapError{ImportDiagnosticKind::wrong_parameter,
                           "a 2D p-curve point needs 2 coordinates"};
        return Vector2(number(c[0], "u"), number(c[1], "v"));
    };
    auto uv = [&](const Vector2& p) { return Vector2(p.x() * su, p.y() * sv); };
    const K k = kind_of(c2d);
    if (k == K::line) {
        const List p = params(c2d, 3);
        const Vector2 o = raw2(deref(p[1], "pnt"), K::cartesian_point);
        const Entity ve = deref(p[2], "dir");
        expect(ve, K::vector, "dir");
        const List vp = params(ve, 3);
        const Vector2 d = raw2(deref(vp[1], "orientation"), K::direction).normalized() *
                          number(vp[2], "magnitude");
        return topology::PLine{uv(o), uv(d) / ps};
    }
    if (k == K::circle || k == K::ellipse) {
        // A 2D conic's own parameter is an angle in the file's unit: in radians it is
        // t * angle_ / ps, which a PConic can only express when that factor is 1.
        // The factor is exactly 1 (both angles) or the angle unit itself (a line's edge in
        // a degree file, about 0.017): any threshold between the two separates them.
        constexpr double kSameFactor = 1e-9;
        if (std::abs(angle_ / ps - 1.0) > kSameFactor)
            return std::nullopt;
        const List p = params(c2d, k == K::circle ? 3 : 4);
        const Entity pl = deref(p[1], "position");
        expect(pl, K::axis2_placement_2d, "position");
        const List pp = params(pl, 3);
        const Vector2 c = raw2(deref(pp[1], "location"), K::cartesian_point);
        const Vector2 x =
            pp[2].is_omitted()
                ? Vector2::UnitX()
                : Vector2(raw2(deref(pp[2], "ref_direction"), K::direction).normalized());
        const Vector2 y(-x.y(), x.x());
        const double a = number(p[2], "radius");
        const double b = k == K::circle ? a : number(p[3], "semi_axis_2");
        return topology::PConic{uv(c), uv(a * x), uv(b * y)};
    }
    if (k == K::bspline_curve && bspline_form(c2d, "B_SPLINE_CURVE_WITH_KNOTS", "BEZIER_CURVE",
                                              "UNIFORM_CURVE", "QUASI_UNIFORM_CURVE") == "KNOTS") {
        const bool complex = c2d.is_complex();
        const List base = complex ? partial_params(c2d, "B_SPLINE_CURVE", 5) : params(c2d, 9);
        const std::size_t o = complex ? 0 : 1;
        const auto degree = static_cast<int>(integer(base[o], "degree"));
        std::vector<Point2> poles;
        for (const Value v : list(base[o + 1], "control_points_list"))
            poles.push_back(uv(raw2(deref(v, "control point"), K::cartesian_point)));
        const List kp = complex ? partial_params(c2d, "B_SPLINE_CURVE_WITH_KNOTS", 2) : base;
        const std::size_t ko = complex ? 0 : 6;
        const List ml = list(kp[ko], "knot_multiplicities");
        const List kl = list(kp[ko + 1], "knots");
        if (ml.size() != kl.size())
            return std::nullopt;
        std::vector<double> values;
        std::vector<int> mults;
        for (std::size_t i = 0; i < kl.size(); ++i) {
            values.push_back(number(kl[i], "knot") * ps);
            mults.push_back(static_cast<int>(integer(ml[i], "multiplicity")));
        }
        std::vector<double> weights;
        if (complex && c2d.find_partial("RATIONAL_B_SPLINE_CURVE"))
            for (const Value v :
                 list(partial_params(c2d, "RATIONAL_B_SPLINE_CURVE", 1)[0], "weights_data"))
                weights.push_back(number(v, "weight"));
        return topology::make_pbspline(degree, knots::expand(values, mults), poles,
                                       std::move(weights));
    }
    return std::nullopt;
}

void Importer::attach_pcurves(topology::LoopId l, EntityIndex surface_entity) {
    // Samples for the same-parameter check of a file p-curve against its edge.
    constexpr int kCheckSamples = 9;
    topology::Model& m = r_.model;
    const auto hs = topology::loop_half_edges(m, l);
    const Surface& s = m.face_surface(m.loop(l).face);
    const double accept = kPCurveAcceptance * r_.tolerance.linear();
    std::vector<std::vector<topology::PCurve>> cand(hs.size());
    for (std::size_t i = 0; i < hs.size(); ++i) {
        const topology::Edge& e = m.edge(m.half_edge(hs[i]).edge);
        const std::size_t ei = m.half_edge(hs[i]).edge.index();
        if (ei >= edge_geometry_.size() || edge_geometry_[ei] == kNoGeometry)
            continue;
        const Entity ge = t_[edge_geometry_[ei]];
        if (kind_of(ge) != K::surface_curve)
            continue;
        guarded(ge, [&] {
            const List p = params(ge, 3);
            if (!p[2].is_list())
                return;
            for (const Value v : p[2].as_list()) {
                const auto pc = v.is_reference() ? v.referenced_entity() : std::nullopt;
                if (!pc || kind_of(*pc) != K::pcurve)
                    continue;
                const List pp = params(*pc, 3);
                if (pp[1].referenced_index() != std::optional<EntityIndex>(surface_entity))
                    continue;
                bool kept = false;
                guarded(*pc, [&] {
                    const Entity dr = deref(pp[2], "reference_to_curve");
                    const List items = list(params(dr, 3)[1], "items");
                    if (items.empty())
                        return;
                    const Curve& c3 = m.curve(e.curve);
                    auto c = pcurve_2d(deref(items[0], "p-curve"), s, c3);
                    if (c &&
                        topology::pcurve_deviation(s, *c, c3, e.range, kCheckSamples) <= accept) {
                        cand[i].push_back(std::move(*c));
                        kept = true;
                    }
                });
                if (!kept)
                    ++r_.pcurves_rejected;
            }
        });
    }
    // One candidate: it. Two (a seam's two p-curves, a period apart): the face lies on the
    // left of its loops in (u, v) (on the right when the face is reversed), so the use on the
    // lower side of the period runs so that the face is towards higher u (or v).
    const bool same_sense = m.face(m.loop(l).face).same_sense;
    std::vector<std::optional<topology::PCurve>> chosen(hs.size());
    for (std::size_t i = 0; i < hs.size(); ++i) {
        if (cand[i].size() == 1) {
            chosen[i] = cand[i][0];
        } else if (cand[i].size() == 2) {
            const double t0 = m.start_parameter(hs[i]), t1 = m.end_parameter(hs[i]);
            const double tm = 0.5 * (t0 + t1);
            const Point2 p0 = topology::point(cand[i][0], tm), p1 = topology::point(cand[i][1], tm);
            const Vector2 gap = p1 - p0;
            const bool u_seam = std::abs(gap.x()) >= std::abs(gap.y());
            const std::size_t low = (u_seam ? gap.x() : gap.y()) > 0.0 ? 0 : 1;
            // Direction of travel in (u, v) of the lower candidate.
            Vector2 d = topology::derivative(cand[i][low], tm);
            if (t1 < t0)
                d = -d;
            // Left normal (-d.y, d.x): its u (or v) component points into the face when the
            // lower candidate is the right one (for a face along its surface's normal).
            const double into = u_seam ? -d.y() : d.x();
            const bool lower = (into > 0.0) == same_sense;
            chosen[i] = cand[i][lower ? low : 1 - low];
        }
    }
    for (std::size_t i = 0; i < hs.size(); ++i) {
        if (!chosen[i])
            continue;
        m.raw(hs[i]).pcurve = m.add_pcurve(std::move(*chosen[i]));
        ++r_.pcurves_attached;
    }
}

void Importer::face(const Entity& e, ShellId sh, bool flip) {
    used_[e.index()] = 1;
    guarded(e, [&] {
        if (kind_of(e) != K::advanced_face)
            throw MapError{ImportDiagnosticKind::unsupported_entity,
                           "face: " + ref_name(e) + " is not an ADVANCED_FACE or FACE_SURFACE"};
        if (state_[e.index()] != kUnmapped)
            diag(ImportDiagnosticKind::structure, Severity::warning, e,
                 "face used by more than one shell; mapped again");
        const List p = params(e, 4);
        const List bounds = list(p[1], "bounds");
        const Entity se = deref(p[2], "face_geometry");
        const SurfaceId s = surface(se);
        if (!s.valid())
            throw follow_on(se, "face surface " + ref_name(se) + " failed; face dropped");
        const bool same_sense = boolean(p[3], "same_sense") != flip;
        const FaceId f = r_.model.add_face(sh, s, same_sense);
        r_.model.set_source_id(topology::ref(f), static_cast<std::int64_t>(e.id()));
        state_[e.index()] = f.value();
        ++r_.brep_entities;
        for (const Value b : bounds) {
            const Entity be = deref(b, "bound");
            guarded(be, [&] { add_bound(be, f, flip, bounds.size() == 1, se.index()); });
        }
        // A whole sphere or torus bounded by a vertex loop (or by nothing) gets the seams the
        // rest of brepscope reads; see natural_boundary.hpp.
        topology::bound_closed_surface_face(r_.model, f, r_.tolerance);
    });
}

ShellId Importer::shell(const Entity& e, SolidId so, bool is_void, bool flip) {
    used_[e.index()] = 1;
    ShellId id;
    guarded(e, [&] {
        const K k = kind_of(e);
        if (k == K::oriented_closed_shell || k == K::oriented_open_shell) {
            const List p = params(e, 4);
            const Entity inner = deref(p[2], "shell_element");
            const bool orientation = boolean(p[3], "orientation");
            ++r_.brep_entities;
            id = shell(inner, so, is_void, flip != !orientation);
            return;
        }
        if (k != K::closed_shell && k != K::open_shell)
            throw MapError{ImportDiagnosticKind::unsupported_entity,
                           "shell: " + ref_name(e) + " is not a supported shell"};
        if (state_[e.index()] != kUnmapped) {
            diag(ImportDiagnosticKind::structure, Severity::warning, e,
                 "shell used by more than one solid; mapped again");
        }
        const List faces = list(params(e, 2)[1], "cfs_faces");
        id = r_.model.add_shell(so, k == K::closed_shell, is_void);
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        state_[e.index()] = id.value();
        ++r_.brep_entities;
        for (const Value fv : faces) {
            guarded(e, [&] { face(deref(fv, "face"), id, flip); });
        }
        if (faces.size() == 0)
            diag(ImportDiagnosticKind::structure, Severity::error, e,
                 ref_name(e) + " lists no faces: it bounds nothing");
    });
    return id;
}

SolidId Importer::solid(const Entity& e) {
    if (auto it = solid_defs_.find(e.index()); it != solid_defs_.end())
        return it->second;
    used_[e.index()] = 1;
    SolidId id;
    const bool ok = guarded(e, [&] {
        const K k = kind_of(e);
        const List p = params(e, k == K::brep_with_voids ? 3 : 2);
        const Entity outer = deref(p[1], "outer");
        id = r_.model.add_solid();
        r_.model.set_source_id(topology::ref(id), static_cast<std::int64_t>(e.id()));
        ++r_.brep_entities;
        shell(outer, id, false, false);
        if (k == K::brep_with_voids) {
            for (const Value v : list(p[2], "voids"))
                shell(deref(v, "void"), id, true, false);
        }
    });
    if (!ok && !id.valid())
        id = SolidId();
    solid_defs_.emplace(e.index(), id);
    if (id.valid())
        ++r_.solid_definitions;
    return id;
}

std::vector<ShellId> Importer::shell_model(const Entity& e) {
    std::vector<ShellId> out;
    used_[e.index()] = 1;
    guarded(e, [&] {
        const K k = kind_of(e);
        if (k == K::open_shell || k == K::closed_shell || k == K::oriented_open_shell ||
            k == K::oriented_closed_shell) {
            const ShellId s = shell(e, SolidId(), false, false);
            if (s.valid())
                out.push_back(s);
            return;
        }
        ++r_.brep_entities;
        for (const Value v : list(params(e, 2)[1], "sbsm_boundary")) {
            const Entity se = deref(v, "shell");
            const ShellId s = shell(se, SolidId(), false, false);
            if (s.valid())
                out.push_back(s);
        }
    });
    return out;
}

// ---------------------------------------------------------------------------------------
// Structure: representations, assemblies, products
// ---------------------------------------------------------------------------------------

Transform Importer::transformation(const Entity& from_item, const Entity& to_item) {
    // Maps coordinates relative to `from_item` onto `to_item`: T = F_to · F_from⁻¹.
    auto iso = [&](const Frame& f) {
        Transform t = Transform::Identity();
        t.linear().col(0) = f.x();
        t.linear().col(1) = f.y();
        t.linear().col(2) = f.z();
        t.translation() = f.origin();
        return t;
    };
    return iso(frame(to_item)) * iso(frame(from_item)).inverse(Eigen::Isometry);
}

std::string Importer::product_name(const Entity& start) {
    // PRODUCT_DEFINITION_SHAPE → PRODUCT_DEFINITION → ..._FORMATION → PRODUCT(id, name, ...)
    Entity e = start;
    for (int depth = 0; depth < 4; ++depth) {
        used_[e.index()] = 1;
        const K k = kind_of(e);
        if (e.is_complex())
            return {};
        const List p = e.parameters();
        if (k == K::product)
            return p.size() > 1 ? text(p[1]) : std::string();
        std::size_t slot = 0;
        if (k == K::product_definition_shape)
            slot = 2;
        else if (k == K::product_definition)
            slot = 2;
        else if (k == K::product_definition_formation)
            slot = 2;
        else
            return {};
        if (p.size() <= slot || !p[slot].is_reference())
            return {};
        auto next = p[slot].referenced_entity();
        if (!next)
            return {};
        e = *next;
    }
    return {};
}

void Importer::collect_structure() {
    const std::size_t n = t_.size();
    rep_of_entity_.assign(n, 0);
    std::vector<EntityIndex> relationships, sdrs, all_breps;
    bool first_context_done = false;
    for (EntityIndex i = 0; i < n; ++i) {
        const Entity e = t_[i];
        const K k = kind_of(e);
        switch (k) {
            case K::representation: {
                RepNode node;
                node.entity = i;
                reps_.push_back(node);
                rep_of_entity_[i] = static_cast<std::uint32_t>(reps_.size());
                break;
            }
            case K::representation_relationship:
                relationships.push_back(i);
                break;
            case K::shape_definition_representation:
                sdrs.push_back(i);
                break;
            case K::manifold_solid_brep:
            case K::brep_with_voids:
            case K::faceted_brep:
            case K::shell_based_surface_model:
                all_breps.push_back(i);
                break;
            default:
                break;
        }
    }
    parent_.resize(reps_.size());
    product_rep_.assign(reps_.size(), 0);
    for (std::size_t g = 0; g < reps_.size(); ++g)
        parent_[g] = g;
    children_.resize(reps_.size());
    has_parent_.assign(reps_.size(), 0);
    group_name_.assign(reps_.size(), {});

    auto rep_index = [&](const Value& v) -> std::optional<std::size_t> {
        if (!v.is_reference())
            return std::nullopt;
        auto i = v.referenced_index();
        if (!i || rep_of_entity_[*i] == 0)
            return std::nullopt;
        used_[*i] = 1;
        return rep_of_entity_[*i] - 1;
    };
    auto rep_list = [&](const Entity& e) -> List {
        return e.is_complex() ? partial_params(e, "REPRESENTATION", 3) : params(e, 3);
    };

    // Items: B-Reps, and MAPPED_ITEMs (directed edges); the context gives the units.
    struct Directed {
        std::size_t parent, child;
        Transform placement;
        EntityIndex via;  // the MAPPED_ITEM or relationship that places child in parent
    };
    std::vector<Directed> directed;
    for (std::size_t ri = 0; ri < reps_.size(); ++ri) {
        const Entity re = t_[reps_[ri].entity];
        guarded(re, [&] {
            const List p = rep_list(re);
            bool has_brep = false;
            for (const Value v : list(p[1], "items")) {
                if (!v.is_reference())
                    continue;
                auto ie = v.referenced_entity();
                if (!ie)
                    throw MapError{ImportDiagnosticKind::dangling_reference,
                                   "item #" + std::to_string(v.reference_id()) + " does not exist"};
                const K ik = kind_of(*ie);
                if (ik == K::manifold_solid_brep || ik == K::brep_with_voids ||
                    ik == K::faceted_brep || ik == K::shell_based_surface_model ||
                    ik == K::open_shell || ik == K::closed_shell) {
                    reps_[ri].breps.push_back(ie->index());
                    has_brep = true;
                } else if (ik == K::mapped_item) {
                    used_[ie->index()] = 1;
                    guarded(*ie, [&] {
                        const List mp = params(*ie, 3);
                        const Entity map = deref(mp[1], "mapping_source");
                        expect(map, K::representation_map, "mapping_source");
                        const List rm = params(map, 2);
                        const auto child = rep_index(rm[1]);
                        if (!child)
                            throw MapError{ImportDiagnosticKind::wrong_entity_type,
                                           "mapped_representation is not a shape representation"};
                        const Entity origin = deref(rm[0], "mapping_origin");
                        const Entity target = deref(mp[2], "mapping_target");
                        if (kind_of(origin) != K::axis2_placement_3d ||
                            kind_of(target) != K::axis2_placement_3d) {
                            // e.g. a presentation view mapped onto a CAMERA_MODEL_D3: valid
                            // STEP, but no placement of a shape.
                            diag(ImportDiagnosticKind::structure, Severity::warning, *ie,
                                 "MAPPED_ITEM from " + ref_name(origin) + " to " +
                                     ref_name(target) + " is not a 3D placement; not placed");
                            return;
                        }
                        const Transform tr = transformation(origin, target);
                        directed.push_back({ri, *child, tr, ie->index()});
                    });
                    has_brep = true;
                }
            }
            if (has_brep && p[2].is_reference()) {
                if (auto ctx = p[2].referenced_entity()) {
                    resolve_context(*ctx);
                    first_context_done = true;
                }
            }
        });
    }
    if (!first_context_done) {
        // No B-Rep representation: still report the file's units from any context.
        for (std::size_t ri = 0; ri < reps_.size() && !units_resolved_; ++ri) {
            const Entity re = t_[reps_[ri].entity];
            guarded(re, [&] {
                const List p = rep_list(re);
                if (p[2].is_reference())
                    if (auto ctx = p[2].referenced_entity())
                        resolve_context(*ctx);
            });
        }
    }

    // Relationships: with a transformation, rep_1 is placed in rep_2 (AP214 / AP242
    // assembly convention); without one, the two describe the same shape.
    for (EntityIndex ri : relationships) {
        const Entity re = t_[ri];
        used_[ri] = 1;
        guarded(re, [&] {
            const List p = re.is_complex() ? partial_params(re, "REPRESENTATION_RELATIONSHIP", 4)
                                           : params(re, 4);
            const auto r1 = rep_index(p[2]);
            const auto r2 = rep_index(p[3]);
            if (!r1 || !r2)
                return;  // e.g. relationships between PMI representations
            std::optional<Transform> tr;
            if (re.is_complex()) {
                if (auto wt = re.find_partial("REPRESENTATION_RELATIONSHIP_WITH_TRANSFORMATION")) {
                    if (wt->parameters.empty())
                        throw MapError{ImportDiagnosticKind::wrong_parameter, "no transformation"};
                    const Entity te = deref(wt->parameters[0], "transformation_operator");
                    if (kind_of(te) != K::item_defined_transformation)
                        throw MapError{ImportDiagnosticKind::unsupported_entity,
                                       "transformation " + ref_name(te) + " is not supported"};
                    const List tp = params(te, 4);
                    tr = transformation(deref(tp[2], "transform_item_1"),
                                        deref(tp[3], "transform_item_2"));
                }
            }
            if (tr)
                directed.push_back({*r2, *r1, *tr, ri});
            else {
                const std::size_t a = find(*r1), b = find(*r2);
                if (a != b)
                    parent_[std::max(a, b)] = std::min(a, b);
            }
        });
    }

    // Names: SHAPE_DEFINITION_REPRESENTATION(definition, used_representation).
    for (EntityIndex si : sdrs) {
        const Entity se = t_[si];
        used_[si] = 1;
        guarded(se, [&] {
            const List p = params(se, 2);
            const auto r = rep_index(p[1]);
            if (!r || !p[0].is_reference())
                return;
            auto def = p[0].referenced_entity();
            if (!def)
                return;
            const std::string name = product_name(*def);
            const std::size_t g = find(*r);
            // The shape of a product (PRODUCT_DEFINITION_SHAPE of a PRODUCT_DEFINITION), as
            // opposed to a property's representation (validation properties repeat the solid).
            if (kind_of(*def) == K::product_definition_shape && !def->is_complex()) {
                const List dp = def->parameters();
                if (dp.size() > 2 && dp[2].is_reference())
                    if (auto pd = dp[2].referenced_entity();
                        pd && kind_of(*pd) == K::product_definition)
                        product_rep_[*r] = 1;
            }
            if (group_name_[g].empty())
                group_name_[g] = name;
        });
    }

    for (const Directed& d : directed) {
        const std::size_t pg = find(d.parent), cg = find(d.child);
        if (pg == cg) {
            // A representation placed inside itself, or inside a representation that
            // describes the same shape: no placement can come of it.
            const Entity via = t_[d.via];
            if (d.parent == d.child)
                diag(ImportDiagnosticKind::structure, Severity::error, via,
                     ref_name(via) + " places " + ref_name(t_[reps_[d.parent].entity]) +
                         " inside itself; ignored");
            else
                diag(ImportDiagnosticKind::structure, Severity::warning, via,
                     ref_name(via) + " places " + ref_name(t_[reps_[d.child].entity]) + " inside " +
                         ref_name(t_[reps_[d.parent].entity]) +
                         ", which describes the same shape; ignored");
            continue;
        }
        children_[pg].push_back({cg, d.placement, {}, d.via});
        has_parent_[cg] = 1;
    }

    // Each group's B-Reps in file order; one listed by several of its representations is
    // one shape.
    group_breps_.assign(reps_.size(), {});
    {
        std::vector<std::set<EntityIndex>> seen(reps_.size());
        for (std::size_t ri = 0; ri < reps_.size(); ++ri) {
            const std::size_t g = find(ri);
            for (EntityIndex bi : reps_[ri].breps)
                if (seen[g].insert(bi).second)
                    group_breps_[g].push_back(bi);
        }
    }
    count_placements();
    // A cycle's closing use is gone: the group it pointed back to may now be a root.
    has_parent_.assign(reps_.size(), 0);
    for (const auto& uses : children_)
        for (const Child& c : uses)
            if (!c.dropped)
                has_parent_[c.child_group] = 1;

    // Expand from the roots, in file order of their first representation. Roots are the
    // parentless groups that are a product's shape; files without product structure use
    // every parentless group.
    std::vector<std::uint8_t> product_group(reps_.size(), 0);
    bool any_product = false;
    for (std::size_t ri = 0; ri < reps_.size(); ++ri) {
        if (product_rep_[ri]) {
            product_group[find(ri)] = 1;
            any_product = true;
        }
    }
    brep_placed_.assign(n, 0);
    std::vector<std::size_t> roots;
    std::uint64_t total = 0;
    for (std::size_t ri = 0; ri < reps_.size(); ++ri) {
        const std::size_t g = find(ri);
        if (g != ri || has_parent_[g] || (any_product && !product_group[g]))
            continue;
        roots.push_back(g);
        total = saturating_add(total, placements_[g]);
    }
    // The groups the roots reach, each once: the assembly's nodes.
    const std::vector<std::size_t> reachable = build_assembly(roots);
    // Listing every use of a shared sub-assembly costs memory and time in the number of
    // placements, which nesting makes exponential in the file's size; past the limit, or
    // when asked, each B-Rep is listed once, at its first placement (the Assembly keeps
    // every placement, so nothing of the structure is lost).
    const bool too_many = total > kMaxListedPlacements;
    const bool first_only = too_many || options_.placements == PlacementListing::first;
    r_.every_placement = !first_only;
    if (too_many && options_.placements == PlacementListing::every && !roots.empty())
        diag(ImportDiagnosticKind::structure, Severity::warning, t_[reps_[roots.front()].entity],
             "the assembly places " +
                 (total == std::numeric_limits<std::uint64_t>::max() ? std::string("more than 2^64")
                                                                     : std::to_string(total)) +
                 " B-Reps, more than the " + std::to_string(kMaxListedPlacements) +
                 " listed one by one; each B-Rep is listed once, at its first placement, with "
                 "its number of placements (the assembly structure keeps every one)");
    expanded_.assign(reps_.size(), 0);
    for (std::size_t g : roots)
        place(g, Transform::Identity(), group_name_[g], 0, first_only);
    // B-Reps reached through the roots were placed or deliberately skipped (too deep);
    // the others, in no representation or only in unreachable groups, are placed where
    // they are.
    std::vector<std::uint8_t> reached(n, 0);
    for (const std::size_t g : reachable)
        for (EntityIndex bi : group_breps_[g])
            reached[bi] = 1;
    if (first_only) {
        std::map<EntityId, std::uint64_t> times;
        for (const AssemblyNode& node : r_.assembly.nodes)
            for (EntityId b : node.breps)
                times[b] = saturating_add(times[b], node.instances);
        for (ImportedSolid& s : r_.solids)
            s.placements = times[s.step_id];
        for (ImportedShell& s : r_.free_shells)
            s.placements = times[s.step_id];
    }
    for (EntityIndex bi : all_breps) {
        if (brep_placed_[bi] || reached[bi])
            continue;
        const Entity be = t_[bi];
        diag(ImportDiagnosticKind::structure, Severity::warning, be,
             ref_name(be) + " is in no placed shape representation; imported in place");
        brep_placed_[bi] = 1;
        const K k = kind_of(be);
        if (k == K::shell_based_surface_model) {
            for (ShellId s : shell_model(be))
                r_.free_shells.push_back({s, be.id(), Transform::Identity()});
        } else {
            const SolidId so = solid(be);
            if (so.valid()) {
                const auto inst = r_.model.add_instance(so, Transform::Identity(), {});
                r_.solids.push_back({so, inst, be.id(), {}, Transform::Identity()});
            }
        }
    }
}

void Importer::count_placements() {
    // Depth-first over the groups, iteratively (a hostile chain can be as long as the
    // file); a use that closes a cycle is named with the whole cycle and dropped.
    const std::size_t n = reps_.size();
    placements_.assign(n, 0);
    std::vector<std::uint8_t> state(n, 0);  // 0 not seen, 1 on the path, 2 counted
    struct Frame {
        std::size_t group;
        std::size_t next = 0;
    };
    std::vector<Frame> path;
    for (std::size_t start = 0; start < n; ++start) {
        if (find(start) != start || state[start])
            continue;
        path.push_back({start});
        state[start] = 1;
        while (!path.empty()) {
            Frame& f = path.back();
            if (f.next < children_[f.group].size()) {
                Child& c = children_[f.group][f.next++];
                if (state[c.child_group] == 0) {
                    state[c.child_group] = 1;
                    path.push_back({c.child_group});
                } else if (state[c.child_group] == 1) {
                    std::string cycle;
                    bool on = false;
                    for (const Frame& p : path) {
                        on = on || p.group == c.child_group;
                        if (on)
                            cycle += ref_name(t_[reps_[p.group].entity]) + " -> ";
                    }
                    cycle += ref_name(t_[reps_[c.child_group].entity]);
                    const Entity via = t_[c.via];
                    diag(ImportDiagnosticKind::structure, Severity::error, via,
                         "representations placed inside each other: " + cycle + "; " +
                             ref_name(via) + ", the use that closes the cycle, is ignored");
                    c.dropped = true;
                }
                continue;
            }
            std::uint64_t count = group_breps_[f.group].size();
            for (const Child& c : children_[f.group])
                if (!c.dropped)
                    count = saturating_add(count, placements_[c.child_group]);
            placements_[f.group] = count;
            state[f.group] = 2;
            path.pop_back();
        }
    }
}

std::vector<std::size_t> Importer::build_assembly(const std::vector<std::size_t>& roots) {
    // The groups reachable from the roots, numbered in file order; a post-order of the
    // depth-first walk, reversed, orders every user before what it uses.
    const std::size_t n = reps_.size();
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> node_of(n, kNone);
    std::vector<std::size_t> post;
    {
        std::vector<std::uint8_t> seen(n, 0);
        struct Frame {
            std::size_t group;
            std::size_t next = 0;
        };
        std::vector<Frame> path;
        for (std::size_t root : roots) {
            if (seen[root])
                continue;
            seen[root] = 1;
            path.push_back({root});
            while (!path.empty()) {
                Frame& f = path.back();
                if (f.next < children_[f.group].size()) {
                    const Child& c = children_[f.group][f.next++];
                    if (!c.dropped && !seen[c.child_group]) {
                        seen[c.child_group] = 1;
                        path.push_back({c.child_group});
                    }
                    continue;
                }
                post.push_back(f.group);
                path.pop_back();
            }
        }
    }
    std::vector<std::size_t> groups = post;
    std::sort(groups.begin(), groups.end());
    Assembly& a = r_.assembly;
    a = Assembly{};
    a.nodes.resize(groups.size());
    for (std::size_t k = 0; k < groups.size(); ++k)
        node_of[groups[k]] = static_cast<std::uint32_t>(k);
    for (std::size_t k = 0; k < groups.size(); ++k) {
        const std::size_t g = groups[k];
        AssemblyNode& node = a.nodes[k];
        node.step_id = t_[reps_[g].entity].id();
        node.name = group_name_[g];
        for (EntityIndex bi : group_breps_[g])
            node.breps.push_back(t_[bi].id());
        for (const Child& c : children_[g])
            if (!c.dropped)
                node.uses.push_back({node_of[c.child_group], c.placement, t_[c.via].id()});
        node.placements = placements_[g];
    }
    for (std::size_t root : roots) {
        a.roots.push_back(node_of[root]);
        a.nodes[node_of[root]].instances = 1;
        a.placements = saturating_add(a.placements, placements_[root]);
    }
    for (auto it = post.rbegin(); it != post.rend(); ++it) {
        const AssemblyNode& user = a.nodes[node_of[*it]];
        for (const AssemblyUse& u : user.uses)
            a.nodes[u.node].instances = saturating_add(a.nodes[u.node].instances, user.instances);
    }
    return groups;
}

void Importer::place(std::size_t group, const Transform& placement, std::string_view name,
                     int depth, bool first_only) {
    if (depth > kMaxNestingDepth) {
        if (!too_deep_reported_) {
            too_deep_reported_ = true;
            diag(ImportDiagnosticKind::structure, Severity::error, t_[reps_[group].entity],
                 ref_name(t_[reps_[group].entity]) + " is nested more than " +
                     std::to_string(kMaxNestingDepth) +
                     " levels deep; that branch is skipped, nothing of it placed");
        }
        return;
    }
    if (first_only) {
        if (expanded_[group])
            return;
        expanded_[group] = 1;
    }
    const std::string own = group_name_[group].empty() ? std::string(name) : group_name_[group];
    for (EntityIndex bi : group_breps_[group]) {
        const Entity be = t_[bi];
        if (first_only && brep_placed_[bi])
            continue;  // listed once, at its first placement, though in several groups
        brep_placed_[bi] = 1;
        const K k = kind_of(be);
        if (k == K::shell_based_surface_model || k == K::open_shell || k == K::closed_shell) {
            if (state_[bi] == kUnmapped || k == K::shell_based_surface_model) {
                // A sheet model is mapped once per placement (shells have no instances).
                for (ShellId s : shell_model(be))
                    r_.free_shells.push_back({s, be.id(), placement});
                if (k != K::shell_based_surface_model && state_[bi] == kUnmapped)
                    state_[bi] = kFailed;
            }
            continue;
        }
        const SolidId so = solid(be);
        if (!so.valid())
            continue;
        std::string sname = own;
        if (sname.empty() && !be.is_complex() && !be.parameters().empty())
            sname = text(be.parameters()[0]);
        const auto inst = r_.model.add_instance(so, placement, sname);
        r_.model.set_source_id(topology::ref(inst), static_cast<std::int64_t>(be.id()));
        r_.solids.push_back({so, inst, be.id(), std::move(sname), placement});
    }
    for (const Child& c : children_[group])
        if (!c.dropped)
            place(c.child_group, placement * c.placement, own, depth + 1, first_only);
}

namespace {

// A representation whose items are shape (B-Rep, wireframe, tessellated) rather than
// presentation or PMI: SHAPE_REPRESENTATION and its *_SHAPE_REPRESENTATION subtypes.
bool is_shape_representation_type(std::string_view name) {
    constexpr std::string_view kSuffix = "_SHAPE_REPRESENTATION";
    return name == "SHAPE_REPRESENTATION" ||
           (name.size() > kSuffix.size() && name.substr(name.size() - kSuffix.size()) == kSuffix);
}

// Presentation and annotation items (styles, callouts, text) are not shape even when an
// exporter lists them among a shape representation's items.
bool is_presentation_type(std::string_view name) {
    for (std::string_view key : {"STYLED_ITEM", "ANNOTATION", "CALLOUT", "TEXT", "CAMERA"})
        if (name.find(key) != std::string_view::npos)
            return true;
    return false;
}

std::string type_label(const Entity& e) {
    if (!e.is_complex())
        return std::string(e.type());
    std::string name = "(";
    for (std::size_t p = 0; p < e.partial_count(); ++p) {
        if (p)
            name += ' ';
        name += e.partial(p).type_name;
    }
    return name + ")";
}

}  // namespace

void Importer::finish_report() {
    // Unmapped entities fall in two groups. Shape items brepscope does not import (an item
    // of a shape representation that is neither mapped nor a placement, e.g. a
    // TESSELLATED_SOLID or a wireframe GEOMETRIC_CURVE_SET), together with what is reachable
    // only through them, are `skipped`: shape the user loses. The rest (presentation, PMI,
    // product data, annotation geometry) is `not_brep`: none of it is B-Rep.
    const std::size_t n = t_.size();
    const detail::TableStorage& st = detail::TableAccess::storage(t_);
    auto unmapped = [&](EntityIndex i) { return !used_[i] && state_[i] == kUnmapped; };
    auto failed_shape = [&](EntityIndex i) {
        if (failure_root_[i] == 0 || state_[i] < kInProgress)
            return false;
        const K k = kind_of(t_[i]);
        return k >= K::cartesian_point && k <= K::shell_based_surface_model;
    };
    std::vector<std::uint8_t> lost(n, 0);
    std::vector<EntityIndex> stack;
    std::map<std::string, std::size_t> unsupported_roots;
    for (EntityIndex i = 0; i < n; ++i) {
        const Entity re = t_[i];
        // A complex DRAUGHTING_MODEL + SHAPE_REPRESENTATION (AP242 PMI) holds annotations.
        bool shape_rep = false, draughting = false;
        if (re.is_complex()) {
            for (std::size_t p = 0; p < re.partial_count(); ++p) {
                shape_rep = shape_rep || is_shape_representation_type(re.partial(p).type_name);
                draughting = draughting || re.partial(p).type_name == "DRAUGHTING_MODEL";
            }
        } else {
            shape_rep = is_shape_representation_type(re.type());
        }
        if (!shape_rep || draughting)
            continue;
        List p;
        try {
            p = re.is_complex() ? partial_params(re, "REPRESENTATION", 3) : params(re, 3);
        } catch (const MapError&) {
            continue;  // already reported when the structure was collected
        }
        if (!p[1].is_list())
            continue;
        for (const Value v : p[1].as_list()) {
            if (!v.is_reference())
                continue;
            const auto ii = v.referenced_index();
            if (!ii || !unmapped(*ii) || lost[*ii])
                continue;
            const K k = kind_of(t_[*ii]);
            if (k == K::axis2_placement_3d || k == K::axis2_placement_2d)
                continue;
            const std::string label = type_label(t_[*ii]);
            if (is_presentation_type(label))
                continue;
            lost[*ii] = 1;
            // A B-Rep left unplaced by the structure (a branch too deep) was diagnosed there.
            if (k != K::manifold_solid_brep && k != K::brep_with_voids && k != K::faceted_brep &&
                k != K::shell_based_surface_model)
                ++unsupported_roots[label];
            stack.push_back(*ii);
        }
    }
    // Geometry and topology that failed to map (a face dropped with its surface, the curve
    // through a bad point) is shape lost too, with what only it reaches (a dropped face's
    // loops and edges).
    for (EntityIndex i = 0; i < n; ++i)
        if (failed_shape(i) && !lost[i]) {
            lost[i] = 1;
            stack.push_back(i);
        }
    while (!stack.empty()) {
        const EntityIndex e = stack.back();
        stack.pop_back();
        const std::uint64_t end = e + 1 < n ? st.entities[e + 1].tape_begin : st.tape.size();
        for (std::uint64_t c = st.entities[e].tape_begin; c < end; ++c) {
            const std::uint64_t w = st.tape[c];
            if (detail::tag_of(w) != detail::Tag::entity)
                continue;
            const auto target = static_cast<EntityIndex>(detail::payload_of(w));
            if (target < n && unmapped(target) && !lost[target]) {
                lost[target] = 1;
                stack.push_back(target);
            }
        }
    }

    std::map<std::string, std::size_t> skipped, not_brep;
    for (EntityIndex i = 0; i < n; ++i) {
        if (failed_shape(i)) {
            ++skipped[type_label(t_[i])];
            ++r_.skipped_entities;
            continue;
        }
        if (!unmapped(i))
            continue;
        if (lost[i]) {
            ++skipped[type_label(t_[i])];
            ++r_.skipped_entities;
        } else {
            ++not_brep[type_label(t_[i])];
            ++r_.not_brep_entities;
        }
    }
    r_.skipped.assign(skipped.begin(), skipped.end());
    r_.unsupported.assign(unsupported_roots.begin(), unsupported_roots.end());
    r_.not_brep.assign(not_brep.begin(), not_brep.end());
    // " 3 TYPE_A, 1 TYPE_B"
    const auto counted = [](const std::map<std::string, std::size_t>& by_type) {
        std::string t;
        for (const auto& [name, count] : by_type)
            t += (t.empty() ? " " : ", ") + std::to_string(count) + " " + name;
        return t;
    };
    if (!unsupported_roots.empty())
        diag(ImportDiagnosticKind::unsupported_entity, Severity::warning, std::nullopt,
             "shape items of unsupported types not imported:" + counted(unsupported_roots) + "; " +
                 std::to_string(r_.skipped_entities) + " entities skipped as a result");
    if (!r_.has_brep()) {
        std::string msg = "no B-Rep solid or shell in the file";
        if (!unsupported_roots.empty())
            msg +=
                "; its shape is held by items that are not imported:" + counted(unsupported_roots) +
                " (skipped with them:" + counted(skipped) + ")";
        diag(ImportDiagnosticKind::no_brep, Severity::error, std::nullopt, msg);
    }
}

void Importer::run() {
    collect_structure();
    finish_report();
    if (options_.entity_lines) {
        for (EntityIndex i = 0; i < t_.size(); ++i)
            if (used_[i])
                r_.entity_lines.emplace_back(t_[i].id(), t_[i].line());
        std::sort(r_.entity_lines.begin(), r_.entity_lines.end());
    }
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------------------

std::string_view to_string(ImportDiagnosticKind kind) {
    switch (kind) {
        case ImportDiagnosticKind::read_error:
            return "read_error";
        case ImportDiagnosticKind::wrong_parameter:
            return "wrong_parameter";
        case ImportDiagnosticKind::dangling_reference:
            return "dangling_reference";
        case ImportDiagnosticKind::wrong_entity_type:
            return "wrong_entity_type";
        case ImportDiagnosticKind::invalid_geometry:
            return "invalid_geometry";
        case ImportDiagnosticKind::invalid_nurbs:
            return "invalid_nurbs";
        case ImportDiagnosticKind::unsupported_entity:
            return "unsupported_entity";
        case ImportDiagnosticKind::units:
            return "units";
        case ImportDiagnosticKind::structure:
            return "structure";
        case ImportDiagnosticKind::no_brep:
            return "no_brep";
        case ImportDiagnosticKind::native_format:
            return "native_format";
    }
    return "unknown";
}

std::string_view ImportDiagnostic::kind_name() const {
    return kind == ImportDiagnosticKind::read_error ? to_string(reader_kind) : to_string(kind);
}

std::string to_string(const ImportDiagnostic& d) {
    std::string s = d.file.empty() ? std::string("<input>") : d.file;
    if (d.line != 0) {
        s += ":" + std::to_string(d.line);
        if (d.column != 0)
            s += ":" + std::to_string(d.column);
    }
    s += ": ";
    s += to_string(d.severity);
    s += ": ";
    if (d.step_id)
        s += "#" + std::to_string(*d.step_id) + ": ";
    s += d.kind_name();
    s += ": ";
    s += d.message;
    if (d.root_cause && d.root_cause != d.step_id)
        s += " (follow-on of #" + std::to_string(*d.root_cause) + ")";
    return s;
}

std::uint64_t Assembly::placements_of(EntityId brep) const {
    std::uint64_t n = 0;
    for (const AssemblyNode& node : nodes)
        for (EntityId b : node.breps)
            if (b == brep)
                n = saturating_add(n, node.instances);
    return n;
}

bool Assembly::shares_nodes() const {
    return std::any_of(nodes.begin(), nodes.end(),
                       [](const AssemblyNode& n) { return n.instances > 1; });
}

std::uint64_t ImportResult::placements_total() const {
    std::uint64_t n = 0;
    for (const ImportedSolid& s : solids)
        n = saturating_add(n, s.placements);
    for (const ImportedShell& s : free_shells)
        n = saturating_add(n, s.placements);
    return n;
}

std::size_t ImportResult::error_count() const {
    return static_cast<std::size_t>(
        std::count_if(diagnostics.begin(), diagnostics.end(),
                      [](const ImportDiagnostic& d) { return d.severity == Severity::error; }));
}

std::uint64_t ImportResult::line_of(EntityId id) const {
    const auto it = std::lower_bound(entity_lines.begin(), entity_lines.end(),
                                     std::pair<EntityId, std::uint64_t>{id, 0});
    return it != entity_lines.end() && it->first == id ? it->second : 0;
}

ImportResult import_read_result(ReadResult&& read, std::string_view file_name,
                                const ImportOptions& options) {
    ImportResult r;
    r.file = std::string(file_name);
    r.source = r.file;
    r.pcurves_requested = options.attach_pcurves;
    for (const Diagnostic& d : read.diagnostics) {
        ImportDiagnostic id;
        id.kind = ImportDiagnosticKind::read_error;
        id.reader_kind = d.kind;
        id.severity = d.severity;
        id.file = d.file.empty() ? r.file : d.file;
        id.line = d.line;
        id.column = d.column;
        id.step_id = d.entity;
        id.message = d.message;
        r.diagnostics.push_back(std::move(id));
    }
    r.suppressed_diagnostics = read.suppressed_diagnostics;
    r.header = std::move(read.header);
    if (!r.header.schemas.empty())
        r.schema = r.header.schemas.front().name;
    r.entity_count = read.entities.size();
    const auto t0 = std::chrono::steady_clock::now();
    {
        Importer imp(read.entities, r.file, options, r);
        imp.run();
    }
    r.import_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

ImportResult import_part21(std::string_view bytes, std::string_view file_name,
                           const ImportOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    ReadResult read = read_part21(bytes, file_name, options.read);
    const double rs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ImportResult r = import_read_result(std::move(read), file_name, options);
    r.read_seconds = rs;
    return r;
}

namespace {

// Below this a native file is read into memory with one read; at and above it the file
// is mapped with its pages populated at once. In a process that reads one file (every
// command) a big file's read pays for faulting in a fresh buffer and for the copy, about
// as much as the decoding; mapping a small one costs more than reading it. (Loading the
// same big file again and again in one process favours the read, whose buffer malloc
// then reuses: bench/README, "brepscope's own file".)
constexpr std::uintmax_t kMapNativeFrom = std::uintmax_t{256} << 10;

// A native file's bytes: mapped, or read into a buffer that is not zeroed first (the read
// writes every byte) and is backed by pages in one call.
struct NativeBytes {
    std::optional<MappedFile> mapped;
    std::unique_ptr<char[]> data;
    std::size_t size = 0;
    std::string_view view() const {
        return mapped ? mapped->bytes() : std::string_view(data.get(), size);
    }
};

// The whole file into `out` when it starts with the native magic; false when it does not,
// or cannot be read (read_file then says why). A short read leaves a truncated file, which
// the reader reports as such.
bool read_if_native(const std::filesystem::path& path, NativeBytes& out) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f)
        return false;
    char head[sizeof(native::kMagic)];
    if (std::fread(head, 1, sizeof head, f) != sizeof head ||
        !native::is_native(std::string_view(head, sizeof head))) {
        std::fclose(f);
        return false;
    }
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size >= kMapNativeFrom) {
        std::fclose(f);
        out.mapped.emplace(path);  // a failure leaves no bytes: refused as a truncated file
        return true;
    }
    const std::size_t n =
        ec ? sizeof head : static_cast<std::size_t>(std::max<std::uintmax_t>(size, sizeof head));
    out.data.reset(new char[n]);
    native::prefault_for_writing(out.data.get(), n);
    std::memcpy(out.data.get(), head, sizeof head);
    out.size = sizeof head + std::fread(out.data.get() + sizeof head, 1, n - sizeof head, f);
    std::fclose(f);
    return true;
}

}  // namespace

ImportResult import_file(const std::filesystem::path& path, const ImportOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    // A pipe or a device can be read once only: all of it into memory, then told apart by
    // its first bytes (reading the head first would lose it for the STEP reader).
    std::optional<MappedFile> stream;
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        stream.emplace(path);
        if (stream->ok() && native::is_native(stream->bytes()))
            return read_native(stream->bytes(), path.string(), options);
    } else if (NativeBytes bytes; read_if_native(path, bytes)) {
        return read_native(bytes.view(), path.string(), options);
    }
    ReadResult read =
        stream ? read_file(*stream, path, options.read) : read_file(path, options.read);
    const double rs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ImportResult r = import_read_result(std::move(read), path.string(), options);
    r.read_seconds = rs;
    return r;
}

double resolved_length_limit(const Tolerance& tolerance, double length_unit_m) {
    constexpr double kCoordinateResolution = 16.0;
    constexpr double kFinestResolvedLengthM = 1e-9;
    const double resolved = std::max(tolerance.linear(), kFinestResolvedLengthM / length_unit_m);
    return resolved / (kCoordinateResolution * std::numeric_limits<double>::epsilon());
}

}  // namespace brepscope::step
