#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/assembly.hpp"
#include "brepscope/step/diagnostic.hpp"
#include "brepscope/step/header.hpp"
#include "brepscope/step/reader.hpp"

namespace brepscope::step {

/// What the STEP → kernel mapping found wrong (reader problems keep the reader's kind).
enum class ImportDiagnosticKind : std::uint8_t {
    read_error,          ///< a Part 21 reader diagnostic (see reader_kind)
    wrong_parameter,     ///< a parameter of the wrong kind or count (a real where a ref was due)
    dangling_reference,  ///< a reference to an entity that does not exist
    wrong_entity_type,   ///< a reference to an entity of a type that cannot stand there
    invalid_geometry,    ///< a radius, direction, frame or curve the kernel rejects
    invalid_nurbs,       ///< B-spline knots, multiplicities, poles or weights inconsistent
    unsupported_entity,  ///< an entity type brepscope does not map (its dependants are skipped)
    units,               ///< a unit or uncertainty that could not be understood
    structure,           ///< product / representation structure problems (cycles, orphans)
    no_brep,             ///< the file holds no B-Rep solid or shell
    native_format,       ///< a brepscope native file that cannot be read (section, offset)
};
std::string_view to_string(ImportDiagnosticKind kind);

struct ImportDiagnostic {
    ImportDiagnosticKind kind = ImportDiagnosticKind::wrong_parameter;
    DiagnosticKind reader_kind = DiagnosticKind::syntax_error;  ///< when kind == read_error
    Severity severity = Severity::error;
    std::string file;
    std::uint64_t line = 0;  ///< 1-based line of the entity's `#`; 0 when none
    /// 1-based byte column where the reader found the problem; 0 when not known (the
    /// importer's findings name the entity, at `line`).
    std::uint64_t column = 0;
    std::optional<EntityId> step_id;
    std::string message;
    /// Set on a follow-on: the entity whose own failure made this one fail (the first down
    /// the chain), which has its own diagnostic.
    std::optional<EntityId> root_cause;

    /// "kind" as reported (`wrong_parameter`, or the reader's kind for read errors).
    std::string_view kind_name() const;
};
/// `file:line:column: error: #id: kind: message` (the parts that are known).
std::string to_string(const ImportDiagnostic& d);

/// What ImportResult::solids and free_shells list of an assembly.
enum class PlacementListing : std::uint8_t {
    /// One entry per placement, every use of a shared sub-assembly expanded, up to
    /// kMaxListedPlacements; past it, as `first`.
    every,
    /// Each B-Rep once, at its first placement, with the number of its placements: memory
    /// and time in the file's size (the Assembly holds every placement).
    first,
};

/// Placements listed one by one at most (ImportResult::every_placement). Large real
/// assemblies place 10^4-10^5 parts; each listed placement costs memory and time in every
/// command, so a file asking for more is generated or hostile, and is listed by definition.
inline constexpr std::uint64_t kMaxListedPlacements = 100000;

struct ImportOptions {
    ReadOptions read;
    PlacementListing placements = PlacementListing::every;
    /// Convert lengths to this unit (in metres, e.g. 0.001 for millimetres); nullopt keeps
    /// the file's length unit (ImportResult::length_unit_m says which it is).
    std::optional<double> target_length_unit_m;
    /// Diagnostics kept; later ones are counted in ImportResult::suppressed_diagnostics.
    std::size_t max_diagnostics = 1000;
    /// Attach the file's PCURVEs (of SURFACE_CURVE / SEAM_CURVE edge geometry) to the
    /// half-edges of the faces on their basis surface: 2D LINE, CIRCLE, ELLIPSE and
    /// B_SPLINE_CURVE_WITH_KNOTS (rational too), angular (u, v) coordinates and conic
    /// parameters converted to radians, lengths to the model unit. Each p-curve is checked
    /// same-parameter against its edge's 3D curve (pcurve_deviation within
    /// kPCurveAcceptance × the linear tolerance) and dropped otherwise; the two p-curves
    /// of a seam go to its two uses by continuity along the loop. Off by default.
    bool attach_pcurves = false;
    /// Keep the line of every entity the importer read (ImportResult::entity_lines), so
    /// that findings made later on the model (the validator's) can name their line too.
    bool entity_lines = false;
};

/// A file's p-curve is kept when it stays within this many linear tolerances of its edge:
/// exporters fit p-curves to their own edge tolerances, which are looser than the model's.
inline constexpr double kPCurveAcceptance = 100.0;

/// One placed solid (a part placed n times gives n of these, all naming one kernel Solid):
/// what Open CASCADE calls a solid of the transferred shape. When placements are listed by
/// definition (ImportResult::every_placement false), one per B-Rep, at its first placement.
struct ImportedSolid {
    topology::SolidId solid;
    topology::InstanceId instance;
    EntityId step_id = 0;  ///< the MANIFOLD_SOLID_BREP / BREP_WITH_VOIDS / FACETED_BREP
    std::string name;      ///< product name, else the B-Rep's own name
    Transform placement = Transform::Identity();
    /// Placements this entry stands for: 1 when every placement is listed, else every
    /// placement of its B-Rep in the assembly (saturating).
    std::uint64_t placements = 1;
};

/// A shell that belongs to no solid (SHELL_BASED_SURFACE_MODEL, loose OPEN_SHELL), placed.
struct ImportedShell {
    topology::ShellId shell;
    EntityId step_id = 0;
    Transform placement = Transform::Identity();
    std::uint64_t placements = 1;  ///< as ImportedSolid::placements
};

struct ImportResult {
    std::string file;
    /// The STEP file the model was read from: `file` itself, or for a native file the STEP
    /// file it was converted from (the file its diagnostics' lines refer to).
    std::string source;
    Header header;
    std::string schema;  ///< first FILE_SCHEMA name, e.g. AUTOMOTIVE_DESIGN
    topology::Model model;

