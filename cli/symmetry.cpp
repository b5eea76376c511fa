#include "symmetry.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/step/import.hpp"
#include "import_report.hpp"
#include "json.hpp"

namespace brepscope::cli {

namespace {

// Why a solid's area fractions cannot be given.
std::string area_unknown_reason(const analysis::SolidSymmetry& s) {
    return s.faces.empty() ? "the solid has no faces" : "none of its faces has a measured area";
}

using analysis::ModelSymmetry;
using topology::FaceId;

constexpr std::string_view kUsage =
    "usage: brepscope symmetry FILE... [--axis ox,oy,oz,dx,dy,dz|x|y|z|auto] [--json]\n"
    "  [--definitions]\n";
constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

Json vec_json(const Vector3& v) {
    return {v.x(), v.y(), v.z()};
}

// A vector as the text output writes it, [x, y, z].
std::string vec(const Vector3& v) {
    return json_text(vec_json(v));
}

template <class T, class F>
std::string list(const std::vector<T>& items, F each) {
    std::string o = "[";
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i)
            o += ", ";
        o += each(items[i]);
    }
    return o + "]";
}

std::string face_ids(const std::vector<FaceId>& faces) {
    return list(faces, [](FaceId f) { return std::to_string(f.value()); });
}

Json face_ids_json(const std::vector<FaceId>& faces) {
    Json o = Json::array();
    for (const FaceId f : faces)
        o.push_back(f.value());
    return o;
}

double degrees_of(double rad) {
    return rad * kDegreesPerRadian;
}

// An angle in degrees as the text output writes it: to kSymmetryJson's digits.
std::string degrees(double rad) {
    return json_number(degrees_of(rad), kSymmetryJson.degree_digits);
}

Json degrees_json(const std::vector<double>& rads) {
    Json o = Json::array();
    for (const double a : rads)
        o.push_back(degrees_of(a));
    return o;
}

// What a proposed axis that is not dominant says.
std::string no_dominant_axis(const ModelSymmetry& m) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "no dominant axis: %.3g %% of the area is axisymmetric or cyclic about the best "
                  "one, under the %.3g %% a symmetry needs",
                  100.0 * m.symmetric_fraction, 100.0 * analysis::kDominantAxisFraction);
    return std::string(buf) + "; no groups reported (--axis analyses about a given axis)";
}

// Why mixed orders have no common sector.
std::string no_common_sector(const analysis::Interaction& in) {
    std::string orders;
    for (const std::size_t n : in.orders)
        orders += (orders.empty() ? "" : ", ") + std::to_string(n);
    if (in.common_order == 0)
        return "no common sector: no group is a full circle (orders " + orders + ")";
    return "no common sector: the orders " + orders +
           " share no rotation but the full turn (gcd 1)";
}

Json step_id_of(const step::ImportResult& r, const ModelSymmetry& m, FaceId view_face) {
    const auto& origins = m.view->face_origins.at(view_face.index());
    if (origins.empty())
        return nullptr;
    const auto id = r.model.source_id(topology::ref(origins.front()));
    return id ? Json(*id) : Json(nullptr);
}

Json group_json(const analysis::CyclicGroup& g) {
    Json o;
    o["n"] = g.n;
    o["step_deg"] = degrees_of(g.step);
    o["full_circle"] = g.full_circle;
    o["regular"] = g.regular;
    o["self_symmetric"] = g.self_symmetric;
    o["order"] = g.order ? Json(g.order) : Json(nullptr);
    o["missing_deg"] = degrees_json(g.missing);
    o["faces"] = face_ids_json(g.faces);
    o["angles_deg"] = degrees_json(g.angles);
    return o;
}

Json pattern_json(const analysis::Pattern& p) {
    Json o;
    o["n"] = p.n;
    o["step_deg"] = degrees_of(p.step);
    o["full_circle"] = p.full_circle;
    o["groups"] = p.groups;
    Json instances = Json::array();
    for (const auto& instance : p.instances)
        instances.push_back(face_ids_json(instance));
    o["instances"] = std::move(instances);
    o["shared_edges"] = p.shared_edges;
    o["span_deg"] = degrees_of(p.extent.span);
    o["start_deg"] = degrees_of(p.extent.start);
    o["cut_angles_deg"] = degrees_json(p.cut_angles);
    return o;
}

