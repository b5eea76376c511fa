#pragma once

// STEP (AP203 / AP214 / AP242) B-Rep → kernel mapping: the Importer's state and the
// helpers every part of the mapping shares.
//
// One Importer per file. Entities are classified once by interned type symbol (O(1) per
// entity); every mapped entity is cached by its EntityTable index, so a shared point,
// curve, edge or surface is mapped once. Errors in one entity become one diagnostic naming
// its #id and line; dependants skip what they cannot use and go on.
//
// The members are defined by concern, one file each, in the order the mapping builds:
//   units.cpp              the file's length and angle units, from its contexts
//   placements.cpp         points, directions and axis placements
//   curves.cpp             curves (bspline_forms.hpp: the B-spline forms' implied knots)
//   surfaces.cpp           surfaces
//   edges.cpp              vertices and edges
//   loops.cpp              a face's bounds: loops of oriented edges, poly loops
//   pcurves.cpp            p-curves (ImportOptions::attach_pcurves)
//   solids.cpp             faces into shells, shells into solids and shell models
//   product_structure.cpp  representations, products and what places what
//   assembly.cpp           the assembly tree, and the solids placed by walking it
//   skipped_report.cpp     what the file holds that is not imported, and why
//   importer.cpp           the run, and the entry points from bytes and read results

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/kernel/topology/validator.hpp"
#include "brepscope/step/entity.hpp"
#include "brepscope/step/import.hpp"
#include "entity_classifier.hpp"
#include "map_error.hpp"
#include "parameters.hpp"
#include "units.hpp"

namespace brepscope::step::import_detail {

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

inline std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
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
          kinds_(table),
          state_(table.size(), kUnmapped),
          used_(table.size(), 0),
          failure_root_(table.size(), 0) {}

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

    // ---- classification (entity_classifier.hpp) ----------------------------------------
    K kind_of(const Entity& e) const { return kinds_.of(e); }

    // ---- parameter access (parameters.hpp; these two need the importer's state) ---------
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
    EntityClassifier kinds_;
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

}  // namespace brepscope::step::import_detail
