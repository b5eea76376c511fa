#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <vector>

#include "analyze.hpp"
#include "batch_record.hpp"
#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/measures/lengths.hpp"
#include "brepscope/analysis/measures/tessellation.hpp"
#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"
#include "import_report.hpp"
#include "info.hpp"
#include "json.hpp"
#include "report_assets.hpp"
#include "sector.hpp"
#include "symmetry.hpp"
#include "text.hpp"

namespace brepscope::cli {

namespace {

namespace fs = std::filesystem;
using topology::EdgeId;
using topology::FaceId;

constexpr std::string_view kUsage =
    "usage: brepscope report FILE... -o OUT.html|DIR [--element-size S]\n"
    "         [--axis ox,oy,oz,dx,dy,dz|auto] [--three DIR]\n";
constexpr const char* kDefaultThreeDir = "/usr/share/javascript/three";

std::string base64(const void* data, std::size_t n) {
    static constexpr char kAlphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* p = static_cast<const unsigned char*>(data);
    std::string out;
    out.reserve((n + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < n; i += 3) {
        const unsigned v = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
        for (const int s : {18, 12, 6, 0})
            out += kAlphabet[(v >> s) & 63];
    }
    if (i < n) {
        const unsigned v = (p[i] << 16) | (i + 1 < n ? p[i + 1] << 8 : 0);
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

// Little-endian bytes of 16- or 32-bit values, whatever the host.
template <class T>
std::string base64_le(const std::vector<T>& v) {
    std::vector<unsigned char> bytes;
    bytes.reserve(v.size() * sizeof(T));
    for (const T x : v)
        for (std::size_t b = 0; b < sizeof(T); ++b)
            bytes.push_back(
                static_cast<unsigned char>((static_cast<std::uint64_t>(x) >> (8 * b)) & 255));
    return base64(bytes.data(), bytes.size());
}

// Positions quantised to 16 bits over a box: 6 bytes a point, under a micrometre on a
// 60 mm part, which no screen shows.
struct Quantiser {
    Point3 origin = Point3::Zero();
    Vector3 size = Vector3::Ones();
    std::uint16_t q(double x, int k) const {
        const double t = std::clamp((x - origin[k]) / size[k], 0.0, 1.0);
        return static_cast<std::uint16_t>(std::lround(t * 65535.0));
    }
    void add(const Point3& p, std::vector<std::uint16_t>& out) const {
        for (int k = 0; k < 3; ++k)
            out.push_back(q(p[k], k));
    }
};

// Numbers the page shows (areas, lengths, metric values) to 7 significant digits: the panel
// prints 6, and full precision would double the size of a large part's page.
constexpr int kShownDigits = 7;
double shown(double v) {
    if (!std::isfinite(v))
        return v;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", kShownDigits, v);
    return std::strtod(buf, nullptr);
}
void round_shown(Json& j) {
    if (j.is_number_float())
        j = shown(j.get<double>());
    else if (j.is_array() || j.is_object())
        for (Json& x : j)
            round_shown(x);
}

// A column of names as indices into a table of the names (kinds repeat by the thousand).
struct NameTable {
    Json names = Json::array();
    std::map<std::string, int> index;
    int operator()(std::string_view name) {
        auto [it, fresh] = index.emplace(std::string(name), static_cast<int>(names.size()));
        if (fresh)
            names.push_back(std::string(name));
        return it->second;
    }
};

// Sorted ids as runs [first, last]: a solid's faces and edges are mostly consecutive.
Json as_runs(const std::vector<std::uint32_t>& sorted) {
    Json runs = Json::array();
    for (std::size_t i = 0; i < sorted.size();) {
        std::size_t j = i;
        while (j + 1 < sorted.size() && sorted[j + 1] == sorted[j] + 1)
            ++j;
        runs.push_back({sorted[i], sorted[j]});
        i = j + 1;
    }
    return runs;
}

// The view's entities as the file's: a number where one file entity stands for it, a list
// where several do.
template <class Id>
Json origins_column(const std::vector<std::vector<Id>>& origins) {
    Json out = Json::array();
    for (const auto& o : origins) {
        if (o.size() == 1) {
            out.push_back(o.front().index());
            continue;
        }
        Json list = Json::array();
        for (const Id x : o)
            list.push_back(x.index());
        out.push_back(std::move(list));
    }
    return out;
}

Json optional_id(const std::optional<std::int64_t>& id) {
    return id ? Json(*id) : Json(nullptr);
}

// The geometry the page draws: each definition face's triangles and each edge's polyline
// (quantised, base64), the maximal view's faces and edges as the file's, and each placed
// solid with its placement and its faces and edges.
// The sector `sector` would cut (drawn in its solid's coordinates, quantised as the faces
// are): its triangles, the cut faces' last from `cut_from`, or why there is none.
Json sector_geometry(const SectorOutcome& s, const Tolerance& tol, const Quantiser& qz) {
    if (!s.sector)
        return {{"problem", s.problem}};
    namespace ms = analysis::measures;
    const analysis::Sector& sec = *s.sector;
    const ms::Mesh mesh = ms::tessellate(sec.model, tol);
    std::vector<char> is_cut(sec.model.face_capacity(), 0);
    for (const auto& faces : sec.cut_faces)
        for (const FaceId f : faces)
            is_cut[f.index()] = 1;
    std::vector<std::uint16_t> pos;
    for (const Point3& p : mesh.positions)
        qz.add(p, pos);
    std::vector<std::uint32_t> idx;
    std::size_t cut_from = 0;
    for (const int cut : {0, 1}) {
        if (cut)
            cut_from = idx.size() / 3;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            if (is_cut[mesh.triangle_faces[t].index()] == cut)
                idx.insert(idx.end(), mesh.triangles[t].begin(), mesh.triangles[t].end());
    }
    constexpr double kDeg = 180.0 / 3.14159265358979323846;
    Json j;
    j["solid"] = *s.solid;
    j["order"] = s.plan->order;
    j["start_deg"] = shown(sec.wedge.start * kDeg);
    j["span_deg"] = shown(sec.wedge.span * kDeg);
    j["repeats"] = s.repeats();
    j["not_repeating"] = s.plan->not_repeating ? Json(*s.plan->not_repeating) : Json(nullptr);
    j["valid"] = s.findings.empty();
    j["p"] = base64_le(pos);
    j["i"] = base64_le(idx);
    j["cut_from"] = cut_from;
    return j;
}

Json geometry(const step::ImportResult& r, const analysis::PartAnalysis& part,
              const SectorOutcome& sector) {
    const topology::Model& m = r.model;
    namespace ms = analysis::measures;
    // One sampling of the edges: their polylines and the faces' boundaries are the same.
    const ms::ModelSampling sampling = ms::sample_edges(m, r.tolerance, ms::TessellationOptions{});
    const ms::Mesh mesh = ms::tessellate(m, sampling, r.tolerance);
    Eigen::AlignedBox3d box;
    for (const Point3& p : mesh.positions)
        box.extend(p);
    for (const ms::EdgeSamples& e : sampling.edges)
        for (const ms::NodeId n : e.nodes)
            box.extend(sampling.nodes[n]);
    Quantiser qz;
    if (!box.isEmpty()) {
        qz.origin = box.min();
        qz.size = box.sizes();
        for (int k = 0; k < 3; ++k)
            if (!(qz.size[k] > 0.0))
                qz.size[k] = 1.0;  // a flat part: any span keeps its one coordinate exact
    }
    Json g;
    g["origin"] = {qz.origin.x(), qz.origin.y(), qz.origin.z()};
    g["size"] = {qz.size.x(), qz.size.y(), qz.size.z()};
    // Columns, one entry per face (and per edge below), and the points and triangles of all
    // of them in one blob each: a part of thousands of faces costs no key names per face.
    // Each face has its own vertices (faces meet at creases) and local indices.
    std::map<std::uint32_t, std::vector<std::size_t>> by_face;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        by_face[mesh.triangle_faces[t].index()].push_back(t);
    // Columns filled in place: one entry per face (per edge below).
    const auto columns = [](std::initializer_list<const char*> names) {
        Json c = Json::object();
        for (const char* n : names)
            c[n] = Json::array();
        return c;
    };
    NameTable surface_kinds;
    Json faces = columns({"id", "step_id", "surface", "area", "vertices", "triangles"});
    std::vector<std::uint16_t> pos;
    std::vector<std::uint32_t> idx;
    std::size_t widest = 0;
    for (const auto& [fi, tris] : by_face) {
        const FaceId f(fi);
        std::map<std::uint32_t, std::uint32_t> local;
        for (const std::size_t t : tris)
            for (const std::uint32_t v : mesh.triangles[t]) {
                auto [it, fresh] = local.emplace(v, static_cast<std::uint32_t>(local.size()));
                if (fresh)
                    qz.add(mesh.positions[v], pos);
                idx.push_back(it->second);
            }
        widest = std::max(widest, local.size());
        const std::optional<double> area = part.measures().area(f);
        faces["id"].push_back(fi);
        faces["step_id"].push_back(optional_id(m.source_id(topology::ref(f))));
        faces["surface"].push_back(surface_kinds(kind_name(m.face_surface(f))));
        faces["area"].push_back(area ? Json(shown(*area)) : Json(nullptr));
        faces["vertices"].push_back(local.size());
        faces["triangles"].push_back(tris.size());
    }
    faces["surface_kinds"] = std::move(surface_kinds.names);
    faces["p"] = base64_le(pos);
    faces["wide"] = widest > 65536;
    faces["i"] = widest > 65536 ? base64_le(idx)
                                : base64_le(std::vector<std::uint16_t>(idx.begin(), idx.end()));
    g["faces"] = std::move(faces);
    NameTable curve_kinds;
    Json edges = columns({"id", "step_id", "curve", "length", "points"});
    std::vector<std::uint16_t> edge_pos;
    for (const EdgeId e : m.edges()) {
        if (e.index() >= sampling.edges.size() || sampling.edges[e.index()].nodes.size() < 2)
            continue;
        for (const ms::NodeId n : sampling.edges[e.index()].nodes)
            qz.add(sampling.nodes[n], edge_pos);
        const auto& edge = m.edge(e);
        edges["id"].push_back(e.index());
        edges["step_id"].push_back(optional_id(m.source_id(topology::ref(e))));
        edges["curve"].push_back(curve_kinds(edge.curve.valid() ? kind_name(m.curve(edge.curve))
                                                                : std::string_view("degenerate")));
        edges["length"].push_back(shown(ms::edge_length(m, e)));
        edges["points"].push_back(sampling.edges[e.index()].nodes.size());
    }
    edges["curve_kinds"] = std::move(curve_kinds.names);
    edges["p"] = base64_le(edge_pos);
    g["edges"] = std::move(edges);
    // The maximal view's entities (the analyses' indices) as the file's.
    const auto& view = part.maximal_view();
    g["view"] = {{"faces", origins_column(view->face_origins)},
                 {"edges", origins_column(view->edge_origins)}};
    // Each placed solid, then each free shell, drawn at its placement.
    const auto placed = [&](std::size_t index, const std::string& name, const Transform& placement,
                            const std::vector<topology::ShellId>& shells) {
        Json js;
        js["index"] = index;
        js["name"] = name;
        const Eigen::Matrix4d mat = placement.matrix();
        js["matrix"] = std::vector<double>(mat.data(), mat.data() + 16);  // column-major
        std::vector<std::uint32_t> faces_of, edges_of;
        for (const topology::ShellId sh : shells)
            for (const FaceId f : topology::shell_faces(m, sh)) {
                faces_of.push_back(f.index());
                for (const EdgeId e : topology::face_edges(m, f))
                    edges_of.push_back(e.index());
            }
        for (auto* v : {&faces_of, &edges_of}) {
            std::sort(v->begin(), v->end());
            v->erase(std::unique(v->begin(), v->end()), v->end());
        }
        js["faces"] = as_runs(faces_of);
        js["edges"] = as_runs(edges_of);
        return js;
    };
    Json solids = Json::array();
    for (std::size_t i = 0; i < r.solids.size(); ++i)
        solids.push_back(placed(i, r.solids[i].name, r.solids[i].placement,
                                topology::solid_shells(m, r.solids[i].solid)));
    g["solids"] = std::move(solids);
    Json shells = Json::array();
    for (std::size_t i = 0; i < r.free_shells.size(); ++i)
        shells.push_back(placed(r.solids.size() + i,
                                "free shell #" + std::to_string(r.free_shells[i].step_id),
                                r.free_shells[i].placement, {r.free_shells[i].shell}));
    g["free_shells"] = std::move(shells);
    Json failed = Json::array();
    for (const auto& [f, why] : mesh.failed_faces)
        failed.push_back({f.index(), why});
    g["failed_faces"] = std::move(failed);
    g["sector"] = sector_geometry(sector, r.tolerance, qz);
    return g;
}

// Text inside a <script> element must not contain "</script" (nor, to be safe, any "</").
std::string script_safe(std::string s) {
    for (std::size_t p = s.find("</"); p != std::string::npos; p = s.find("</", p + 3))
        s.replace(p, 2, "<\\/");
    return s;
}

void replace_marker(std::string& page, std::string_view marker, const std::string& with) {
    const auto p = page.find(marker);
    if (p != std::string::npos)
        page.replace(p, marker.size(), with);
}

std::optional<std::string> read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in)
        return std::nullopt;
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The index of several reports: a sortable table and the histogram of log10 C.
std::string index_page(const std::vector<Json>& records, const std::vector<std::string>& pages) {
    std::string rows;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const Json& r = records[i];
        std::size_t faces = 0;
        std::string cs, verdicts, orders;
        double worst = 0.0;
        bool any_c = false;
        for (const Json& s : r["solids"]) {
            if (s["faces"].is_number())
                faces += s["faces"].get<std::size_t>();
            const Json& c = s["complexity"];
            if (c.contains("C") && c["C"].is_number()) {
                const double v = c["C"].get<double>();
                worst = any_c ? std::min(worst, v) : v;
                any_c = true;
            }
            if (c.contains("verdict") && c["verdict"].is_string()) {
                const std::string v = c["verdict"];
                if (verdicts.find(v) == std::string::npos)
                    verdicts += (verdicts.empty() ? "" : ", ") + v;
            }
            for (const Json& n : s["symmetry"]["groups"]) {
                const std::string o = json_text(n);
                if (("," + orders + ",").find("," + o + ",") == std::string::npos)
                    orders += (orders.empty() ? "" : ",") + o;
            }
        }
        char c_text[32] = "";
        if (any_c)
            std::snprintf(c_text, sizeof c_text, "%.4g", worst);
        rows += "<tr><td><a href=\"" + markup_escaped(pages[i]) + "\">" +
                markup_escaped(r["path"].get<std::string>()) + "</a></td><td>" +
                markup_escaped(r["status"].get<std::string>()) + "</td><td class=\"n\">" +
                std::to_string(r["solids"].size()) + "</td><td class=\"n\">" +
                std::to_string(faces) + "</td><td class=\"n\" data-v=\"" +
                (any_c ? std::string(c_text) : std::string("")) + "\">" + c_text + "</td><td>" +
                markup_escaped(verdicts) + "</td><td>" + markup_escaped(orders) + "</td></tr>\n";
    }
    std::string page(report_assets::kIndexHtml);
    replace_marker(page, "@ROWS@", rows);
    replace_marker(page, "@HISTOGRAM@", log10_c_histogram_svg(records, "log10 C of the solids"));
    for (int k = 0; k < 2; ++k)  // the title and the heading
        replace_marker(page, "@COUNT@", std::to_string(records.size()));
    return page;
}

}  // namespace

std::optional<ThreeJs> load_three(const std::string& dir, std::string& why) {
    const fs::path base(dir);
    const fs::path three = base / "build" / "three.min.js";
    const fs::path orbit = base / "examples" / "js" / "controls" / "OrbitControls.js";
    const auto a = read_text(three), b = read_text(orbit);
    if (!a || !b) {
        why = "three.js not found (" + (!a ? three.string() : orbit.string()) +
              " is missing): install Debian's libjs-three (apt-get install libjs-three), or "
              "give its directory with --three DIR or BREPSCOPE_THREE_DIR";
        return std::nullopt;
    }
    return ThreeJs{*a, *b};
}

std::string report_page(const step::ImportResult& r, const analysis::PartAnalysis& part,
                        const std::string& analysis, const ThreeJs& three,
                        const std::optional<Axis>& axis, const analysis::ModelSymmetry* symmetry) {
    Json shown_analysis = Json::parse(analysis);
    // The same file gives the same page: no run's timings in it.
    if (shown_analysis.contains("info"))
        for (const char* timing : {"read_seconds", "import_seconds"})
            shown_analysis["info"].erase(timing);
    round_shown(shown_analysis);
    // Written as the commands' JSON is (json_text), so a number on the page reads as it
    // does in `analyze --json`.
    Json data = Json::object();
    data["title"] = r.file;
    data["analysis"] = std::move(shown_analysis);
    data["geometry"] =
        geometry(r, part, part_sector(r, axis, std::nullopt, std::nullopt, &part, symmetry));
    std::string page(report_assets::kPageHtml);
    replace_marker(page, "@TITLE@", markup_escaped(fs::path(r.file).filename().string()));
    replace_marker(page, "/*@CSS@*/", std::string(report_assets::kReportCss));
    replace_marker(page, "@DATA@", script_safe(json_text(data)));
    replace_marker(page, "/*@THREE@*/", script_safe(three.three));
    replace_marker(page, "/*@ORBIT@*/", script_safe(three.orbit_controls));
    replace_marker(page, "/*@APP@*/", script_safe(std::string(report_assets::kReportJs)));
    return page;
}

int run_report(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    std::vector<std::string_view> files;
    std::string output, three_dir;
    std::optional<double> element_size;
    ComplexityCliOptions o;  // what each file is analysed with: analyze's, every item listed
    o.json = true;
    o.all = true;
    const auto usage = [&](const std::string& why) {
        err << "brepscope report: " << why << "\n" << kUsage;
        return kExitUsage;
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        const bool has_value = i + 1 < args.size();
        if (a == "-o" || a == "--element-size" || a == "--axis" || a == "--three") {
            if (!has_value)
                return usage(std::string(a) + " needs a value");
            const std::string_view v = args[++i];
            if (a == "-o") {
                output = std::string(v);
            } else if (a == "--three") {
                three_dir = std::string(v);
            } else if (a == "--axis") {
                std::optional<Axis> axis;
                if (!parse_axis_arg(v, axis))
                    return usage("--axis needs ox,oy,oz,dx,dy,dz, x, y, z or auto");
                o.axis = v;  // proposed unless given
            } else {
                double s = 0.0;
                if (!parse_positive(v, s))
                    return usage("the element size must be a positive number, not '" +
                                 std::string(v) + "'");
                element_size = s;
            }
        } else if (!a.empty() && a[0] == '-') {
            return usage("unknown option '" + std::string(a) + "'");
        } else {
            files.push_back(a);
        }
    }
    if (files.empty())
        return usage("no input file");
    if (output.empty())
        return usage("-o OUT.html (one file) or -o DIR (several) is required");
    if (three_dir.empty()) {
        const char* env = std::getenv("BREPSCOPE_THREE_DIR");
        three_dir = env && *env ? env : kDefaultThreeDir;
    }
    std::string why;
    const std::optional<ThreeJs> three = load_three(three_dir, why);
    if (!three) {
        err << "brepscope report: " << why << "\n";
        return kExitUnreadable;
    }
    const bool several = files.size() > 1;
    std::error_code ec;
    if (several && !fs::create_directories(output, ec) && ec) {
        err << "brepscope report: cannot create the directory '" << output << "'\n";
        return kExitUnreadable;
    }
    int rc = 0;
    std::vector<Json> records;
    std::vector<std::string> pages;
    std::map<std::string, int> names;
    for (const std::string_view f : files) {
        const step::ImportResult r = step::import_file(std::string(f));
        rc = worse_exit_code(rc, import_exit_code(r));
        if (!r.has_brep()) {
            err << "brepscope report: " << f << ": no B-Rep solid could be read";
            if (!r.diagnostics.empty())
                err << " (" << step::to_string(r.diagnostics.front()) << ")";
            err << "\n";
            if (!several)
                return kExitUnreadable;
            records.push_back(failed_record(
                f, "unreadable",
                r.diagnostics.empty() ? "no B-Rep" : step::to_string(r.diagnostics.front())));
            pages.push_back("");
            continue;
        }
        const analysis::PartAnalysis part(r.model, r.tolerance);
        part.measures().measure_all(0);
        std::optional<Axis> axis;  // proposed unless --axis gives one (checked above)
        if (!o.axis.empty())
            parse_axis_arg(o.axis, axis);
        // One symmetry analysis for the page's panel and for the sector it draws.
        const analysis::ModelSymmetry symmetry = analyse_symmetry(r, axis, &part);
        const AnalyzeJson analysed = analyze_json(
            r, element_size ? *element_size : default_element_size(r.model), o, part, &symmetry);
        const std::string& analysis = analysed.json;
        const int file_rc = analysed.exit_code;
        rc = worse_exit_code(rc, file_rc);
        fs::path page_path(output);
        if (several) {
            std::string stem = fs::path(std::string(f)).stem().string();
            const int seen = names[stem]++;
            if (seen)
                stem += "-" + std::to_string(seen + 1);
            page_path = fs::path(output) / (stem + ".html");
            pages.push_back(page_path.filename().string());
            records.push_back(file_record(f, Json::parse(analysis), file_rc));
        }
        std::ofstream page(page_path, std::ios::binary | std::ios::trunc);
        page << report_page(r, part, analysis, *three, axis, &symmetry);
        page.flush();
        if (!page) {
            err << "brepscope report: cannot write '" << page_path.string() << "'\n";
            return kExitUnreadable;
        }
        out << page_path.string() << ": " << f << "\n";
    }
    if (several) {
        const fs::path index = fs::path(output) / "index.html";
        std::ofstream f(index, std::ios::binary | std::ios::trunc);
        f << index_page(records, pages);
        f.flush();
        if (!f) {
            err << "brepscope report: cannot write '" << index.string() << "'\n";
            return kExitUnreadable;
        }
        out << index.string() << ": index of " << records.size() << " files\n";
    }
    return rc;
}

}  // namespace brepscope::cli
