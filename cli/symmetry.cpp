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
#include "info.hpp"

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

std::string vec(const Vector3& v) {
    return "[" + json_number(v.x()) + ", " + json_number(v.y()) + ", " + json_number(v.z()) + "]";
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

// Angles are known to the angular tolerance at best, so twelve significant digits print
// 30 degrees as 30, not 29.999999999999996.
constexpr int kDegreeDigits = 12;

std::string degrees(double rad) {
    const double d = rad * kDegreesPerRadian;
    if (!std::isfinite(d))
        return "null";
    std::array<char, 64> buf{};
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), d,
                                   std::chars_format::general, kDegreeDigits);
    return std::string(buf.data(), res.ptr);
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

std::string step_id_of(const step::ImportResult& r, const ModelSymmetry& m, FaceId view_face) {
    const auto& origins = m.view->face_origins.at(view_face.index());
    if (origins.empty())
        return "null";
    const auto id = r.model.source_id(topology::ref(origins.front()));
    return id ? std::to_string(*id) : "null";
}

std::string json(const step::ImportResult& r, const ModelSymmetry& m, bool with_diagnostics) {
    const Axis shown = analysis::canonical_axis(m.axis);
    std::string o = "{\"file\": " + json_string(r.file);
    if (with_diagnostics)
        o += ", " + import_diagnostics_json(r);
    o += ", \"axis\": {\"origin\": " + vec(shown.origin) +
         ", \"direction\": " + vec(shown.direction) + ", \"source\": \"" +
         (m.axis_proposed ? "auto" : "given") + "\"";
    const analysis::AxisFrame frame = analysis::AxisFrame::about(m.axis);
    o += ", \"angle_reference\": " + vec(frame.x);
    if (m.axis_proposed) {
        o += ", \"candidates\": " + list(m.candidates, [](const analysis::AxisCandidate& c) {
                 return "{\"origin\": " + vec(c.axis.origin) +
                        ", \"direction\": " + vec(c.axis.direction) +
                        ", \"support_area\": " + json_number(c.support_area) +
                        ", \"support_fraction\": " + json_number(c.support_fraction) +
                        ", \"faces\": " + std::to_string(c.faces) +
                        ", \"ties\": " + std::to_string(c.ties) + "}";
             });
        o += ", \"dominant\": " + std::string(m.dominant ? "true" : "false") +
             ", \"symmetric_fraction\": " + json_number(m.symmetric_fraction);
        if (!m.dominant)
            o += ", \"no_dominant_axis\": " + json_string(no_dominant_axis(m));
    }
    o += "}, \"solids\": [";
    for (std::size_t i = 0; i < m.solids.size(); ++i) {
        const analysis::SolidSymmetry& s = m.solids[i];
        if (i)
            o += ", ";
        o += "{\"index\": " + std::to_string(i);
        o += ", \"step_id\": " + std::to_string(r.solids[i].step_id);
        o += ", \"placements\": " + std::to_string(r.solids[i].placements);
        const std::string enclosure = enclosure_problem(r.model, r.solids[i].solid);
        o += ", \"encloses_region\": " + std::string(enclosure.empty() ? "true" : "false");
        if (!enclosure.empty())
            o += ", \"enclosure_problem\": " + json_string(enclosure);
        // Complete: the area fractions are over the whole solid's area.
        o += ", \"complete\": " +
             std::string(s.unmeasured_faces.empty() && s.total_area > 0.0 ? "true" : "false");
        o += ", \"faces\": " + list(s.faces, [&](const analysis::FaceSymmetry& f) {
                 return "{\"id\": " + std::to_string(f.face.value()) +
                        ", \"step_id\": " + step_id_of(r, m, f.face) + ", \"class\": \"" +
                        std::string(analysis::to_string(f.face_class)) +
                        "\", \"area\": " + json_number(f.area) + ", \"group\": " +
                        (f.group ? std::to_string(*f.group) : std::string("null")) + "}";
             });
        o += ", \"groups\": " + list(s.groups, [](const analysis::CyclicGroup& g) {
                 return "{\"n\": " + std::to_string(g.n) + ", \"step_deg\": " + degrees(g.step) +
                        ", \"full_circle\": " + (g.full_circle ? "true" : "false") +
                        ", \"regular\": " + (g.regular ? "true" : "false") +
                        ", \"self_symmetric\": " + (g.self_symmetric ? "true" : "false") +
                        ", \"order\": " + (g.order ? std::to_string(g.order) : "null") +
                        ", \"missing_deg\": " +
                        list(g.missing, [](double a) { return degrees(a); }) +
                        ", \"faces\": " + face_ids(g.faces) +
                        ", \"angles_deg\": " + list(g.angles, [](double a) { return degrees(a); }) +
                        "}";
             });
        o += ", \"patterns\": " + list(s.patterns, [](const analysis::Pattern& p) {
                 return "{\"n\": " + std::to_string(p.n) + ", \"step_deg\": " + degrees(p.step) +
                        ", \"full_circle\": " + (p.full_circle ? "true" : "false") +
                        ", \"groups\": " +
                        list(p.groups, [](std::size_t g) { return std::to_string(g); }) +
                        ", \"instances\": " + list(p.instances, face_ids) +
                        ", \"shared_edges\": " + std::to_string(p.shared_edges) +
                        ", \"span_deg\": " + degrees(p.extent.span) +
                        ", \"start_deg\": " + degrees(p.extent.start) + ", \"cut_angles_deg\": " +
                        list(p.cut_angles, [](double a) { return degrees(a); }) + "}";
             });
        o +=
            ", \"interactions\": " + list(s.interactions, [&](const analysis::Interaction& in) {
                std::string x = "{\"kind\": \"" + std::string(analysis::to_string(in.kind)) +
                                "\", \"groups\": " +
                                list(in.groups, [](std::size_t g) { return std::to_string(g); }) +
                                ", \"faces\": " + face_ids(in.faces);
                if (in.kind == analysis::Interaction::Kind::mixed_orders) {
                    x += ", \"orders\": " +
                         list(in.orders, [](std::size_t n) { return std::to_string(n); });
                    if (in.common_order > 1)
                        x +=
                            ", \"common_sector\": {\"order\": " + std::to_string(in.common_order) +
                            ", \"step_deg\": " +
                            degrees(2.0 * std::numbers::pi / static_cast<double>(in.common_order)) +
                            ", \"covers_all_groups\": " +
                            (in.common_covers_all ? "true" : "false") + "}";
                    else
                        x += ", \"common_sector\": null, \"common_sector_none\": " +
                             json_string(no_common_sector(in));
                }
                if (in.kind == analysis::Interaction::Kind::non_axisymmetric_feature) {
                    x += ", \"start_deg\": " + degrees(in.extent.start) +
                         ", \"span_deg\": " + degrees(in.extent.span) + ", \"whole_sectors\": " +
                         list(in.outside, [&](const analysis::Interaction::SectorsOutside& f) {
                             return "{\"pattern\": " + std::to_string(f.pattern) +
                                    ", \"n\": " + std::to_string(s.patterns[f.pattern].n) +
                                    ", \"count\": " + std::to_string(f.starts.size()) +
                                    ", \"start_deg\": " +
                                    list(f.starts, [](double a) { return degrees(a); }) + "}";
                         });
                }
                return x + "}";
            });
        const auto& a = s.area_fraction;
        if (s.total_area > 0.0)
            o += ", \"area_fraction\": {\"axisymmetric\": " + json_number(a.axisymmetric) +
                 ", \"pseudo_axisymmetric\": " + json_number(a.pseudo_axisymmetric) +
                 ", \"cyclic\": " + json_number(a.cyclic) +
                 ", \"non_axisymmetric\": " + json_number(a.non_axisymmetric) + "}";
        else
            o += ", \"area_fraction\": null, \"area_fraction_unknown\": " +
                 json_string(area_unknown_reason(s));
        o += ", \"total_area\": " + json_number(s.total_area);
        o += ", \"unmeasured_faces\": " + face_ids(s.unmeasured_faces) + "}";
    }
    return o + "]}";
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

std::string symmetry_json(const step::ImportResult& r, const std::optional<Axis>& axis,
                          const analysis::PartAnalysis* part, bool with_diagnostics) {
    return json(r, analyse_symmetry(r, axis, part), with_diagnostics);
}

std::string symmetry_json(const step::ImportResult& r, const ModelSymmetry& symmetry,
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
            out << json(r, m, true) << "\n";
        else
            text(r, m, true, out);
    }
    return rc;
}

}  // namespace brepscope::cli
