#include "sector.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/analysis/negative_metrics.hpp"
#include "brepscope/analysis/sector.hpp"
#include "brepscope/analysis/symmetry.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/import.hpp"
#include "import_report.hpp"
#include "json.hpp"
#include "symmetry.hpp"
#include "text.hpp"

namespace brepscope::cli {

namespace {

constexpr std::string_view kUsage =
    "usage: brepscope sector FILE -o SECTOR.step [--pattern K] [--solid I] "
    "[--axis ox,oy,oz,dx,dy,dz|x|y|z|auto] [--json]\n";
constexpr double kDegrees = 180.0 / std::numbers::pi;

// An angle in degrees as the text output writes it (as kSectorJson does, but "nan" when
// there is none).
std::string deg(double rad) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", rad * kDegrees);
    return buf;
}

Json vec_json(const Vector3& v) {
    return {v.x(), v.y(), v.z()};
}

// A vector as the text output writes it, [x, y, z].
std::string vec(const Vector3& v) {
    return json_text(vec_json(v));
}

// What the command prints: the outcome, the file it read and the one it wrote.
struct Outcome : SectorOutcome {
    std::string file, output;
    bool written = false;
};

Json json(const Outcome& o) {
    Json s;
    s["file"] = o.file;
    if (o.axis) {
        Json axis;
        axis["origin"] = vec_json(o.axis->origin);
        axis["direction"] = vec_json(o.axis->direction);
        axis["source"] = o.axis_proposed ? "auto" : "given";
        s["axis"] = std::move(axis);
    }
    s["solid"] = o.solid ? Json(*o.solid) : Json();
    if (!o.sector) {
        s["sector"] = nullptr;
        s["problem"] = o.problem;
        s["faces"] = o.problem_faces;
        return s;
    }
    const analysis::SectorPlan& p = *o.plan;
    const analysis::Sector& sec = *o.sector;
    s["order"] = p.order;
    s["pattern"] = p.pattern ? Json(*p.pattern) : Json();
    s["wedge"] = {{"start_deg", sec.wedge.start * kDegrees},
                  {"span_deg", sec.wedge.span * kDegrees},
                  {"end_deg", (sec.wedge.start + sec.wedge.span) * kDegrees}};
    s["repeats"] = o.repeats();
    s["not_repeating"] = p.not_repeating ? Json(*p.not_repeating) : Json();
    s["outside_feature"] = p.outside_feature;
    s["faces_inside"] = sec.faces_inside;
    s["faces_crossed"] = sec.faces_crossed;
    s["cut_faces"] = {sec.cut_faces[0].size(), sec.cut_faces[1].size()};
    s["volume_mismatch"] = o.volume_mismatch();
    s["volume"] = {{"part", o.part_volume},
                   {"sector", o.sector_volume},
                   {"copies_relative_error", o.copies_error()}};
    s["valid"] = o.findings.empty();
    Json findings = Json::array();
    for (const topology::Diagnostic& f : o.findings)
        findings.push_back(std::string(topology::to_string(f.kind)) + ": " + f.message);
    s["findings"] = std::move(findings);
    s["input_findings"] = o.input_findings;
    s["output"] = o.written ? Json(o.output) : Json();
    return s;
}

void text(const Outcome& o, std::ostream& out) {
    out << o.file << "\n";
    if (o.axis)
        out << "  axis        origin " << vec(o.axis->origin) << " direction "
            << vec(o.axis->direction) << (o.axis_proposed ? " (proposed)" : " (given)") << "\n";
    if (!o.sector) {
        out << "  no sector   " << o.problem;
        if (!o.problem_faces.empty()) {
            out << " (faces";
            for (const std::string& f : o.problem_faces)
                out << " " << f;
            out << ")";
        }
        out << "\n";
        return;
    }
    const analysis::SectorPlan& p = *o.plan;
    const analysis::Sector& sec = *o.sector;
    out << "  sector      solid [" << *o.solid << "], " << deg(sec.wedge.span) << " deg (1 of "
        << p.order << "), between the half-planes at " << deg(sec.wedge.start) << " and "
        << deg(sec.wedge.start + sec.wedge.span) << " deg";
    if (p.pattern)
        out << ", holding an instance of pattern " << *p.pattern;
    out << "\n";
    if (p.not_repeating) {
        out << "  not whole   the part does not repeat every " << deg(sec.wedge.span)
            << " deg: " << *p.not_repeating << "; "
            << (p.outside_feature
                    ? "this is a whole sector outside the non-axisymmetric feature's span"
                    : "this sector does not stand for the whole part")
            << "\n";
    }
    out << "  faces       " << sec.faces_inside << " inside, " << sec.faces_crossed
        << " crossed and trimmed, " << sec.cut_faces[0].size() << " + " << sec.cut_faces[1].size()
        << " cut faces\n";
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "  volume      sector %.10g of %.10g (%zu x sector - part: %.3g relative)\n",
                  o.sector_volume, o.part_volume, p.order, o.copies_error());
    out << buf;
    if (o.volume_mismatch())
        out << "  wrong       " << p.order
            << " copies of this sector do not make up the part although the part repeats: the "
               "cut lost or added material here; do not use it\n";
    if (o.findings.empty()) {
        out << "  valid       yes (the validator finds nothing)\n";
    } else {
        out << "  valid       no: " << o.findings.size() << " findings, the first "
            << topology::to_string(o.findings.front().kind) << ": " << o.findings.front().message;
        if (o.input_findings)
            out << " (the input has " << o.input_findings
                << " findings itself: brepscope check FILE lists them)";
        out << "\n";
    }
    if (o.written)
        out << "  written     " << o.output << "\n";
}

}  // namespace

