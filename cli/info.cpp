#include "info.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <ostream>
#include <string>
#include <vector>

#include "brepscope/analysis/measures/bounding_box.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"

namespace brepscope::cli {

namespace {

using topology::Model;

struct Box {
    Point3 lo = Point3::Constant(std::numeric_limits<double>::infinity());
    Point3 hi = Point3::Constant(-std::numeric_limits<double>::infinity());
    void add(const Point3& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    bool empty() const { return !(lo.x() <= hi.x()); }
};

// The placed solid's box: the definition's tight box from the exact geometry (surface
// interiors included: a sphere's box is not its seam's), then its corners placed. Exact for
// the identity and for quarter-turn placements; for other rotations a box around it.
Box placed_box(const analysis::measures::Box3& d, const Transform& placement) {
    Box b;
    if (d.isEmpty())
        return b;
    for (int k = 0; k < 8; ++k)
        b.add(placement * d.corner(static_cast<analysis::measures::Box3::CornerType>(k)));
    return b;
}

// Area and volume of a solid: the figures when every face was measured; otherwise null,
// the partial sums under their own keys, and the faces that are missing from them.
void add_measures(Json& o, const SolidMeasures& sm) {
    if (sm.complete()) {
        o["area"] = sm.area;
        o["area_uncertainty"] = sm.area_uncertainty;
        o["volume"] = sm.volume;
        o["closure"] = sm.closure;
        o["volume_uncertainty"] = sm.volume_uncertainty;
    } else if (sm.area_known()) {
        o["area"] = sm.area;
        o["area_uncertainty"] = sm.area_uncertainty;
        o["volume"] = nullptr;
        o["volume_unknown"] = sm.volume_unknown;
    } else {
        o["area"] = nullptr;
        o["area_partial"] = sm.area;
        o["volume"] = nullptr;
        o["volume_partial"] = sm.volume;
    }
    o["measures_complete"] = sm.complete();
    // A face's index and #id, opening its object.
    const auto face_ref = [](const FaceNote& u) {
        Json f;
        f["face"] = u.face;
        f["step_id"] = u.step_id ? Json(*u.step_id) : Json(nullptr);
        return f;
    };
    Json& unmeasured = o["unmeasured_faces"] = Json::array();
    for (const FaceNote& u : sm.unmeasured) {
        Json f = face_ref(u);
        f["reason"] = u.reason;
        unmeasured.push_back(std::move(f));
    }
    Json& remarks = o["face_remarks"] = Json::array();
    for (const FaceNote& u : sm.remarks) {
        Json f = face_ref(u);
        f["remark"] = u.reason;
        f["area_uncertainty"] = u.area_uncertainty;
        remarks.push_back(std::move(f));
    }
}

void area_doubt_text(const SolidMeasures& sm, std::ostream& out) {
    if (sm.area_uncertainty > kReportedVolumeUncertainty * std::abs(sm.area))
        out << "        area known only to +-" << json_number(sm.area_uncertainty)
            << ": faces whose loops the file writes across themselves\n";
}

// One line per face: its index, #id and why.
void faces_text(const std::vector<FaceNote>& notes, std::ostream& out) {
    for (const FaceNote& u : notes) {
        out << "          face " << u.face;
        if (u.step_id)
            out << " #" << *u.step_id;
        out << ": " << u.reason << "\n";
    }
}

void measures_text(const SolidMeasures& sm, std::size_t faces, const std::string& unit,
                   std::ostream& out) {
    if (sm.complete()) {
        out << "        area " << json_number(sm.area) << ", volume " << json_number(sm.volume)
            << " (lengths in " << unit << ")\n";
        area_doubt_text(sm, out);
        if (sm.volume_uncertainty > kReportedVolumeUncertainty * std::abs(sm.volume)) {
            out << "        volume known only to +-" << json_number(sm.volume_uncertainty);
            if (sm.closure > 0.0)
                out << ": the faces do not close (|sum of n dA| " << json_number(sm.closure)
                    << ": surfaces that miss their edges)";
            if (sm.doubt_volume_uncertainty > 0.0)
                out << (sm.closure > 0.0 ? ", and faces" : ": faces")
                    << " whose loops the file writes across themselves";
            out << "\n";
        }
        faces_text(sm.remarks, out);
        return;
    }
    if (sm.area_known()) {
        out << "        area " << json_number(sm.area) << ", volume unknown: " << sm.volume_unknown
            << " (lengths in " << unit << ")\n";
        area_doubt_text(sm, out);
        faces_text(sm.remarks, out);
        return;
    }
    out << "        area and volume incomplete: " << sm.unmeasured.size() << " of " << faces
        << " faces not measured (partial sums: area " << json_number(sm.area) << ", volume "
        << json_number(sm.volume) << ", lengths in " << unit << ")\n";
    faces_text(sm.unmeasured, out);
    faces_text(sm.remarks, out);
}

// The product structure, each node once: what a shared sub-assembly is, however often used.
Json assembly_json(const step::Assembly& a) {
    Json o;
    o["placements"] = a.placements;
    o["roots"] = a.roots;
    Json& nodes = o["nodes"] = Json::array();
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        const step::AssemblyNode& n = a.nodes[i];
        Json node;
        node["index"] = i;
        node["step_id"] = n.step_id;
        node["name"] = n.name;
        node["instances"] = n.instances;
        node["placements"] = n.placements;
        node["breps"] = n.breps;
        Json& uses = node["uses"] = Json::array();
        for (const step::AssemblyUse& u : n.uses) {
            Json use;
            use["node"] = u.node;
            use["via"] = u.via;
            Json& matrix = use["matrix"] = Json::array();
            const auto m = u.placement.matrix();
            for (int row = 0; row < 3; ++row)
                for (int col = 0; col < 4; ++col)
                    matrix.push_back(m(row, col));
            uses.push_back(std::move(use));
        }
        nodes.push_back(std::move(node));
    }
    return o;
}

void assembly_text(const step::Assembly& a, std::ostream& out) {
    const std::size_t uses = std::accumulate(
        a.nodes.begin(), a.nodes.end(), std::size_t{0},
        [](std::size_t n, const step::AssemblyNode& node) { return n + node.uses.size(); });
    if (uses == 0)
        return;  // a part, or parts side by side: nothing placed inside anything
    const auto shared = std::count_if(a.nodes.begin(), a.nodes.end(),
                                      [](const step::AssemblyNode& n) { return n.instances > 1; });
    out << "  assembly    " << a.nodes.size() << " representations (" << shared
        << " placed more than once), " << uses << " uses, " << a.roots.size()
        << (a.roots.size() == 1 ? " root" : " roots") << ": " << a.placements << " B-Reps placed\n";
}

}  // namespace

Json file_json(const step::ImportResult& r) {
    const analysis::measures::FaceMeasures faces(r.model, r.tolerance);
    return file_json(r, measure_import(r, faces));
}

Json file_json(const step::ImportResult& r, const ImportMeasures& im) {
    const std::vector<SolidMeasures>& measures = im.solids;
    Json o;
    o["file"] = r.file;
    o["schema"] = r.schema;
    o["length_unit_m"] = r.length_unit_m;
    o["length_unit"] = r.length_unit_name;
    o["angle_unit_rad"] = r.file_angle_unit_rad;
    o["tolerance"] = r.tolerance.linear();
    o["tolerance_from_file"] = r.tolerance_from_file;
    o["read_seconds"] = r.read_seconds;
    o["import_seconds"] = r.import_seconds;
    o["entities"] = r.entity_count;
    o["brep_entities"] = r.brep_entities;
    o["skipped_entities"] = r.skipped_entities;
    const auto by_type = [](const std::vector<std::pair<std::string, std::size_t>>& m) {
        Json t = Json::object();
        for (const auto& [type, count] : m)
            t[type] = count;
        return t;
    };
    o["skipped"] = by_type(r.skipped);
    o["unsupported"] = by_type(r.unsupported);
    o["not_brep_entities"] = r.not_brep_entities;
    o["not_brep"] = by_type(r.not_brep);
    add_import_diagnostics(o, r);
    o["solid_definitions"] = r.solid_definitions;
    o["placements"] = r.placements_total();
    o["every_placement"] = r.every_placement;
    o["assembly"] = assembly_json(r.assembly);
    Json& solids = o["solids"] = Json::array();
    for (std::size_t i = 0; i < r.solids.size(); ++i) {
        const auto& s = r.solids[i];
        const auto c = step::count_solid(r.model, s.solid);
        Json j;
        j["index"] = i;
        j["step_id"] = s.step_id;
        j["name"] = s.name;
        j["definition"] = s.solid.value();
        j["placements"] = s.placements;
        j["shells"] = c.shells;
        j["faces"] = c.faces;
        j["edges"] = c.edges;
        j["seam_edges"] = c.seam_edges;
        j["degenerate_edges"] = c.degenerate_edges;
        j["vertices"] = c.vertices;
        add_measures(j, measures[i]);
        Json& types = j["surface_types"] = Json::object();
        for (const auto& [type, count] : step::surface_type_counts(r.model, s.solid))
            types[type] = count;
        const Box b = placed_box(measures[i].box, s.placement);
        if (b.empty())
            j["bbox"] = nullptr;
        else
            j["bbox"] = {b.lo.x(), b.lo.y(), b.lo.z(), b.hi.x(), b.hi.y(), b.hi.z()};
        solids.push_back(std::move(j));
    }
    Json& free_shells = o["free_shells"] = Json::array();
    for (std::size_t i = 0; i < r.free_shells.size(); ++i) {
        const auto& s = r.free_shells[i];
        const auto c = step::count_shell(r.model, s.shell);
        Json j;
        j["index"] = i;
        j["step_id"] = s.step_id;
        j["placements"] = s.placements;
        j["closed"] = r.model.shell(s.shell).closed;
        j["faces"] = c.faces;
        j["edges"] = c.edges;
        j["seam_edges"] = c.seam_edges;
        j["vertices"] = c.vertices;
        free_shells.push_back(std::move(j));
    }
    return o;
}

void file_text(const step::ImportResult& r, std::ostream& out) {
    const analysis::measures::FaceMeasures faces(r.model, r.tolerance);
    file_text(r, measure_import(r, faces), out);
}

void file_text(const step::ImportResult& r, const ImportMeasures& im, std::ostream& out) {
    const std::vector<SolidMeasures>& measures = im.solids;
    out << r.file << "\n";
    if (!r.source.empty() && r.source != r.file)  // a native file
        out << "  converted   from " << r.source << " (brepscope native file)\n";
    out << "  schema      " << (r.schema.empty() ? "(none)" : r.schema) << "\n";
    out << "  units       " << r.length_unit_name << " (" << json_number(r.length_unit_m)
        << " m), angles " << json_number(r.file_angle_unit_rad) << " rad\n";
    out << "  tolerance   " << json_number(r.tolerance.linear())
        << (r.tolerance_from_file ? "" : " (default)") << "\n";
    out << "  timings     read " << json_number(r.read_seconds) << " s, import "
        << json_number(r.import_seconds) << " s\n";
    out << "  entities    " << r.entity_count << " (" << r.brep_entities << " B-Rep mapped, "
        << r.skipped_entities << " shape skipped, " << r.not_brep_entities
        << " not B-Rep: presentation, PMI, product data)\n";
    if (r.every_placement)
        out << "  solids      " << r.solids.size() << " placed, " << r.solid_definitions
            << " definitions; " << r.free_shells.size() << " free shells\n";
    else
        out << "  solids      " << r.solids.size() << " listed, each definition once, of "
            << r.placements_total() << " placed B-Reps; " << r.solid_definitions << " definitions; "
            << r.free_shells.size() << " free shells\n";
    assembly_text(r.assembly, out);
    for (std::size_t i = 0; i < r.solids.size(); ++i) {
        const auto& s = r.solids[i];
        const auto c = step::count_solid(r.model, s.solid);
        out << "    [" << i << "] #" << s.step_id << " " << json_string(s.name) << ": " << c.shells
            << " shells, " << c.faces << " faces, " << c.edges << " edges (+" << c.seam_edges
            << " seam, " << c.degenerate_edges << " degenerate), " << c.vertices << " vertices";
        if (!r.every_placement)
            out << "; placed " << s.placements << " times, listed at the first";
        out << "\n";
        measures_text(measures[i], c.faces, r.length_unit_name, out);
    }
    if (!r.skipped.empty()) {
        out << "  shape skipped (by type):";
        std::size_t shown = 0;
        for (const auto& [name, count] : r.skipped) {
            out << (shown++ % 4 == 0 ? "\n    " : ", ") << name << " " << count;
        }
        out << "\n";
    }
    import_diagnostics_text(r, out);
}

int run_info(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    bool json = false, mm = false, definitions = false;
    std::vector<std::string_view> files;
    for (const std::string_view a : args) {
        if (a == "--json")
            json = true;
        else if (a == "--mm")
            mm = true;
        else if (a == "--definitions")
            definitions = true;
        else if (!a.empty() && a[0] == '-') {
            err << "brepscope info: unknown option '" << a
                << "'\nusage: brepscope info FILE... [--json] [--mm] [--definitions]\n";
            return 2;
        } else
            files.push_back(a);
    }
    if (files.empty()) {
        err << "usage: brepscope info FILE... [--json] [--mm] [--definitions]\n";
        return 2;
    }
    int rc = 0;
    for (const std::string_view f : files) {
        step::ImportOptions opt;
        if (mm)
            opt.target_length_unit_m = 1e-3;
        if (definitions)
            opt.placements = step::PlacementListing::first;
        const step::ImportResult r = step::import_file(std::string(f), opt);
        const analysis::measures::FaceMeasures faces(r.model, r.tolerance);
        const ImportMeasures m = measure_import(r, faces);
        if (json)
            out << json_text(file_json(r, m)) << "\n";
        else
            file_text(r, m, out);
        rc = worse_exit_code(rc, import_exit_code(r));
        if (!measures_complete(m))
            rc = worse_exit_code(rc, kExitIncomplete);
    }
    return rc;
}

}  // namespace brepscope::cli
