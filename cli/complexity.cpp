#include "complexity.hpp"

#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <set>
#include <string>

#include "brepscope/analysis/complexity_report.hpp"
#include "brepscope/step/import.hpp"
#include "import_report.hpp"
#include "json.hpp"
#include "symmetry.hpp"
#include "text.hpp"

namespace brepscope::cli {

namespace {

using analysis::NegativeItem;
using analysis::SolidComplexity;
using topology::EntityKind;

// Items printed per metric in the human output unless --all.
constexpr std::size_t kShownItems = 3;

constexpr std::string_view kUsageTail =
    " FILE... --element-size S [--view maximal|file] [--json] [--all] [--timing] [--threads N]\n"
    "  [--definitions]\n";

std::string text_number(double v) {
    std::array<char, 32> buf{};
    std::snprintf(buf.data(), buf.size(), "%.6g", v);
    return buf.data();
}

std::string_view plural(EntityKind k) {
    switch (k) {
        case EntityKind::vertex:
            return "vertices";
        case EntityKind::edge:
            return "edges";
        case EntityKind::half_edge:
            return "half_edges";
        case EntityKind::loop:
            return "loops";
        case EntityKind::face:
            return "faces";
        case EntityKind::shell:
            return "shells";
        case EntityKind::solid:
            return "solids";
        case EntityKind::instance:
            return "instances";
        case EntityKind::curve:
            return "curves";
        case EntityKind::surface:
            return "surfaces";
        case EntityKind::pcurve:
            return "pcurves";
    }
    return "entities";
}

// Entity kinds in the order the item names them, each with its ids.
std::vector<std::pair<EntityKind, std::vector<std::uint32_t>>> grouped(const NegativeItem& it) {
    std::vector<std::pair<EntityKind, std::vector<std::uint32_t>>> out;
    for (const auto& e : it.entities) {
        auto pos =
            std::find_if(out.begin(), out.end(), [&](const auto& g) { return g.first == e.kind; });
        if (pos == out.end()) {
            out.push_back({e.kind, {}});
            pos = out.end() - 1;
        }
        pos->second.push_back(e.index);
    }
    return out;
}

Json json_point(const Point3& p) {
    return {p.x(), p.y(), p.z()};
}

Json item_json(const NegativeItem& it, const Transform& placement) {
    Json o;
    for (const auto& [kind, ids] : grouped(it))
        o[std::string(plural(kind))] = ids;
    o["step_ids"] = it.step_ids;
    if (!it.kind.empty())
        o["kind"] = it.kind;
    o["value"] = it.value ? Json(*it.value) : Json(nullptr);
    o["at"] = it.at ? json_point(placement * *it.at) : Json(nullptr);
    if (!it.message.empty())
        o["message"] = it.message;
    return o;
}

Json items_json(const std::vector<NegativeItem>& items, const Transform& placement) {
    Json o = Json::array();
    for (const NegativeItem& it : items)
        o.push_back(item_json(it, placement));
    return o;
}

Json faces_json(const std::vector<topology::FaceId>& fs) {
    Json o = Json::array();
    for (const topology::FaceId f : fs)
        o.push_back(f.value());
    return o;
}

// The metrics in report order, with their JSON key and text label.
struct MetricList {
    std::string_view key, label;
    const std::vector<NegativeItem>* items;
};
std::vector<MetricList> metric_lists(const analysis::NegativeMetricsResult& n) {
    return {{"small_edges", "small edges", &n.small_edges},
            {"small_faces", "small faces", &n.small_faces},
            {"close_loops", "close loops", &n.close_loops},
            {"bad_angles", "bad angles", &n.bad_angles},
            {"bad_definitions", "bad definitions", &n.bad_definitions},
            {"blend_groups", "blend groups", &n.blend_groups},
            {"tangential_intersections", "tangential intersections", &n.tangential_intersections}};
}

// One placed solid's analysis (solids placed several times share their definition's).
struct Entry {
    const step::ImportedSolid* placed = nullptr;
    const SolidComplexity* result = nullptr;
    double seconds = 0.0;
    std::string error;
    std::string enclosure;  ///< why the solid has no volume; empty when it has one
};

struct FileAnalysis {
    std::map<std::uint32_t, SolidComplexity> by_definition;
    std::map<std::uint32_t, std::string> errors;
    std::map<std::uint32_t, double> seconds;
    // By definition, as every placement of it shares them.
    std::map<std::uint32_t, std::string> enclosure;
    std::set<std::uint32_t> faceless;
    std::vector<Entry> entries;
    double setup_seconds = 0.0;
    bool ok = true;
    bool complete = true;  ///< no item left unmeasured
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void analyse(const step::ImportResult& r, double element_size, const ComplexityCliOptions& o,
             const analysis::PartAnalysis& part, FileAnalysis& fa) {
    if (r.solids.empty())
        return;
    analysis::ComplexityOptions co;
    co.element_size = element_size;
    co.view = o.view;
    co.tolerance = r.tolerance;
    co.part = &part;
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<analysis::ComplexityAnalysis> ca;
    std::string setup_error;
    try {
        ca.emplace(r.model, co);
    } catch (const std::exception& e) {
        setup_error = std::string("view or validation failed: ") + e.what();
    }
    fa.setup_seconds = seconds_since(t0);
    for (const step::ImportedSolid& s : r.solids) {
        const std::uint32_t def = s.solid.value();
        if (!fa.by_definition.count(def) && !fa.errors.count(def)) {
            const auto t1 = std::chrono::steady_clock::now();
            fa.enclosure[def] = enclosure_problem(r.model, s.solid);
            if (!has_faces(r.model, s.solid)) {
                // Nothing to mesh: no complexity to give, rather than the empty sum's.
                fa.errors[def] = "no complexity: the solid has no faces";
                fa.faceless.insert(def);
            } else if (!ca) {
                fa.errors[def] = setup_error;
            } else {
                try {
                    fa.by_definition.emplace(def, ca->analyze(s.solid));
                } catch (const std::exception& e) {
                    fa.errors[def] = std::string("analysis failed: ") + e.what();
                }
            }
            fa.seconds[def] = seconds_since(t1);
        }
        Entry en;
        en.placed = &s;
        en.enclosure = fa.enclosure[def];
        if (const auto it = fa.by_definition.find(def); it != fa.by_definition.end()) {
            en.result = &it->second;
            if (!it->second.negative.unmeasured.empty())
                fa.complete = false;
        } else {
            en.error = fa.errors[def];
            if (fa.faceless.count(def))
                fa.complete = false;  // an answer the data cannot give, not a failure
            else
                fa.ok = false;
        }
        en.seconds = fa.seconds[def];
        fa.entries.push_back(en);
    }
}

Json solid_json(std::size_t index, const Entry& en, const ComplexityCliOptions& o) {
    Json j;
    j["index"] = index;
    j["step_id"] = en.placed->step_id;
    j["name"] = en.placed->name;
    j["definition"] = en.placed->solid.value();
    j["placements"] = en.placed->placements;
    if (o.timing)
        j["seconds"] = en.seconds;
    j["encloses_region"] = en.enclosure.empty();
    if (!en.enclosure.empty())
        j["enclosure_problem"] = en.enclosure;
    // Complete: an answer over every face of the solid, nothing left unmeasured.
    j["complete"] = en.result && en.result->negative.unmeasured.empty();
    if (!en.result) {
        j["error"] = en.error;
        return j;
    }
    const SolidComplexity& c = *en.result;
    const auto& b = c.base;
    j["C"] = c.complexity.c;
    j["log10_C"] = c.complexity.log10_c;
    j["verdict"] = analysis::verdict(c);
    j["topology"] = {{"faces", b.faces},
                     {"edges", b.edges},
                     {"seam_edges", b.seam_edges},
                     {"degenerate_edges", b.degenerate_edges}};
    Json& base = j["base"];
    base["inverse_topology"] = b.metrics.inverse_topology_count;
    base["sweep_detection"] = b.metrics.sweep_detection;
    base["cartesian_edges"] = b.metrics.cartesian_edges;
    base["cartesian_edge_count"] = b.cartesian_edge_count;
    base["cartesian_ratio"] = b.cartesian_ratio;
    base["weights"] = {{"inverse_topology", analysis::kInverseTopologyWeight},
                       {"sweep_detection", analysis::kSweepDetectionWeight},
                       {"cartesian_edges", b.cartesian_weight}};
    const auto& sw = b.sweep;
    Json& sweep = j["sweep"];
    sweep["sweepable"] = sw.sweepable;
    sweep["primitive"] = sw.primitive == analysis::Primitive::none
                             ? Json(nullptr)
                             : Json(analysis::to_string(sw.primitive));
    sweep["reason"] = sw.reason;
    sweep["partial"] = sw.partial;
    sweep["source_faces"] = faces_json(sw.source_faces);
    sweep["target_faces"] = faces_json(sw.target_faces);
    Json& chains = sweep["chains"] = Json::array();
    for (const analysis::SweepChain& ch : sw.chains)
        chains.push_back(faces_json(ch.faces));
    const auto& n = c.negative;
    const auto lists = metric_lists(n);
    Json& negative = j["negative"];
    for (const MetricList& m : lists)
        negative[std::string(m.key)] = m.items->size();
    negative["small_items"] = n.small_items();
    j["negative_sum"] = c.complexity.negative_sum;
    Json& items = j["items"] = Json::object();
    for (const MetricList& m : lists)
        items[std::string(m.key)] = items_json(*m.items, en.placed->placement);
    j["unmeasured"] = items_json(n.unmeasured, en.placed->placement);
    return j;
}

std::string item_text(const NegativeItem& it, const Transform& placement) {
    std::string o;
    for (const auto& [kind, ids] : grouped(it)) {
        std::string_view name = plural(kind);
        o += (o.empty() ? "" : " ") + std::string(ids.size() == 1 ? to_string(kind) : name);
        for (std::size_t i = 0; i < ids.size(); ++i)
            o += (i ? "," : " ") + std::to_string(ids[i]);
    }
    if (!it.step_ids.empty()) {
        o += " (";
        for (std::size_t i = 0; i < it.step_ids.size(); ++i)
            o += (i ? " #" : "#") + std::to_string(it.step_ids[i]);
        o += ")";
    }
    if (!it.kind.empty())
        o += " " + it.kind;
    if (it.value)
        o += " value " + text_number(*it.value);
    if (it.at) {
        const Point3 p = placement * *it.at;
        o += " at (" + text_number(p.x()) + ", " + text_number(p.y()) + ", " + text_number(p.z()) +
             ")";
    }
    if (!it.message.empty())
        o += ": " + it.message;
    return o;
}

void solid_text(std::size_t index, const Entry& en, const ComplexityCliOptions& o,
                std::ostream& out) {
    out << "  solid [" << index << "] #" << en.placed->step_id << " "
        << json_string(en.placed->name);
    if (en.placed->placements != 1)
        out << " (placed " << en.placed->placements << " times)";
    if (o.timing)
        out << " (" << text_number(en.seconds) << " s)";
    if (!en.result) {
        out << ": " << en.error << "\n";
        return;
    }
    if (!en.enclosure.empty())
        out << "\n    no volume   " << en.enclosure;
    const SolidComplexity& c = *en.result;
    const auto& b = c.base;
    out << "\n    C           " << text_number(c.complexity.c) << " (log10 "
        << text_number(c.complexity.log10_c) << "): " << analysis::verdict(c) << "\n";
    out << "    topology    " << b.faces << " faces, " << b.edges << " edges (+" << b.seam_edges
        << " seam, " << b.degenerate_edges << " degenerate)\n";
    out << "    base        inverse topology " << text_number(b.metrics.inverse_topology_count)
        << " (w " << text_number(analysis::kInverseTopologyWeight) << "), sweep detection "
        << text_number(b.metrics.sweep_detection) << " (w "
        << text_number(analysis::kSweepDetectionWeight) << "), cartesian edges "
        << text_number(b.metrics.cartesian_edges) << " (w " << text_number(b.cartesian_weight)
        << "; " << b.cartesian_edge_count << "/" << b.edges << ")\n";
    out << "    sweep       " << (b.sweep.reason.empty() ? "-" : b.sweep.reason) << "\n";
    const auto& n = c.negative;
    out << "    negative    N1 " << n.small_items() << " (small edges " << n.small_edges.size()
        << ", small faces " << n.small_faces.size() << ", close loops " << n.close_loops.size()
        << "), bad angles " << n.bad_angles.size() << ", bad definitions "
        << n.bad_definitions.size() << ", blend groups " << n.blend_groups.size()
        << ", tangential intersections " << n.tangential_intersections.size() << "\n";
    auto list = [&](std::string_view label, const std::vector<NegativeItem>& items) {
        if (items.empty())
            return;
        out << "    " << label << " (" << items.size() << ")\n";
        const std::size_t shown = o.all ? items.size() : std::min(items.size(), kShownItems);
        for (std::size_t i = 0; i < shown; ++i)
            out << "      " << item_text(items[i], en.placed->placement) << "\n";
        if (shown < items.size())
            out << "      ... " << items.size() - shown << " more (--all)\n";
    };
    for (const MetricList& m : metric_lists(n))
        list(m.label, *m.items);
    list("not measured", n.unmeasured);
}

}  // namespace

std::optional<ComplexityCliOptions> parse_complexity_args(std::span<const std::string_view> args,
                                                          std::string_view command,
                                                          std::ostream& err) {
    ComplexityCliOptions o;
    auto usage = [&](const std::string& why) {
        err << "brepscope " << command << ": " << why << "\nusage: brepscope " << command
            << kUsageTail;
        return std::nullopt;
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        if (a == "--json") {
            o.json = true;
        } else if (a == "--all") {
            o.all = true;
        } else if (a == "--timing") {
            o.timing = true;
        } else if (a == "--definitions") {
            o.definitions = true;
        } else if (a == "--threads") {
            unsigned n = 0;
            const std::string_view v = i + 1 < args.size() ? args[i + 1] : std::string_view();
            if (!parse_exact(v, n))
                return usage("--threads needs a whole number (0: one per core)");
            o.threads = n;
            ++i;
        } else if (a == "--element-size" || a == "--view") {
            if (i + 1 >= args.size())
                return usage(std::string(a) + " needs a value");
            const std::string_view v = args[++i];
            if (a == "--view") {
                const auto view = analysis::parse_topology_view(v);
                if (!view)
                    return usage("unknown view '" + std::string(v) + "' (maximal or file)");
                o.view = *view;
            } else {
                double s = 0.0;
                if (!parse_positive(v, s))
                    return usage("the element size must be a positive number, not '" +
                                 std::string(v) + "'");
                o.element_size = s;
            }
        } else if (a == "--axis" && command == "analyze") {
            std::optional<Axis> axis;
            if (i + 1 >= args.size() || !parse_axis_arg(args[i + 1], axis))
                return usage("--axis needs ox,oy,oz,dx,dy,dz, x, y, z or auto");
            o.axis = args[++i];
        } else if (!a.empty() && a[0] == '-') {
            return usage("unknown option '" + std::string(a) + "'");
        } else {
            o.files.push_back(a);
        }
    }
    if (o.files.empty())
        return usage("no input file");
    return o;
}

Json complexity_json(const step::ImportResult& r, double element_size,
                     const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                     bool with_diagnostics, bool* ok, bool* complete) {
    FileAnalysis fa;
    analyse(r, element_size, o, part, fa);
    if (ok != nullptr)
        *ok = fa.ok;
    if (complete != nullptr)
        *complete = fa.complete;
    Json j;
    j["file"] = r.file;
    j["element_size"] = element_size;
    j["view"] = analysis::to_string(o.view);
    j["length_unit"] = r.length_unit_name;
    if (o.timing)
        j["setup_seconds"] = fa.setup_seconds;
    if (!r.has_brep())
        j["error"] = r.diagnostics.empty() ? "no B-Rep" : step::to_string(r.diagnostics.front());
    if (with_diagnostics)
        add_import_diagnostics(j, r);
    j["free_shells"] = r.free_shells.size();
    Json& solids = j["solids"] = Json::array();
    for (std::size_t i = 0; i < fa.entries.size(); ++i)
        solids.push_back(solid_json(i, fa.entries[i], o));
    return j;
}

bool complexity_json(const step::ImportResult& r, double element_size,
                     const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                     std::string& json, bool with_diagnostics, bool* complete) {
    bool ok = true;
    json = json_text(complexity_json(r, element_size, o, part, with_diagnostics, &ok, complete));
    return ok;
}

bool complexity_text(const step::ImportResult& r, double element_size,
                     const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                     std::ostream& out, bool file_line, bool* complete) {
    FileAnalysis fa;
    analyse(r, element_size, o, part, fa);
    if (complete != nullptr)
        *complete = fa.complete;
    if (file_line) {
        out << r.file << "\n";
        import_diagnostics_text(r, out);
    }
    out << "  complexity  element size " << text_number(element_size) << " " << r.length_unit_name
        << ", " << analysis::to_string(o.view) << " view";
    if (o.timing)
        out << ", view and validation " << text_number(fa.setup_seconds) << " s";
    out << "\n";
    if (r.solids.empty())
        out << "  no solid to analyse" << (r.free_shells.empty() ? "" : " (only free shells)")
            << "\n";
    for (std::size_t i = 0; i < fa.entries.size(); ++i)
        solid_text(i, fa.entries[i], o, out);
    return fa.ok;
}

step::ImportResult import_for_analysis(std::string_view file, const ComplexityCliOptions& o,
                                       std::string_view command, std::ostream& err) {
    step::ImportOptions io;
    if (o.definitions)
        io.placements = step::PlacementListing::first;
    step::ImportResult r = step::import_file(std::string(file), io);
    if (!r.has_brep()) {
        err << "brepscope " << command << ": " << file << ": no B-Rep solid could be read";
        if (!r.diagnostics.empty())
            err << " (" << step::to_string(r.diagnostics.front()) << ")";
        err << "\n";
    }
    return r;
}

int run_complexity(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    const auto o = parse_complexity_args(args, "complexity", err);
    if (!o)
        return kExitUsage;
    if (!o->element_size) {
        err << "brepscope complexity: --element-size is required\nusage: brepscope complexity"
            << kUsageTail;
        return kExitUsage;
    }
    int rc = 0;
    for (const std::string_view f : o->files) {
        const step::ImportResult r = import_for_analysis(f, *o, "complexity", err);
        rc = worse_exit_code(rc, import_exit_code(r));
        const analysis::PartAnalysis part(r.model, r.tolerance);
        part.measures().measure_all(o->threads);
        bool ok = true, complete = true;
        if (o->json)
            out << json_text(complexity_json(r, *o->element_size, *o, part, true, &ok, &complete))
                << "\n";
        else
            ok = complexity_text(r, *o->element_size, *o, part, out, true, &complete);
        if (!ok)
            rc = worse_exit_code(rc, kExitUnreadable);
        else if (!complete)
            rc = worse_exit_code(rc, kExitIncomplete);
    }
    return rc;
}

}  // namespace brepscope::cli
