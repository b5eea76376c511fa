#include "brepscope/step/native_document.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "../replace_file.hpp"
#include "brepscope/kernel/native/model_codec.hpp"

namespace brepscope::step {

namespace {

using native::FormatError;
using native::SectionReader;
using native::SectionWriter;

// Sections of the document beside the model's (docs/native-format.md):
//   DOCM  source file name, schema, units, tolerance, counts, import options
//   HEAD  the Part 21 header
//   LOST  skipped / unsupported / not-B-Rep entity counts by type
//   DIAG  the import's diagnostics
//   LINE  (#id, line) of every entity read
//   PLCD  placed solids and free shells
//   ASMB  the assembly structure and the placements each listed entry stands for (1.1)
void put_strings(SectionWriter& w, const std::vector<std::string>& v) {
    w.u64(v.size());
    for (const std::string& s : v) {
        w.string(s);
    }
}
std::vector<std::string> get_strings(SectionReader& r) {
    std::vector<std::string> v(r.count(4, "strings"));
    for (std::string& s : v) {
        s = r.string();
    }
    return v;
}

void put_counts(SectionWriter& w, const std::vector<std::pair<std::string, std::size_t>>& v) {
    w.u64(v.size());
    for (const auto& [name, n] : v) {
        w.string(name);
        w.u64(n);
    }
}
std::vector<std::pair<std::string, std::size_t>> get_counts(SectionReader& r) {
    std::vector<std::pair<std::string, std::size_t>> v(r.count(12, "type counts"));
    for (auto& [name, n] : v) {
        name = r.string();
        n = static_cast<std::size_t>(r.u64());
    }
    return v;
}

template <class E>
E get_enum(SectionReader& r, std::uint8_t last, const char* what) {
    const std::uint64_t at = r.offset();
    const std::uint8_t v = r.u8();
    if (v > last) {
        r.fail_at(at, std::string("unknown ") + what + " " + std::to_string(v));
    }
    return static_cast<E>(v);
}

template <class IdT>
IdT get_model_id(SectionReader& r, std::size_t capacity, const char* what) {
    const std::uint64_t at = r.offset();
    const IdT id(r.u32());
    if (!id.valid() || id.index() >= capacity) {
        r.fail_at(at, std::string("a placed ") + what + " id beyond the model's " +
                          std::to_string(capacity));
    }
    return id;
}

// The largest length a curve or surface is defined with (coordinates of its placement and
// poles, radii, distances): what the importer holds to resolved_length_limit().
double largest_length(const Curve& curve);
double largest_length(const Surface& surface);

double largest(const Eigen::Vector3d& v) {
    return v.cwiseAbs().maxCoeff();
}
double largest(const std::vector<Point3>& poles) {
    double m = 0.0;
    for (const Point3& p : poles) {
        m = std::max(m, largest(p));
    }
    return m;
}

double largest_length(const Curve& curve) {
    return std::visit(
        [](const auto& c) {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, Line>) {
                return std::max(largest(c.origin()), largest(c.direction()));
            } else if constexpr (std::is_same_v<T, Circle>) {
                return std::max(largest(c.frame().origin()), c.radius());
            } else if constexpr (std::is_same_v<T, Ellipse>) {
                return std::max({largest(c.frame().origin()), c.semi_axis_1(), c.semi_axis_2()});
            } else if constexpr (std::is_same_v<T, Parabola>) {
                return std::max(largest(c.frame().origin()), c.focal_distance());
            } else if constexpr (std::is_same_v<T, Hyperbola>) {
                return std::max({largest(c.frame().origin()), c.semi_axis(), c.semi_imag_axis()});
            } else {
                return largest(c.poles());
            }
        },
        curve);
}

double largest_length(const Surface& surface) {
    return std::visit(
        [](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Plane>) {
                return largest(s.frame().origin());
            } else if constexpr (std::is_same_v<T, CylindricalSurface> ||
                                 std::is_same_v<T, SphericalSurface> ||
                                 std::is_same_v<T, ConicalSurface>) {
                return std::max(largest(s.frame().origin()), s.radius());
            } else if constexpr (std::is_same_v<T, ToroidalSurface>) {
                return std::max(largest(s.frame().origin()), s.major_radius());
            } else if constexpr (std::is_same_v<T, BSplineSurface>) {
                return largest(s.poles());
            } else if constexpr (std::is_same_v<T, SurfaceOfRevolution>) {
                return std::max(largest_length(s.swept_curve()), largest(s.axis().origin));
            } else if constexpr (std::is_same_v<T, SurfaceOfExtrusion>) {
                return std::max(largest_length(s.swept_curve()), largest(s.direction()));
            } else {
                return std::max(std::abs(s.distance()), largest_length(basis(s)));
            }
        },
        surface);
}