Json interaction_json(const analysis::Interaction& in, const analysis::SolidSymmetry& s) {
    Json o;
    o["kind"] = analysis::to_string(in.kind);
    o["groups"] = in.groups;
    o["faces"] = face_ids_json(in.faces);
    if (in.kind == analysis::Interaction::Kind::mixed_orders) {
        o["orders"] = in.orders;
        if (in.common_order > 1) {
            Json common;
            common["order"] = in.common_order;
            common["step_deg"] =
                degrees_of(2.0 * std::numbers::pi / static_cast<double>(in.common_order));
            common["covers_all_groups"] = in.common_covers_all;
            o["common_sector"] = std::move(common);
        } else {
            o["common_sector"] = nullptr;
            o["common_sector_none"] = no_common_sector(in);
        }
    }
    if (in.kind == analysis::Interaction::Kind::non_axisymmetric_feature) {
        o["start_deg"] = degrees_of(in.extent.start);
        o["span_deg"] = degrees_of(in.extent.span);
        Json whole = Json::array();
        for (const analysis::Interaction::SectorsOutside& f : in.outside) {
            Json w;
            w["pattern"] = f.pattern;
            w["n"] = s.patterns[f.pattern].n;
            w["count"] = f.starts.size();
            w["start_deg"] = degrees_json(f.starts);
            whole.push_back(std::move(w));
        }
        o["whole_sectors"] = std::move(whole);
    }
    return o;
}

Json json(const step::ImportResult& r, const ModelSymmetry& m, bool with_diagnostics) {
    const Axis shown = analysis::canonical_axis(m.axis);
    Json o;
    o["file"] = r.file;
    if (with_diagnostics)
        add_import_diagnostics(o, r);
    Json axis;
    axis["origin"] = vec_json(shown.origin);
    axis["direction"] = vec_json(shown.direction);
    axis["source"] = m.axis_proposed ? "auto" : "given";
    axis["angle_reference"] = vec_json(analysis::AxisFrame::about(m.axis).x);
    if (m.axis_proposed) {
        Json candidates = Json::array();
        for (const analysis::AxisCandidate& c : m.candidates) {
            Json j;
            j["origin"] = vec_json(c.axis.origin);
            j["direction"] = vec_json(c.axis.direction);
            j["support_area"] = c.support_area;
            j["support_fraction"] = c.support_fraction;
            j["faces"] = c.faces;
            j["ties"] = c.ties;
            candidates.push_back(std::move(j));
        }
        axis["candidates"] = std::move(candidates);
        axis["dominant"] = m.dominant;
        axis["symmetric_fraction"] = m.symmetric_fraction;
        if (!m.dominant)
            axis["no_dominant_axis"] = no_dominant_axis(m);
    }
    o["axis"] = std::move(axis);
    Json solids = Json::array();
    for (std::size_t i = 0; i < m.solids.size(); ++i) {
        const analysis::SolidSymmetry& s = m.solids[i];
        Json j;
        j["index"] = i;
        j["step_id"] = r.solids[i].step_id;
        j["placements"] = r.solids[i].placements;
        const std::string enclosure = enclosure_problem(r.model, r.solids[i].solid);
        j["encloses_region"] = enclosure.empty();
        if (!enclosure.empty())
            j["enclosure_problem"] = enclosure;
        // Complete: the area fractions are over the whole solid's area.
        j["complete"] = s.unmeasured_faces.empty() && s.total_area > 0.0;
        Json faces = Json::array();
        for (const analysis::FaceSymmetry& f : s.faces) {
            Json face;
            face["id"] = f.face.value();
            face["step_id"] = step_id_of(r, m, f.face);
            face["class"] = analysis::to_string(f.face_class);
            face["area"] = f.area;
            face["group"] = f.group ? Json(*f.group) : Json(nullptr);
            faces.push_back(std::move(face));
        }
        j["faces"] = std::move(faces);
        Json groups = Json::array();
        for (const analysis::CyclicGroup& g : s.groups)
            groups.push_back(group_json(g));
        j["groups"] = std::move(groups);
        Json patterns = Json::array();
        for (const analysis::Pattern& p : s.patterns)
            patterns.push_back(pattern_json(p));
        j["patterns"] = std::move(patterns);
        Json interactions = Json::array();
        for (const analysis::Interaction& in : s.interactions)
            interactions.push_back(interaction_json(in, s));
        j["interactions"] = std::move(interactions);
        const auto& a = s.area_fraction;
        if (s.total_area > 0.0) {
            j["area_fraction"] = {{"axisymmetric", a.axisymmetric},
                                  {"pseudo_axisymmetric", a.pseudo_axisymmetric},
                                  {"cyclic", a.cyclic},
                                  {"non_axisymmetric", a.non_axisymmetric}};
        } else {
            j["area_fraction"] = nullptr;
            j["area_fraction_unknown"] = area_unknown_reason(s);
        }
        j["total_area"] = s.total_area;
        j["unmeasured_faces"] = face_ids_json(s.unmeasured_faces);
        solids.push_back(std::move(j));
    }
    o["solids"] = std::move(solids);
    return o;
}

