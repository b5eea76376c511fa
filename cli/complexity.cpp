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
#include "brepscope/analysis/measures/tessellation.hpp"
#include "brepscope/step/import.hpp"
#include "import_report.hpp"
#include "info.hpp"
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

template <class T, class F>
std::string json_list(const std::vector<T>& v, F&& f) {
    std::string o = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i)
            o += ", ";
        o += f(v[i]);
    }
    return o + "]";
}

std::string json_point(const Point3& p) {
    return "[" + json_number(p.x()) + ", " + json_number(p.y()) + ", " + json_number(p.z()) + "]";
}

std::string item_json(const NegativeItem& it, const Transform& placement) {
    std::string o = "{";
    bool first = true;
    for (const auto& [kind, ids] : grouped(it)) {
        o += (first ? "" : ", ") + json_string(plural(kind)) + ": " +
             json_list(ids, [](std::uint32_t i) { return std::to_string(i); });
        first = false;
    }
    o += std::string(first ? "" : ", ") + "\"step_ids\": " +
         json_list(it.step_ids, [](std::int64_t i) { return std::to_string(i); });
    if (!it.kind.empty())
        o += ", \"kind\": " + json_string(it.kind);
    o += ", \"value\": " + (it.value ? json_number(*it.value) : std::string("null"));
    o += ", \"at\": " + (it.at ? json_point(placement * *it.at) : std::string("null"));
    if (!it.message.empty())
        o += ", \"message\": " + json_string(it.message);
    return o + "}";
}