// The first vertex, curve or surface defined with a length the import would not have
// accepted (the data cannot be compared at the file's tolerance), or empty.
std::string beyond_resolution(const ImportResult& r) {
    const double limit = resolved_length_limit(r.tolerance, r.length_unit_m);
    const auto shortest = [](double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", v);
        return std::string(buf);
    };
    const auto beyond = [&](const char* what, std::size_t i, double v) {
        return std::string(what) + " " + std::to_string(i) + " is defined with a length of " +
               shortest(v) + ", beyond the " + shortest(limit) +
               " at which doubles resolve the tolerance";
    };
    for (const topology::VertexId v : r.model.vertices()) {
        if (!(largest(r.model.vertex(v).point) <= limit)) {
            return beyond("vertex", v.index(), largest(r.model.vertex(v).point));
        }
    }
    for (std::size_t i = 0; i < r.model.curve_count(); ++i) {
        const double l = largest_length(r.model.curve(topology::CurveId::from_index(i)));
        if (!(l <= limit)) {
            return beyond("curve", i, l);
        }
    }
    for (std::size_t i = 0; i < r.model.surface_count(); ++i) {
        const double l = largest_length(r.model.surface(topology::SurfaceId::from_index(i)));
        if (!(l <= limit)) {
            return beyond("surface", i, l);
        }
    }
    return {};
}