void text(const step::ImportResult& r, const ModelSymmetry& m, bool with_file, std::ostream& out) {
    const Axis shown = analysis::canonical_axis(m.axis);
    if (with_file) {
        out << r.file << "\n";
        import_diagnostics_text(r, out);
    }
    out << "  symmetry    axis origin " << vec(shown.origin) << " direction "
        << vec(shown.direction) << (m.axis_proposed ? " (proposed" : " (given");
    if (m.axis_proposed && !m.candidates.empty()) {
        const analysis::AxisCandidate& best = m.candidates.front();
        out << ", " << json_number(100.0 * best.support_fraction) << " % of the area on it";
        if (best.ties > 0)
            out << "; " << best.ties << (best.ties == 1 ? " other axis" : " other axes")
                << " equally supported, this one first by position";
    }
    out << ")\n";
    if (!m.dominant)
        out << "  " << no_dominant_axis(m) << "\n";
    for (std::size_t i = 0; i < m.solids.size(); ++i) {
        const analysis::SolidSymmetry& s = m.solids[i];
        const auto& a = s.area_fraction;
        out << "  solid [" << i << "] #" << r.solids[i].step_id;
        if (r.solids[i].placements != 1)
            out << " (placed " << r.solids[i].placements << " times, at the first)";
        out << ": " << s.faces.size() << " faces; ";
        if (s.total_area > 0.0) {
            out << "area " << json_number(100 * a.axisymmetric) << " % axisymmetric, "
                << json_number(100 * a.pseudo_axisymmetric) << " % pseudo, "
                << json_number(100 * a.cyclic) << " % cyclic, "
                << json_number(100 * a.non_axisymmetric) << " % non-axisymmetric";
        } else {
            out << "area fractions unknown (" << area_unknown_reason(s) << ")";
        }
        if (!s.unmeasured_faces.empty())
            out << (s.total_area > 0.0 ? " of the measured area; " : ": ")
                << s.unmeasured_faces.size() << " face(s) not measured ("
                << face_ids(s.unmeasured_faces) << ")";
        out << "\n";
        if (const std::string enclosure = enclosure_problem(r.model, r.solids[i].solid);
            !enclosure.empty())
            out << "    no volume: " << enclosure << "\n";
        for (std::size_t g = 0; g < s.groups.size(); ++g) {
            const auto& gr = s.groups[g];
            out << "    group " << g << ": n " << gr.n << ", step " << degrees(gr.step) << " deg, "
                << (gr.self_symmetric ? "one self-symmetric face"
                    : gr.full_circle  ? "full circle"
                    : gr.regular      ? "partial arc"
                    : gr.order        ? "circle with gaps"
                                      : "irregular");
            if (gr.order > gr.n)
                out << " (" << gr.n << " of " << gr.order << " positions)";
            out << ", faces " << face_ids(gr.faces) << "\n";
        }
        for (const auto& p : s.patterns) {
            out << "    pattern: n " << p.n << ", " << p.instances.size() << " instances of "
                << p.groups.size() << " faces, " << p.shared_edges << " shared edges, span "
                << degrees(p.extent.span) << " deg, "
                << (p.cut_angles.empty() ? std::string("no separating half-plane")
                                         : std::to_string(p.cut_angles.size()) + " cut angles")
                << "\n";
        }
        for (const auto& in : s.interactions) {
            out << "    " << analysis::to_string(in.kind) << ": groups "
                << list(in.groups, [](std::size_t g) { return std::to_string(g); }) << ", faces "
                << face_ids(in.faces) << "\n";
            if (in.kind == analysis::Interaction::Kind::non_axisymmetric_feature) {
                out << "      spans " << degrees(in.extent.span) << " deg from "
                    << degrees(in.extent.start) << " deg";
                for (const auto& f : in.outside)
                    out << "; pattern " << f.pattern << ": " << f.starts.size() << " of "
                        << s.patterns[f.pattern].n << " sectors wholly outside it"
                        << (f.starts.empty() ? std::string()
                                             : " (from " + list(f.starts, [](double angle) {
                                                   return degrees(angle);
                                               }) + " deg)");
                out << "\n";
                continue;
            }
            if (in.kind != analysis::Interaction::Kind::mixed_orders)
                continue;
            if (in.common_order > 1)
                out << "      common sector "
                    << degrees(2.0 * std::numbers::pi / static_cast<double>(in.common_order))
                    << " deg: " << in.common_order << " copies repeat "
                    << (in.common_covers_all ? "every group" : "the full-circle groups") << "\n";
            else
                out << "      " << no_common_sector(in) << "\n";
        }
    }
}

}  // namespace

