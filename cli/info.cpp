#include "info.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <ostream>
#include <string>
#include <vector>

#include "brepscope/analysis/measures/bounding_box.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"

namespace brepscope::cli {

std::string json_number(double v) {
    if (!std::isfinite(v))
        return "null";
    std::array<char, 64> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    return std::string(buf.data(), res.ptr);
}

std::string json_string(std::string_view s) {
    std::string o = "\"";
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
            case '"':
                o += "\\\"";
                break;
            case '\\':
                o += "\\\\";
                break;
            case '\n':
                o += "\\n";
                break;
            case '\r':
                o += "\\r";
                break;
            case '\t':
                o += "\\t";
                break;
            default:
                if (c < 0x20) {
                    static constexpr char kHex[] = "0123456789abcdef";
                    o += "\\u00";
                    o += kHex[c >> 4];
                    o += kHex[c & 15];
                } else {
                    o += ch;
                }
        }
    }
    o += '"';
    return o;
}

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
std::string measures_json(const SolidMeasures& sm) {
    std::string o;
    if (sm.complete()) {
        o += ", \"area\": " + json_number(sm.area);
        o += ", \"area_uncertainty\": " + json_number(sm.area_uncertainty);
        o += ", \"volume\": " + json_number(sm.volume);
        o += ", \"closure\": " + json_number(sm.closure);
        o += ", \"volume_uncertainty\": " + json_number(sm.volume_uncertainty);
    } else if (sm.area_known()) {
        o += ", \"area\": " + json_number(sm.area);
        o += ", \"area_uncertainty\": " + json_number(sm.area_uncertainty);
        o += ", \"volume\": null, \"volume_unknown\": " + json_string(sm.volume_unknown);
    } else {
        o += ", \"area\": null, \"area_partial\": " + json_number(sm.area);
        o += ", \"volume\": null, \"volume_partial\": " + json_number(sm.volume);
    }
    o += ", \"measures_complete\": " + std::string(sm.complete() ? "true" : "false");
    o += ", \"unmeasured_faces\": [";
    // A face's index and #id, opening its object.
    const auto face_ref = [](std::size_t k, const FaceNote& u) {
        return std::string(k ? ", " : "") + "{\"face\": " + std::to_string(u.face) +
               ", \"step_id\": " + (u.step_id ? std::to_string(*u.step_id) : "null");
    };
    for (std::size_t k = 0; k < sm.unmeasured.size(); ++k) {
        const FaceNote& u = sm.unmeasured[k];
        o += face_ref(k, u) + ", \"reason\": " + json_string(u.reason) + "}";
    }
    o += "], \"face_remarks\": [";
    for (std::size_t k = 0; k < sm.remarks.size(); ++k) {
        const FaceNote& u = sm.remarks[k];
        o += face_ref(k, u) + ", \"remark\": " + json_string(u.reason) +
             ", \"area_uncertainty\": " + json_number(u.area_uncertainty) + "}";
    }
    return o + "]";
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
std::string assembly_json(const step::Assembly& a) {
    std::string o = "{\"placements\": " + std::to_string(a.placements) + ", \"roots\": [";
    for (std::size_t i = 0; i < a.roots.size(); ++i)
        o += (i ? ", " : "") + std::to_string(a.roots[i]);
    o += "], \"nodes\": [";
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        const step::AssemblyNode& n = a.nodes[i];
        o += std::string(i ? ", " : "") + "{\"index\": " + std::to_string(i) +
             ", \"step_id\": " + std::to_string(n.step_id) + ", \"name\": " + json_string(n.name) +
             ", \"instances\": " + std::to_string(n.instances) +
             ", \"placements\": " + std::to_string(n.placements) + ", \"breps\": [";
        for (std::size_t k = 0; k < n.breps.size(); ++k)
            o += (k ? ", " : "") + std::to_string(n.breps[k]);
        o += "], \"uses\": [";
        for (std::size_t k = 0; k < n.uses.size(); ++k) {
            const step::AssemblyUse& u = n.uses[k];
            o += std::string(k ? ", " : "") + "{\"node\": " + std::to_string(u.node) +
                 ", \"via\": " + std::to_string(u.via) + ", \"matrix\": [";
            const auto m = u.placement.matrix();
            for (int row = 0; row < 3; ++row)
                for (int col = 0; col < 4; ++col)
                    o += (row || col ? ", " : "") + json_number(m(row, col));
            o += "]}";
        }
        o += "]}";
    }
    return o + "]}";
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

bool measures_complete(const ImportMeasures& m) {
    return std::all_of(m.solids.begin(), m.solids.end(),
                       [](const SolidMeasures& s) { return s.complete(); });
}

ImportMeasures measure_import(const step::ImportResult& r,
                              const analysis::measures::FaceMeasures& faces) {
    ImportMeasures out;
    std::map<std::uint32_t, SolidMeasures> done;  // by definition: placements share it
    for (const auto& s : r.solids) {
        if (const auto hit = done.find(s.solid.value()); hit != done.end()) {
            out.solids.push_back(hit->second);
            continue;
        }
        const analysis::measures::MassTable t = faces.solid_table(s.solid);
        SolidMeasures sm;
        sm.area = t.total.area;
        sm.volume = t.total.volume;
        sm.box = faces.solid_box(s.solid);
        // What the quadrature does not resolve (its relative accuracy of the area) is no
        // opening: a torus written two ways integrates to 4e-11 and 1e-9 of 3948.
        const double closure = t.total.vector_area.norm();
        sm.closure =
            closure > analysis::measures::kDefaultRelativeAccuracy * t.total.area ? closure : 0.0;
        if (!sm.box.isEmpty()) {
            sm.volume_uncertainty = sm.closure * sm.box.diagonal().norm() / 3.0;
        }
        sm.area_uncertainty = t.total.area_uncertainty;
        sm.doubt_volume_uncertainty = t.total.volume_uncertainty;
        sm.volume_uncertainty += sm.doubt_volume_uncertainty;
        for (const auto& [face, why] : t.total.failed_faces) {
            sm.unmeasured.push_back({face.index(), r.model.source_id(topology::ref(face)), why});
        }
        for (const analysis::measures::FaceIntegrals& fi : t.faces) {
            if (fi.ok() && !fi.remark.empty()) {
                sm.remarks.push_back({fi.face.index(), r.model.source_id(topology::ref(fi.face)),
                                      fi.remark, fi.area_uncertainty});
            }
        }
        sm.volume_unknown = enclosure_problem(r.model, s.solid);
        done.emplace(s.solid.value(), sm);
        out.solids.push_back(sm);
    }
    return out;
}

std::string file_json(const step::ImportResult& r) {
    const analysis::measures::FaceMeasures faces(r.model, r.tolerance);
    return file_json(r, measure_import(r, faces));
}

std::string file_json(const step::ImportResult& r, const ImportMeasures& im) {
    const std::vector<SolidMeasures>& measures = im.solids;
    std::string o = "{";
    o += "\"file\": " + json_string(r.file);
    o += ", \"schema\": " + json_string(r.schema);
    o += ", \"length_unit_m\": " + json_number(r.length_unit_m);
    o += ", \"length_unit\": " + json_string(r.length_unit_name);
    o += ", \"angle_unit_rad\": " + json_number(r.file_angle_unit_rad);
    o += ", \"tolerance\": " + json_number(r.tolerance.linear());
    o += ", \"tolerance_from_file\": " + std::string(r.tolerance_from_file ? "true" : "false");
    o += ", \"read_seconds\": " + json_number(r.read_seconds);
    o += ", \"import_seconds\": " + json_number(r.import_seconds);
    o += ", \"entities\": " + std::to_string(r.entity_count);
    o += ", \"brep_entities\": " + std::to_string(r.brep_entities);
    o += ", \"skipped_entities\": " + std::to_string(r.skipped_entities);
    const auto by_type = [](const std::vector<std::pair<std::string, std::size_t>>& m) {
        std::string t = "{";
        for (std::size_t i = 0; i < m.size(); ++i)
            t += (i ? ", " : "") + json_string(m[i].first) + ": " + std::to_string(m[i].second);
        return t + "}";
    };
    o += ", \"skipped\": " + by_type(r.skipped);
    o += ", \"unsupported\": " + by_type(r.unsupported);
    o += ", \"not_brep_entities\": " + std::to_string(r.not_brep_entities);
    o += ", \"not_brep\": " + by_type(r.not_brep);
    o += ", " + import_diagnostics_json(r);
    o += ", \"solid_definitions\": " + std::to_string(r.solid_definitions);
    o += ", \"placements\": " + std::to_string(r.placements_total());
    o += ", \"every_placement\": " + std::string(r.every_placement ? "true" : "false");
    o += ", \"assembly\": " + assembly_json(r.assembly);
    o += ", \"solids\": [";
    for (std::size_t i = 0; i < r.solids.size(); ++i) {
        const auto& s = r.solids[i];
        const auto c = step::count_solid(r.model, s.solid);
        if (i)
            o += ", ";
        o += "{\"index\": " + std::to_string(i);
        o += ", \"step_id\": " + std::to_string(s.step_id);
        o += ", \"name\": " + json_string(s.name);
        o += ", \"definition\": " + std::to_string(s.solid.value());
        o += ", \"placements\": " + std::to_string(s.placements);
        o += ", \"shells\": " + std::to_string(c.shells);
        o += ", \"faces\": " + std::to_string(c.faces);
        o += ", \"edges\": " + std::to_string(c.edges);
        o += ", \"seam_edges\": " + std::to_string(c.seam_edges);
        o += ", \"degenerate_edges\": " + std::to_string(c.degenerate_edges);
        o += ", \"vertices\": " + std::to_string(c.vertices);
        o += measures_json(measures[i]);
        o += ", \"surface_types\": {";
        const auto st = step::surface_type_counts(r.model, s.solid);
        for (std::size_t k = 0; k < st.size(); ++k) {
            if (k)
                o += ", ";
            o += json_string(st[k].first) + ": " + std::to_string(st[k].second);
        }
        o += "}, \"bbox\": ";
        const Box b = placed_box(measures[i].box, s.placement);
        if (b.empty()) {
            o += "null";
        } else {
            o += "[" + json_number(b.lo.x()) + ", " + json_number(b.lo.y()) + ", " +
                 json_number(b.lo.z()) + ", " + json_number(b.hi.x()) + ", " +
                 json_number(b.hi.y()) + ", " + json_number(b.hi.z()) + "]";
        }
        o += "}";
    }
    o += "], \"free_shells\": [";
    for (std::size_t i = 0; i < r.free_shells.size(); ++i) {
        const auto& s = r.free_shells[i];
        const auto c = step::count_shell(r.model, s.shell);
        if (i)
            o += ", ";
        o += "{\"index\": " + std::to_string(i) + ", \"step_id\": " + std::to_string(s.step_id) +
             ", \"placements\": " + std::to_string(s.placements) +
             ", \"closed\": " + (r.model.shell(s.shell).closed ? "true" : "false") +
             ", \"faces\": " + std::to_string(c.faces) + ", \"edges\": " + std::to_string(c.edges) +
             ", \"seam_edges\": " + std::to_string(c.seam_edges) +
             ", \"vertices\": " + std::to_string(c.vertices) + "}";
    }
    o += "]}";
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
            out << file_json(r, m) << "\n";
        else
            file_text(r, m, out);
        rc = worse_exit_code(rc, import_exit_code(r));
        if (!measures_complete(m))
            rc = worse_exit_code(rc, kExitIncomplete);
    }
    return rc;
}

}  // namespace brepscope::cli