void write_sections(native::FileWriter& file, const ImportResult& r) {
    native::write_model(file, r.model);
    {
        SectionWriter w;
        w.string(r.source);
        w.string(r.schema);
        w.f64(r.length_unit_m);
        w.string(r.length_unit_name);
        w.f64(r.file_angle_unit_rad);
        native::write_tolerance(w, r.tolerance);
        w.boolean(r.tolerance_from_file);
        w.u64(r.entity_count);
        w.u64(r.brep_entities);
        w.u64(r.skipped_entities);
        w.u64(r.not_brep_entities);
        w.u64(r.suppressed_diagnostics);
        w.u64(r.pcurves_attached);
        w.u64(r.pcurves_rejected);
        w.boolean(r.pcurves_requested);
        w.u64(r.solid_definitions);
        file.add("DOCM", std::move(w).take());
    }
    {
        SectionWriter w;
        const Header& h = r.header;
        put_strings(w, h.description);
        w.string(h.implementation_level);
        w.string(h.name);
        w.string(h.time_stamp);
        put_strings(w, h.author);
        put_strings(w, h.organization);
        w.string(h.preprocessor_version);
        w.string(h.originating_system);
        w.string(h.authorization);
        w.u64(h.schemas.size());
        for (const SchemaName& s : h.schemas) {
            w.string(s.name);
            w.string(s.object_identifier);
            w.string(s.text);
        }
        w.boolean(h.has_file_description);
        w.boolean(h.has_file_name);
        w.boolean(h.has_file_schema);
        file.add("HEAD", std::move(w).take());
    }
    {
        SectionWriter w;
        put_counts(w, r.skipped);
        put_counts(w, r.unsupported);
        put_counts(w, r.not_brep);
        file.add("LOST", std::move(w).take());
    }
    {
        SectionWriter w;
        w.u64(r.diagnostics.size());
        for (const ImportDiagnostic& d : r.diagnostics) {
            w.u8(static_cast<std::uint8_t>(d.kind));
            w.u8(static_cast<std::uint8_t>(d.reader_kind));
            w.u8(static_cast<std::uint8_t>(d.severity));
            w.string(d.file);
            w.u64(d.line);
            w.u64(d.column);
            w.boolean(d.step_id.has_value());
            w.u64(d.step_id.value_or(0));
            w.string(d.message);
            w.boolean(d.root_cause.has_value());
            w.u64(d.root_cause.value_or(0));
        }
        file.add("DIAG", std::move(w).take());
    }
    {
        SectionWriter w;
        // Differences from the previous entry as varints (ids ascending, lines mostly so):
        // two or three bytes an entity instead of sixteen.
        w.u64(r.entity_lines.size());
        std::uint64_t id0 = 0, line0 = 0;
        for (const auto& [id, line] : r.entity_lines) {
            w.varint(id - id0);
            w.zigzag(static_cast<std::int64_t>(line - line0));
            id0 = id;
            line0 = line;
        }
        file.add("LINE", std::move(w).take());
    }
    {
        SectionWriter w;
        w.u64(r.solids.size());
        for (const ImportedSolid& s : r.solids) {
            w.u32(s.solid.value());
            w.u32(s.instance.value());
            w.u64(s.step_id);
            w.string(s.name);
            native::write_placement(w, s.placement);
        }
        w.u64(r.free_shells.size());
        for (const ImportedShell& s : r.free_shells) {
            w.u32(s.shell.value());
            w.u64(s.step_id);
            native::write_placement(w, s.placement);
        }
        file.add("PLCD", std::move(w).take());
    }
    {
        SectionWriter w;
        w.boolean(r.every_placement);
        for (const ImportedSolid& s : r.solids) {
            w.u64(s.placements);
        }
        for (const ImportedShell& s : r.free_shells) {
            w.u64(s.placements);
        }
        const Assembly& a = r.assembly;
        w.u64(a.nodes.size());
        for (const AssemblyNode& n : a.nodes) {
            w.u64(n.step_id);
            w.string(n.name);
            w.u64(n.breps.size());
            for (const EntityId b : n.breps) {
                w.u64(b);
            }
            w.u64(n.uses.size());
            for (const AssemblyUse& u : n.uses) {
                w.u32(u.node);
                native::write_placement(w, u.placement);
                w.u64(u.via);
            }
            w.u64(n.placements);
            w.u64(n.instances);
        }
        w.u64(a.roots.size());
        for (const std::uint32_t root : a.roots) {
            w.u32(root);
        }
        w.u64(a.placements);
        file.add("ASMB", std::move(w).take());
    }
}

// The assembly section (from version 1.1; an older file has none, and lists every placement).
void read_assembly(SectionReader& s, ImportResult& r) {
    r.every_placement = s.boolean();
    for (ImportedSolid& p : r.solids) {
        p.placements = s.u64();
    }
    for (ImportedShell& p : r.free_shells) {
        p.placements = s.u64();
    }
    Assembly& a = r.assembly;
    a.nodes.resize(s.count(8 + 4 + 8 + 8 + 8 + 8, "assembly nodes"));
    for (AssemblyNode& n : a.nodes) {
        n.step_id = s.u64();
        n.name = s.string();
        n.breps.resize(s.count(8, "assembly B-Reps"));
        for (EntityId& b : n.breps) {
            b = s.u64();
        }
        n.uses.resize(s.count(4 + 96 + 8, "assembly uses"));
        for (AssemblyUse& u : n.uses) {
            const std::uint64_t at = s.offset();
            u.node = s.u32();
            if (u.node >= a.nodes.size()) {
                s.fail_at(at, "an assembly use names node " + std::to_string(u.node) +
                                  " beyond the " + std::to_string(a.nodes.size()) + " in the file");
            }
            u.placement = native::read_placement(s);
            u.via = s.u64();
        }
        n.placements = s.u64();
        n.instances = s.u64();
    }
    a.roots.resize(s.count(4, "assembly roots"));
    for (std::uint32_t& root : a.roots) {
        const std::uint64_t at = s.offset();
        root = s.u32();
        if (root >= a.nodes.size()) {
            s.fail_at(at, "an assembly root names node " + std::to_string(root) + " beyond the " +
                              std::to_string(a.nodes.size()) + " in the file");
        }
    }
    a.placements = s.u64();
    s.expect_end();
}