bool SectorOutcome::volume_mismatch() const {
    return sector && repeats() && !(std::abs(copies_error()) <= kCopiesTolerance);
}

double SectorOutcome::copies_error() const {
    return plan ? sector_volume * static_cast<double>(plan->order) / part_volume - 1.0
                : std::nan("");
}

SectorOutcome part_sector(const step::ImportResult& r, const std::optional<Axis>& axis,
                          std::optional<std::size_t> pattern,
                          std::optional<std::size_t> solid_index,
                          const analysis::PartAnalysis* part,
                          const analysis::ModelSymmetry* symmetry) {
    SectorOutcome o;
    std::optional<analysis::ModelSymmetry> computed;
    if (!symmetry)
        symmetry = &computed.emplace(analyse_symmetry(r, axis, part));
    const analysis::ModelSymmetry& m = *symmetry;
    o.axis = analysis::canonical_axis(m.axis);
    o.axis_proposed = m.axis_proposed;
    if (m.solids.empty()) {
        o.problem = "the file has no solid";
        return o;
    }
    if (!m.dominant) {
        o.problem =
            "no dominant axis: too little of the part is axisymmetric or cyclic about "
            "any axis (--axis cuts about a given one)";
        return o;
    }
    // The solid: the one asked for, else the first with a full-circle group.
    o.solid = solid_index;
    for (std::size_t i = 0; i < m.solids.size() && !o.solid; ++i)
        for (const analysis::CyclicGroup& g : m.solids[i].groups)
            if (g.full_circle && !o.solid)
                o.solid = i;
    if (!o.solid)
        o.solid = 0;
    const std::size_t si = *o.solid;
    analysis::SectorProblem why;
    o.plan = analysis::plan_sector(m.solids.at(si), pattern, &why);
    if (!o.plan) {
        o.problem = why.reason;
        return o;
    }
    if (o.plan->not_repeating && !o.plan->features.empty()) {
        std::string ids;
        for (const topology::FaceId vf : o.plan->features)
            for (const topology::FaceId f : m.view->face_origins.at(vf.index()))
                if (const auto id = r.model.source_id(topology::ref(f)))
                    ids += (ids.empty() ? "" : ", ") + ("#" + std::to_string(*id));
        if (!ids.empty())
            *o.plan->not_repeating += " (" + ids + ")";
    }
    const topology::SolidId solid = r.solids.at(si).solid;
    const Axis local = m.axis.transformed(r.solids.at(si).placement.inverse());
    analysis::SectorResult cut =
        analysis::cut_planned_sector(r.model, solid, local, *o.plan, r.tolerance);
    if (!cut.sector) {
        o.problem = cut.problem.reason;
        for (const topology::FaceId f : cut.problem.faces) {
            const auto id = r.model.source_id(topology::ref(f));
            o.problem_faces.push_back(id ? "#" + std::to_string(*id)
                                         : "face " + std::to_string(f.value()));
        }
        return o;
    }
    o.sector = std::move(cut.sector);
    o.part_volume = analysis::measures::solid_mass_properties(r.model, solid, r.tolerance).volume;
    o.sector_volume =
        analysis::measures::solid_mass_properties(o.sector->model, o.sector->solid, r.tolerance)
            .volume;
    o.findings = analysis::validate_for_complexity(o.sector->model, r.tolerance);
    if (!o.findings.empty())
        o.input_findings = analysis::validate_for_complexity(r.model, r.tolerance).size();
    return o;
}