    /// Model length unit in metres (the file's, or the target unit when converting).
    double length_unit_m = 1e-3;
    std::string length_unit_name = "millimetre";
    /// The file's plane-angle unit in radians (angles are always converted to radians).
    double file_angle_unit_rad = 1.0;
    /// Linear tolerance from UNCERTAINTY_MEASURE_WITH_UNIT (model units) when the file has
    /// one (tolerance_from_file), else Tolerance's default.
    Tolerance tolerance;
    bool tolerance_from_file = false;

    std::size_t entity_count = 0;   ///< entities in the DATA section
    std::size_t brep_entities = 0;  ///< entities mapped to kernel geometry or topology
    /// Shape lost on import, by type (sorted by type name): items of shape representations
    /// whose types brepscope does not import (`unsupported`, e.g. TESSELLATED_SOLID or a
    /// wireframe GEOMETRIC_CURVE_SET) and every unmapped entity reachable through them.
    std::vector<std::pair<std::string, std::size_t>> skipped;
    std::size_t skipped_entities = 0;
    /// The unsupported shape items themselves, by type (the roots of `skipped`).
    std::vector<std::pair<std::string, std::size_t>> unsupported;
    /// Unmapped entities that are not shape at all, by type: presentation, PMI, product
    /// data, annotation geometry. Listed so that nothing is dropped silently.
    std::vector<std::pair<std::string, std::size_t>> not_brep;
    std::size_t not_brep_entities = 0;

    std::vector<ImportDiagnostic> diagnostics;
    std::size_t suppressed_diagnostics = 0;

    /// With ImportOptions::attach_pcurves: p-curves attached, and file p-curves on a face's
    /// surface that were not (unsupported 2D curve kinds, or off their edge).
    std::size_t pcurves_attached = 0;
    std::size_t pcurves_rejected = 0;
    /// Whether the import was asked to attach p-curves (ImportOptions::attach_pcurves).
    bool pcurves_requested = false;

    /// With ImportOptions::entity_lines: (#id, line) of each entity read, sorted by id.
    std::vector<std::pair<EntityId, std::uint64_t>> entity_lines;
    /// The line of `id` from entity_lines; 0 when not known.
    std::uint64_t line_of(EntityId id) const;

    std::vector<ImportedSolid> solids;       ///< placed solids, deterministic order
    std::vector<ImportedShell> free_shells;  ///< placed sheet shells
    std::size_t solid_definitions = 0;       ///< distinct kernel solids
    /// Whether `solids` and `free_shells` list every placement; false when each B-Rep is
    /// listed once (PlacementListing::first, or an assembly past kMaxListedPlacements).
    bool every_placement = true;
    /// The product structure, shared sub-assemblies held once (empty for a file without
    /// shape representations, and for native files written before it was stored).
    Assembly assembly;
    /// B-Reps placed in all: the assembly's, and those in no representation, each once.
    std::uint64_t placements_total() const;

    double read_seconds = 0.0;    ///< Part 21 parse
    double import_seconds = 0.0;  ///< mapping to the kernel

    bool has_brep() const { return !solids.empty() || !free_shells.empty(); }
    std::size_t error_count() const;
};

/// The largest coordinate, radius or distance an import accepts: beyond it neighbouring
/// doubles lie more than a sixteenth of the linear tolerance apart (a tolerance finer than a
/// nanometre counts as a nanometre), so the value cannot be compared at the file's own
/// tolerance, and squares of such lengths overflow long before 1e308.
double resolved_length_limit(const Tolerance& tolerance, double length_unit_m);

/// Reads and maps a STEP file, or reads a brepscope native file (recognised by its first
/// bytes, see native_document.hpp). Never throws for bad data: problems are diagnostics and
/// whatever could be mapped is kept.
ImportResult import_file(const std::filesystem::path& path, const ImportOptions& options = {});
/// The same from bytes in memory; `file_name` labels diagnostics.
ImportResult import_part21(std::string_view bytes, std::string_view file_name = {},
                           const ImportOptions& options = {});
/// Maps an already-read file.
ImportResult import_read_result(ReadResult&& read, std::string_view file_name,
                                const ImportOptions& options = {});

/// Per-solid counts as Open CASCADE's reference counts them, and a solid's faces by surface
/// kind: the kernel's (topology/queries.hpp), named here too for the reader's users.
using topology::count_shell;
using topology::count_solid;
using topology::SolidCounts;
using topology::surface_type_counts;

}  // namespace brepscope::step