// Each B-Rep once, at its first listed placement, standing for all of them.
template <class Placed>
void keep_first_placements(std::vector<Placed>& placed) {
    std::map<EntityId, std::uint64_t> times;
    for (const Placed& p : placed) {
        times[p.step_id] += p.placements;
    }
    std::set<EntityId> kept;
    std::vector<Placed> first;
    for (Placed& p : placed) {
        if (kept.insert(p.step_id).second) {
            p.placements = times[p.step_id];
            first.push_back(std::move(p));
        }
    }
    placed = std::move(first);
}

void read_sections(const native::FileReader& file, ImportResult& r, bool with_lines) {
    r.model = native::read_model(file);
    {
        SectionReader s = file.section("DOCM");
        r.source = s.string();
        r.schema = s.string();
        const std::uint64_t at = s.offset();
        r.length_unit_m = s.finite();
        if (!(r.length_unit_m > 0.0)) {
            s.fail_at(at, "a length unit that is not positive");
        }
        r.length_unit_name = s.string();
        r.file_angle_unit_rad = s.finite();
        r.tolerance = native::read_tolerance(s);
        r.tolerance_from_file = s.boolean();
        r.entity_count = s.u64();
        r.brep_entities = s.u64();
        r.skipped_entities = s.u64();
        r.not_brep_entities = s.u64();
        r.suppressed_diagnostics = s.u64();
        r.pcurves_attached = s.u64();
        r.pcurves_rejected = s.u64();
        r.pcurves_requested = s.boolean();
        r.solid_definitions = s.u64();
        s.expect_end();
    }
    {
        SectionReader s = file.section("HEAD");
        Header& h = r.header;
        h.description = get_strings(s);
        h.implementation_level = s.string();
        h.name = s.string();
        h.time_stamp = s.string();
        h.author = get_strings(s);
        h.organization = get_strings(s);
        h.preprocessor_version = s.string();
        h.originating_system = s.string();
        h.authorization = s.string();
        h.schemas.resize(s.count(12, "schemas"));
        for (SchemaName& n : h.schemas) {
            n.name = s.string();
            n.object_identifier = s.string();
            n.text = s.string();
        }
        h.has_file_description = s.boolean();
        h.has_file_name = s.boolean();
        h.has_file_schema = s.boolean();
        s.expect_end();
    }
    {
        SectionReader s = file.section("LOST");
        r.skipped = get_counts(s);
        r.unsupported = get_counts(s);
        r.not_brep = get_counts(s);
        s.expect_end();
    }
    {
        SectionReader s = file.section("DIAG");
        r.diagnostics.resize(s.count(35, "diagnostics"));
        for (ImportDiagnostic& d : r.diagnostics) {
            d.kind = get_enum<ImportDiagnosticKind>(
                s, static_cast<std::uint8_t>(ImportDiagnosticKind::native_format), "kind");
            d.reader_kind = get_enum<DiagnosticKind>(
                s, static_cast<std::uint8_t>(DiagnosticKind::too_many_diagnostics), "reader kind");
            d.severity =
                get_enum<Severity>(s, static_cast<std::uint8_t>(Severity::error), "severity");
            d.file = s.string();
            d.line = s.u64();
            d.column = s.u64();
            const bool has_id = s.boolean();
            const std::uint64_t id = s.u64();
            if (has_id) {
                d.step_id = id;
            }
            d.message = s.string();
            const bool has_root = s.boolean();
            const std::uint64_t root = s.u64();
            if (has_root) {
                d.root_cause = root;
            }
        }
        s.expect_end();
    }
    if (with_lines) {  // else left unread, as a STEP import leaves them unrecorded
        SectionReader s = file.section("LINE");
        r.entity_lines.resize(s.count(2, "entity lines"));
        std::uint64_t id0 = 0, line0 = 0;  // unsigned sums: a hostile delta wraps
        for (auto& [id, line] : r.entity_lines) {
            id = id0 += s.varint();
            line = line0 += static_cast<std::uint64_t>(s.zigzag());
        }
        s.expect_end();
    }
    {
        SectionReader s = file.section("PLCD");
        r.solids.resize(s.count(4 + 4 + 8 + 4 + 96, "placed solids"));
        for (ImportedSolid& p : r.solids) {
            p.solid = get_model_id<topology::SolidId>(s, r.model.solid_capacity(), "solid");
            p.instance =
                get_model_id<topology::InstanceId>(s, r.model.instance_capacity(), "instance");
            p.step_id = s.u64();
            p.name = s.string();
            p.placement = native::read_placement(s);
            if (!r.model.contains(p.solid) || !r.model.contains(p.instance)) {
                s.fail("a placed solid names a removed solid or instance");
            }
        }
        r.free_shells.resize(s.count(4 + 8 + 96, "free shells"));
        for (ImportedShell& p : r.free_shells) {
            p.shell = get_model_id<topology::ShellId>(s, r.model.shell_capacity(), "shell");
            p.step_id = s.u64();
            p.placement = native::read_placement(s);
            if (!r.model.contains(p.shell)) {
                s.fail("a free shell names a removed shell");
            }
        }
        s.expect_end();
    }
    if (file.has("ASMB")) {
        SectionReader s = file.section("ASMB");
        read_assembly(s, r);
    }
}

}  // namespace