ModelSymmetry analyse_symmetry(const step::ImportResult& r, const std::optional<Axis>& axis,
                               const analysis::PartAnalysis* part) {
    std::vector<analysis::PlacedSolid> solids;
    for (const auto& s : r.solids)
        solids.push_back({s.solid, s.placement});
    analysis::SymmetryOptions o;
    o.axis = axis;
    o.part = part;
    return analysis::analyze_symmetry(r.model, solids, o, r.tolerance);
}

bool parse_axis_arg(std::string_view s, std::optional<Axis>& axis) {
    if (s == "auto") {
        axis.reset();
        return true;
    }
    if (s == "x" || s == "y" || s == "z") {  // the coordinate axes through the origin
        axis = Axis{Point3::Zero(), s == "x"   ? Vector3::UnitX()
                                    : s == "y" ? Vector3::UnitY()
                                               : Vector3::UnitZ()};
        return true;
    }
    std::array<double, 6> v{};
    std::size_t k = 0;
    const char* p = s.data();
    const char* end = s.data() + s.size();
    while (k < 6) {
        const auto res = std::from_chars(p, end, v[k]);
        if (res.ec != std::errc() || !std::isfinite(v[k]))
            return false;
        p = res.ptr;
        ++k;
        if (k < 6) {
            if (p == end || *p != ',')
                return false;
            ++p;
        }
    }
    // Scaled by its largest component first: the norm of (0, 0, 1e308) overflows.
    const Vector3 raw(v[3], v[4], v[5]);
    const double largest = raw.cwiseAbs().maxCoeff();
    if (p != end || !(largest > 0.0))
        return false;
    const Vector3 d = (raw / largest).normalized();
    if (!d.allFinite())
        return false;
    axis = Axis{Point3(v[0], v[1], v[2]), d};
    return true;
}

Json symmetry_json(const step::ImportResult& r, const std::optional<Axis>& axis,
                   const analysis::PartAnalysis* part, bool with_diagnostics) {
    return json(r, analyse_symmetry(r, axis, part), with_diagnostics);
}

Json symmetry_json(const step::ImportResult& r, const ModelSymmetry& symmetry,
                   bool with_diagnostics) {
    return json(r, symmetry, with_diagnostics);
}

void symmetry_text(const step::ImportResult& r, const std::optional<Axis>& axis, std::ostream& out,
                   const analysis::PartAnalysis* part) {
    text(r, analyse_symmetry(r, axis, part), false, out);
}

int run_symmetry(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    bool as_json = false;
    step::ImportOptions io;
    std::optional<Axis> axis;  // proposed unless --axis gives one
    std::vector<std::string_view> files;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        if (a == "--json") {
            as_json = true;
        } else if (a == "--definitions") {
            io.placements = step::PlacementListing::first;
        } else if (a == "--axis" || a.starts_with("--axis=")) {
            std::string_view value;
            if (a == "--axis") {
                if (i + 1 >= args.size()) {
                    err << "brepscope symmetry: --axis needs a value\n" << kUsage;
                    return 2;
                }
                value = args[++i];
            } else {
                value = a.substr(7);
            }
            if (!parse_axis_arg(value, axis)) {
                err << "brepscope symmetry: bad axis '" << value
                    << "' (six numbers ox,oy,oz,dx,dy,dz with a non-zero direction, x, y, z or "
                       "auto)\n"
                    << kUsage;
                return 2;
            }
        } else if (!a.empty() && a[0] == '-') {
            err << "brepscope symmetry: unknown option '" << a << "'\n" << kUsage;
            return 2;
        } else {
            files.push_back(a);
        }
    }
    if (files.empty()) {
        err << kUsage;
        return 2;
    }
    int rc = 0;
    for (const std::string_view f : files) {
        const step::ImportResult r = step::import_file(std::string(f), io);
        if (!r.has_brep()) {
            err << "brepscope symmetry: " << f << ": no B-Rep solid could be read";
            if (!r.diagnostics.empty())
                err << " (" << step::to_string(r.diagnostics.front()) << ")";
            err << "\n";
        }
        rc = worse_exit_code(rc, import_exit_code(r));
        const ModelSymmetry m = analyse_symmetry(r, axis);
        for (const analysis::SolidSymmetry& s : m.solids) {
            if (!s.unmeasured_faces.empty() || !(s.total_area > 0.0))
                rc = worse_exit_code(rc, kExitIncomplete);
        }
        if (as_json)
            out << json_text(json(r, m, true), kSymmetryJson) << "\n";
        else
            text(r, m, true, out);
    }
    return rc;
}

}  // namespace brepscope::cli