int run_sector(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    bool as_json = false;
    std::optional<Axis> axis;
    std::optional<std::size_t> pattern, solid_index;
    std::string file, output;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        auto value = [&](std::string_view& v) {
            if (i + 1 >= args.size()) {
                err << "brepscope sector: " << a << " needs a value\n" << kUsage;
                return false;
            }
            v = args[++i];
            return true;
        };
        std::string_view v;
        if (a == "--json") {
            as_json = true;
        } else if (a == "-o") {
            if (!value(v))
                return kExitUsage;
            output = std::string(v);
        } else if (a == "--axis") {
            if (!value(v))
                return kExitUsage;
            if (!parse_axis_arg(v, axis)) {
                err << "brepscope sector: bad axis '" << v << "'\n" << kUsage;
                return kExitUsage;
            }
        } else if (a == "--pattern" || a == "--solid") {
            if (!value(v))
                return kExitUsage;
            std::size_t n = 0;
            if (!parse_exact(v, n)) {
                err << "brepscope sector: " << a << " needs a count, not '" << v << "'\n" << kUsage;
                return kExitUsage;
            }
            (a == "--pattern" ? pattern : solid_index) = n;
        } else if (!a.empty() && a[0] == '-') {
            err << "brepscope sector: unknown option '" << a << "'\n" << kUsage;
            return kExitUsage;
        } else if (file.empty()) {
            file = std::string(a);
        } else {
            err << "brepscope sector: one file at a time\n" << kUsage;
            return kExitUsage;
        }
    }
    if (file.empty() || output.empty()) {
        err << kUsage;
        return kExitUsage;
    }

    const step::ImportResult r = step::import_file(file);
    if (!r.has_brep()) {
        err << "brepscope sector: " << file << ": no B-Rep solid could be read";
        if (!r.diagnostics.empty())
            err << " (" << step::to_string(r.diagnostics.front()) << ")";
        err << "\n";
        return kExitUnreadable;
    }
    if (solid_index && *solid_index >= r.solids.size()) {
        err << "brepscope sector: " << file << " has " << r.solids.size() << " solids, no solid "
            << *solid_index << "\n";
        return kExitUsage;
    }
    int rc = import_exit_code(r);
    Outcome o;
    static_cast<SectorOutcome&>(o) = part_sector(r, axis, pattern, solid_index);
    o.file = file;
    o.output = output;
    auto finish = [&] {
        if (as_json)
            out << json_text(json(o), kSectorJson) << "\n";
        else
            text(o, out);
        return rc;
    };
    if (!o.sector) {
        rc = worse_exit_code(rc, kExitIncomplete);
        return finish();
    }
    if (!o.findings.empty() || o.plan->not_repeating || o.volume_mismatch())
        rc = worse_exit_code(rc, kExitIncomplete);
    analysis::Sector& sec = *o.sector;
    const Transform placement = r.solids.at(*o.solid).placement;
    // One sector, where the chosen placed solid stands: not at every placement of an
    // assembly that uses the part several times.
    const std::vector<topology::InstanceId> uses(sec.model.instances().begin(),
                                                 sec.model.instances().end());
    for (const topology::InstanceId i : uses)
        sec.model.remove_instance(i);
    if (!placement.isApprox(Transform::Identity()))
        sec.model.add_instance(sec.solid, placement, "sector");
    step::WriteOptions wo;
    wo.length_unit_m = r.length_unit_m;
    wo.tolerance = r.tolerance;
    wo.product_name = "sector";
    wo.file_name = std::filesystem::path(output).filename().string();
    try {
        step::write(sec.model, output, step::Schema::ap214, wo);
        o.written = true;
    } catch (const std::exception& e) {
        err << "brepscope sector: " << e.what() << "\n";
        rc = worse_exit_code(rc, kExitUnreadable);
    }
    return finish();
}

}  // namespace brepscope::cli