std::string write_native(const ImportResult& result) {
    native::FileWriter file;
    write_sections(file, result);
    return file.finish();
}

void write_native(const ImportResult& result, const std::filesystem::path& path) {
    detail::replace_file(path, write_native(result));
}

ImportResult read_native(std::string_view bytes, std::string_view file_name,
                         const ImportOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    ImportResult r;
    const auto fail = [&](const std::string& message) {
        ImportResult bad;
        bad.file = std::string(file_name);
        ImportDiagnostic d;
        d.kind = ImportDiagnosticKind::native_format;
        d.severity = Severity::error;
        d.file = bad.file;
        d.message = message;
        bad.diagnostics.push_back(std::move(d));
        return bad;
    };
    try {
        const native::FileReader file(bytes);
        read_sections(file, r, options.entity_lines);
        if (const std::string why = beyond_resolution(r); !why.empty()) {
            return fail("cannot read the native file: model: " + why);
        }
    } catch (const FormatError& e) {
        return fail(std::string("cannot read the native file: ") + e.what());
    } catch (const std::bad_alloc&) {
        return fail("cannot read the native file: out of memory");
    }
    if (options.target_length_unit_m &&
        std::abs(*options.target_length_unit_m - r.length_unit_m) >
            1e-12 * r.length_unit_m) {  // a unit ratio, not a geometric comparison
        return fail("the native file holds its model in " + r.length_unit_name + " (" +
                    std::to_string(r.length_unit_m) +
                    " m); converting units on reading is not supported: convert the STEP file "
                    "again, or read the native file in its own unit");
    }
    r.file = std::string(file_name);
    if (options.placements == PlacementListing::first && r.every_placement) {
        keep_first_placements(r.solids);
        keep_first_placements(r.free_shells);
        r.every_placement = false;
    }
    if (options.attach_pcurves && !r.pcurves_requested) {
        ImportDiagnostic d;
        d.kind = ImportDiagnosticKind::native_format;
        d.severity = Severity::warning;
        d.file = r.file;
        d.message = "converted from " + r.source +
                    " without the file's p-curves (brepscope convert --pcurves keeps them): "
                    "(u, v) boundaries are computed from the 3D edges";
        r.diagnostics.push_back(std::move(d));
    }
    r.read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace brepscope::step