std::string faces_json(const std::vector<topology::FaceId>& fs) {
    return json_list(fs, [](topology::FaceId f) { return std::to_string(f.value()); });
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

std::string solid_json(std::size_t index, const Entry& en, const ComplexityCliOptions& o) {
    std::string j = "{\"index\": " + std::to_string(index);
    j += ", \"step_id\": " + std::to_string(en.placed->step_id);
    j += ", \"name\": " + json_string(en.placed->name);
    j += ", \"definition\": " + std::to_string(en.placed->solid.value());
    j += ", \"placements\": " + std::to_string(en.placed->placements);
    if (o.timing)
        j += ", \"seconds\": " + json_number(en.seconds);
    j += ", \"encloses_region\": " + std::string(en.enclosure.empty() ? "true" : "false");
    if (!en.enclosure.empty())
        j += ", \"enclosure_problem\": " + json_string(en.enclosure);
    // Complete: an answer over every face of the solid, nothing left unmeasured.
    const bool complete = en.result && en.result->negative.unmeasured.empty();
    j += ", \"complete\": " + std::string(complete ? "true" : "false");
    if (!en.result)
        return j + ", \"error\": " + json_string(en.error) + "}";
    const SolidComplexity& c = *en.result;
    const auto& b = c.base;
    j += ", \"C\": " + json_number(c.complexity.c);
    j += ", \"log10_C\": " + json_number(c.complexity.log10_c);
    j += ", \"verdict\": " + json_string(analysis::verdict(c));
    j += ", \"topology\": {\"faces\": " + std::to_string(b.faces) +
         ", \"edges\": " + std::to_string(b.edges) +
         ", \"seam_edges\": " + std::to_string(b.seam_edges) +
         ", \"degenerate_edges\": " + std::to_string(b.degenerate_edges) + "}";
    j += ", \"base\": {\"inverse_topology\": " + json_number(b.metrics.inverse_topology_count);
    j += ", \"sweep_detection\": " + json_number(b.metrics.sweep_detection);
    j += ", \"cartesian_edges\": " + json_number(b.metrics.cartesian_edges);
    j += ", \"cartesian_edge_count\": " + std::to_string(b.cartesian_edge_count);
    j += ", \"cartesian_ratio\": " + json_number(b.cartesian_ratio);
    j += ", \"weights\": {\"inverse_topology\": " + json_number(analysis::kInverseTopologyWeight) +
         ", \"sweep_detection\": " + json_number(analysis::kSweepDetectionWeight) +
         ", \"cartesian_edges\": " + json_number(b.cartesian_weight) + "}}";
    const auto& sw = b.sweep;
    j += ", \"sweep\": {\"sweepable\": " + std::string(sw.sweepable ? "true" : "false");
    j += ", \"primitive\": " + (sw.primitive == analysis::Primitive::none
                                    ? std::string("null")
                                    : json_string(analysis::to_string(sw.primitive)));
    j += ", \"reason\": " + json_string(sw.reason);
    j += ", \"partial\": " + std::string(sw.partial ? "true" : "false");
    j += ", \"source_faces\": " + faces_json(sw.source_faces);
    j += ", \"target_faces\": " + faces_json(sw.target_faces);
    j += ", \"chains\": " +
         json_list(sw.chains, [](const analysis::SweepChain& ch) { return faces_json(ch.faces); });
    j += "}";
    const auto& n = c.negative;
    const auto lists = metric_lists(n);
    j += ", \"negative\": {";
    for (std::size_t i = 0; i < lists.size(); ++i)
        j += (i ? ", " : "") + json_string(lists[i].key) + ": " +
             std::to_string(lists[i].items->size());
    j += ", \"small_items\": " + std::to_string(n.small_items()) + "}";
    j += ", \"negative_sum\": " + std::to_string(c.complexity.negative_sum);
    j += ", \"items\": {";
    for (std::size_t i = 0; i < lists.size(); ++i) {
        j += (i ? ", " : "") + json_string(lists[i].key) + ": " +
             json_list(*lists[i].items,
                       [&](const NegativeItem& it) { return item_json(it, en.placed->placement); });
    }
    j += "}, \"unmeasured\": " + json_list(n.unmeasured, [&](const NegativeItem& it) {
             return item_json(it, en.placed->placement);
         });
    return j + "}";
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

// analyze's symmetry axis: as given (validated by the parser), else proposed.
std::optional<Axis> analyze_axis(const ComplexityCliOptions& o) {
    std::optional<Axis> axis;
    if (!o.axis.empty())
        parse_axis_arg(o.axis, axis);
    return axis;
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

bool complexity_json(const step::ImportResult& r, double element_size,
                     const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                     std::string& j, bool with_diagnostics, bool* complete) {
    FileAnalysis fa;
    analyse(r, element_size, o, part, fa);
    if (complete != nullptr)
        *complete = fa.complete;
    j = "{\"file\": " + json_string(r.file);
    j += ", \"element_size\": " + json_number(element_size);
    j += ", \"view\": " + json_string(analysis::to_string(o.view));
    j += ", \"length_unit\": " + json_string(r.length_unit_name);
    if (o.timing)
        j += ", \"setup_seconds\": " + json_number(fa.setup_seconds);
    if (!r.has_brep()) {
        const std::string why =
            r.diagnostics.empty() ? "no B-Rep" : step::to_string(r.diagnostics.front());
        j += ", \"error\": " + json_string(why);
    }
    if (with_diagnostics)
        j += ", " + import_diagnostics_json(r);
    j += ", \"free_shells\": " + std::to_string(r.free_shells.size());
    j += ", \"solids\": [";
    for (std::size_t i = 0; i < fa.entries.size(); ++i)
        j += (i ? ", " : "") + solid_json(i, fa.entries[i], o);
    j += "]}";
    return fa.ok;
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

double default_element_size(const topology::Model& model) {
    const double diagonal = analysis::measures::model_size(model);
    return diagonal > 0.0 ? kDefaultElementSizeFraction * diagonal : 1.0;
}

AnalyzeJson analyze_json(const step::ImportResult& r, double element_size,
                         const ComplexityCliOptions& o, const analysis::PartAnalysis& part,
                         const analysis::ModelSymmetry* symmetry) {
    const ImportMeasures measures = measure_import(r, part.measures());
    std::string cx;
    bool complete = true;
    const bool ok = complexity_json(r, element_size, o, part, cx, false, &complete);
    AnalyzeJson a;
    a.json =
        "{\"info\": " + file_json(r, measures) + ", \"complexity\": " + cx + ", \"symmetry\": " +
        (symmetry ? symmetry_json(r, *symmetry) : symmetry_json(r, analyze_axis(o), &part)) + "}";
    a.exit_code = import_exit_code(r);
    if (!ok)
        a.exit_code = worse_exit_code(a.exit_code, kExitUnreadable);
    else if (!complete || !measures_complete(measures))
        a.exit_code = worse_exit_code(a.exit_code, kExitIncomplete);
    return a;
}

int run_complexity_files(const ComplexityCliOptions& options, bool with_info, std::ostream& out,
                         std::ostream& err) {
    const std::string_view command = with_info ? "analyze" : "complexity";
    const ComplexityCliOptions* o = &options;
    if (!with_info && !o->element_size) {
        err << "brepscope complexity: --element-size is required\nusage: brepscope complexity"
            << kUsageTail;
        return 2;
    }
    int rc = 0;
    for (const std::string_view f : o->files) {
        step::ImportOptions io;
        if (o->definitions)
            io.placements = step::PlacementListing::first;
        const step::ImportResult r = step::import_file(std::string(f), io);
        if (!r.has_brep()) {
            err << "brepscope " << command << ": " << f << ": no B-Rep solid could be read";
            if (!r.diagnostics.empty())
                err << " (" << step::to_string(r.diagnostics.front()) << ")";
            err << "\n";
        }
        rc = worse_exit_code(rc, import_exit_code(r));
        const double size = o->element_size ? *o->element_size : default_element_size(r.model);
        bool ok = true, complete = true;
        // One analysis state for the file: every face measured once, for the info's solid
        // measures and boxes, the validator, the complexity's small faces and sweep, and the
        // symmetry's face areas; one maximal view and one reading of its face sides for the
        // complexity and the symmetry.
        const analysis::PartAnalysis part(r.model, r.tolerance);
        part.measures().measure_all(o->threads);
        if (o->json && with_info) {
            const AnalyzeJson a = analyze_json(r, size, *o, part);
            out << a.json << "\n";
            rc = worse_exit_code(rc, a.exit_code);
            continue;
        }
        const ImportMeasures measures =
            with_info ? measure_import(r, part.measures()) : ImportMeasures{};
        if (o->json) {
            std::string j;
            ok = complexity_json(r, size, *o, part, j, true, &complete);
            out << j << "\n";
        } else {
            if (with_info)
                file_text(r, measures, out);
            ok = complexity_text(r, size, *o, part, out, !with_info, &complete);
            if (with_info)
                symmetry_text(r, analyze_axis(*o), out, &part);
        }
        if (!ok)
            rc = worse_exit_code(rc, kExitUnreadable);
        else if (!complete || (with_info && !measures_complete(measures)))
            rc = worse_exit_code(rc, kExitIncomplete);
    }
    return rc;
}

int run_complexity(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    const auto o = parse_complexity_args(args, "complexity", err);
    return o ? run_complexity_files(*o, false, out, err) : 2;
}

}  // namespace brepscope::cli
