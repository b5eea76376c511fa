// Open CASCADE's reading of a library of STEP files, as reference records in the schema of
// ../shared/corpus/reference-occt.jsonl (one JSON line per file):
//
//   compare_occt --reference OUT.jsonl [--resume] [--timeout CPU_S] [--wall-factor F]
//                [--memory-mb M] [--jobs N] [--interleave]
//                [--eps E] [--mesh REL] [--faces] [--check] FILE|DIR...
//
// A folder is walked recursively; a record's "file" is its path relative to the folder named
// on the command line (a file named directly keeps the path as given). Each file is read by
// this program re-run as `--reference-child` in a fresh process with an address-space limit,
// a CPU-time limit (--timeout) and a wall-clock one (--wall-factor times it; the CPU limit
// is the one that decides on a shared machine, where a child may wait for a core for longer
// than it computes), so that a crash, an exhausted memory or a hang inside OCCT
// becomes that file's record ("status": "crash" / "timeout" / "error") and never stops a run
// of several hours. Records are appended as they finish (a killed run loses at most the
// files in flight) and `--resume` skips every file OUT already has; at the end OUT is
// rewritten sorted by "file", one record per file, so that two complete runs give the same
// bytes. --interleave reads the folders' files round robin, so that a run stopped early
// holds a sample of every folder. The per-file times, which are not deterministic, go to
// OUT.times.tsv instead.
//
// Per solid (TopExp_Explorer order over the transferred shape, assemblies expanded):
// distinct faces, edges (seam and degenerate edges counted apart: a seam is an edge closed
// on one of its faces, BRep_Tool::IsClosed), vertices, and BRepGProp's adaptive area and
// volume to --eps (1e-9, as the shared reference). --mesh REL adds the same integrals on
// BRepMesh's triangulation at relative deflection REL ("area_mesh", "volume_mesh"): a second
// method, independent of OCCT's surface quadrature, to decide which side of a disagreement
// is wrong. --faces adds every face's type and areas ("face_list") for looking at one file.
// --check adds BRepCheck_Analyzer's verdict on each solid ("valid"): whether Open CASCADE
// finds a file brepscope wrote (a sector) a valid solid.
#include "occt_reference.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <APIHeaderSection_MakeHeader.hxx>
#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <StepData_StepModel.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_MapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <Transfer_TransientProcess.hxx>
#include <XSControl_TransferReader.hxx>
#include <XSControl_WorkSession.hxx>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace brepscope::bench {

namespace {

/// The shared reference's accuracy: BRepGProp's adaptive rule, maximal relative error.
constexpr double kDefaultEps = 1e-9;
/// CPU seconds; generous: the slowest KiCad models take OCCT tens of seconds.
constexpr double kDefaultTimeoutSeconds = 600.0;
/// The wall-clock limit, in multiples of the CPU one: only for a child that sleeps or waits
/// (a deadlock), since a busy one meets its CPU limit first.
constexpr double kDefaultWallFactor = 10.0;
/// Far above any honest import of these files (a few hundred MB), far below the machine.
constexpr long kDefaultMemoryMb = 6000;
/// The file descriptor a child writes its record to: its stdout and stderr go to /dev/null,
/// because OCCT's algorithms print to them directly, whatever the messenger says.
constexpr int kRecordFd = 3;
/// BRepMesh's angular deflection for --mesh (radians): fine enough that the triangulated
/// area of a curved face is within about 1e-4 of the exact one at REL = 1e-3.
constexpr double kMeshAngle = 0.1;

std::string json_string(const std::string& s) {
    std::string o = "\"";
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            o += '\\';
            o += ch;
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            o += buf;
        } else {
            o += ch;
        }
    }
    return o + "\"";
}

std::string json_number(double v) {
    if (!std::isfinite(v))
        return "null";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    return buf;
}

std::string json_counts(const std::map<std::string, long>& m) {
    std::string o = "{";
    for (const auto& [k, n] : m)
        o += (o.size() > 1 ? ", " : "") + json_string(k) + ": " + std::to_string(n);
    return o + "}";
}

const char* surface_kind(const TopoDS_Face& f) {
    switch (BRepAdaptor_Surface(f, false).GetType()) {
        case GeomAbs_Plane:
            return "plane";
        case GeomAbs_Cylinder:
            return "cylinder";
        case GeomAbs_Cone:
            return "cone";
        case GeomAbs_Sphere:
            return "sphere";
        case GeomAbs_Torus:
            return "torus";
        case GeomAbs_BezierSurface:
            return "bezier";
        case GeomAbs_BSplineSurface:
            return "bspline";
        case GeomAbs_SurfaceOfRevolution:
            return "revolution";
        case GeomAbs_SurfaceOfExtrusion:
            return "extrusion";
        case GeomAbs_OffsetSurface:
            return "offset";
        default:
            return "other";
    }
}

const char* curve_kind(const TopoDS_Edge& e) {
    if (BRep_Tool::Degenerated(e))
        return "degenerate";
    if (!BRep_Tool::IsGeometric(e))
        return "no_3d_curve";
    switch (BRepAdaptor_Curve(e).GetType()) {
        case GeomAbs_Line:
            return "line";
        case GeomAbs_Circle:
            return "circle";
        case GeomAbs_Ellipse:
            return "ellipse";
        case GeomAbs_Hyperbola:
            return "hyperbola";
        case GeomAbs_Parabola:
            return "parabola";
        case GeomAbs_BezierCurve:
            return "bezier";
        case GeomAbs_BSplineCurve:
            return "bspline";
        case GeomAbs_OffsetCurve:
            return "offset";
        default:
            return "other";
    }
}

std::string json_box(const TopoDS_Shape& s) {
    Bnd_Box box;
    BRepBndLib::Add(s, box, false);
    if (box.IsVoid())
        return "null";
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    return "[" + json_number(x0) + ", " + json_number(y0) + ", " + json_number(z0) + ", " +
           json_number(x1) + ", " + json_number(y1) + ", " + json_number(z1) + "]";
}

struct Integrals {
    double area = std::nan("");
    double volume = std::nan("");
    std::string problem;
};

Integrals exact_integrals(const TopoDS_Shape& solid, double eps) {
    Integrals r;
    try {
        GProp_GProps surface;
        BRepGProp::SurfaceProperties(solid, surface, eps);
        r.area = surface.Mass();
    } catch (const Standard_Failure& e) {
        r.problem = std::string("area: ") + e.GetMessageString();
    }
    try {
        GProp_GProps volume;
        BRepGProp::VolumeProperties(solid, volume, eps);
        r.volume = volume.Mass();
    } catch (const Standard_Failure& e) {
        r.problem += std::string(r.problem.empty() ? "" : "; ") + "volume: " + e.GetMessageString();
    }
    return r;
}

// On the triangulation BRepMesh left on the faces (computed before this is called).
Integrals mesh_integrals(const TopoDS_Shape& solid) {
    Integrals r;
    try {
        GProp_GProps surface, volume;
        BRepGProp::SurfaceProperties(solid, surface, false, true);
        r.area = surface.Mass();
        BRepGProp::VolumeProperties(solid, volume, false, false, true);
        r.volume = volume.Mass();
    } catch (const Standard_Failure& e) {
        r.problem = e.GetMessageString();
    }
    return r;
}

struct ChildOptions {
    double eps = kDefaultEps;
    double mesh = 0.0;  // relative deflection; 0: no mesh
    bool faces = false;
    bool check = false;
};

/// The STEP #id a transferred shape came from, or 0 (a face ShapeFix made).
using StepIdOf = std::function<long(const TopoDS_Shape&)>;

std::string solid_record(const TopoDS_Shape& solid, const ChildOptions& opt,
                         const StepIdOf& step_id) {
    TopTools_IndexedMapOfShape faces, edges, vertices, shells;
    TopExp::MapShapes(solid, TopAbs_FACE, faces);
    TopExp::MapShapes(solid, TopAbs_EDGE, edges);
    TopExp::MapShapes(solid, TopAbs_VERTEX, vertices);
    TopExp::MapShapes(solid, TopAbs_SHELL, shells);
    TopTools_MapOfShape seams;
    std::map<std::string, long> surface_types;
    for (int i = 1; i <= faces.Extent(); ++i) {
        const TopoDS_Face& f = TopoDS::Face(faces(i));
        ++surface_types[surface_kind(f)];
        for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {
            const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
            if (BRep_Tool::IsClosed(e, f))
                seams.Add(e);
        }
    }
    long plain = 0, seam = 0, degenerate = 0;
    for (int i = 1; i <= edges.Extent(); ++i) {
        const TopoDS_Edge& e = TopoDS::Edge(edges(i));
        if (BRep_Tool::Degenerated(e))
            ++degenerate;
        else if (seams.Contains(e))
            ++seam;
        else
            ++plain;
    }
    const Integrals exact = exact_integrals(solid, opt.eps);
    std::string o = "{\"shells\": " + std::to_string(shells.Extent());
    o += ", \"faces\": " + std::to_string(faces.Extent());
    o += ", \"edges\": " + std::to_string(plain);
    o += ", \"seam_edges\": " + std::to_string(seam);
    o += ", \"degenerate_edges\": " + std::to_string(degenerate);
    o += ", \"vertices\": " + std::to_string(vertices.Extent());
    o += ", \"area\": " + json_number(exact.area);
    o += ", \"volume\": " + json_number(exact.volume);
    if (!exact.problem.empty())
        o += ", \"problem\": " + json_string(exact.problem);
    if (opt.mesh > 0.0) {
        const Integrals m = mesh_integrals(solid);
        o += ", \"area_mesh\": " + json_number(m.area);
        o += ", \"volume_mesh\": " + json_number(m.volume);
    }
    o += ", \"surface_types\": " + json_counts(surface_types);
    o += ", \"bbox\": " + json_box(solid);
    if (opt.check) {
        const BRepCheck_Analyzer analyzer(solid);
        o += std::string(", \"valid\": ") + (analyzer.IsValid() ? "true" : "false");
    }
    if (opt.faces) {
        o += ", \"face_list\": [";
        for (int i = 1; i <= faces.Extent(); ++i) {
            const TopoDS_Face& f = TopoDS::Face(faces(i));
            const Integrals fe = exact_integrals(f, opt.eps);
            o += std::string(i > 1 ? ", " : "") + "{\"step_id\": " + std::to_string(step_id(f)) +
                 ", \"type\": " + json_string(surface_kind(f)) +
                 ", \"area\": " + json_number(fe.area) + ", \"volume\": " + json_number(fe.volume);
            if (opt.mesh > 0.0) {
                GProp_GProps g;
                BRepGProp::SurfaceProperties(f, g, false, true);
                o += ", \"area_mesh\": " + json_number(g.Mass());
            }
            o += "}";
        }
        o += "]";
    }
    return o + "}";
}

std::string schema_name(STEPControl_Reader& reader) {
    const Handle(StepData_StepModel) model = reader.StepModel();
    if (model.IsNull())
        return "";
    APIHeaderSection_MakeHeader header(model);
    if (!header.IsDone() || header.NbSchemaIdentifiers() < 1)
        return "";
    const Handle(TCollection_HAsciiString) id = header.SchemaIdentifiersValue(1);
    if (id.IsNull())
        return "";
    std::string s = id->ToCString();
    // "AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }": the name, as the shared reference has it.
    s = s.substr(0, s.find_first_of(" {"));
    return s;
}

std::string file_record(const std::string& path, const std::string& label,
                        const ChildOptions& opt) {
    std::string o = "{\"file\": " + json_string(label);
    STEPControl_Reader reader;
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
        return o + ", \"status\": \"read_failed\", \"occt_ok\": false}";
    const std::string schema = schema_name(reader);
    reader.TransferRoots();
    const TopoDS_Shape shape = reader.OneShape();
    if (shape.IsNull())
        return o + ", \"status\": \"no_shape\", \"occt_ok\": false, \"schema\": " +
               json_string(schema) + "}";
    long solids = 0, shells = 0, faces = 0, free_shells = 0, free_faces = 0;
    for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next())
        ++solids;
    for (TopExp_Explorer ex(shape, TopAbs_SHELL); ex.More(); ex.Next())
        ++shells;
    for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next())
        ++faces;
    for (TopExp_Explorer ex(shape, TopAbs_SHELL, TopAbs_SOLID); ex.More(); ex.Next())
        ++free_shells;
    for (TopExp_Explorer ex(shape, TopAbs_FACE, TopAbs_SHELL); ex.More(); ex.Next())
        ++free_faces;
    std::map<std::string, long> surface_types, curve_types;
    {
        TopTools_IndexedMapOfShape all_faces, all_edges;
        TopExp::MapShapes(shape, TopAbs_FACE, all_faces);
        TopExp::MapShapes(shape, TopAbs_EDGE, all_edges);
        for (int i = 1; i <= all_faces.Extent(); ++i)
            ++surface_types[surface_kind(TopoDS::Face(all_faces(i)))];
        for (int i = 1; i <= all_edges.Extent(); ++i)
            ++curve_types[curve_kind(TopoDS::Edge(all_edges(i)))];
    }
    o += ", \"status\": \"ok\", \"occt_ok\": " + std::string(solids > 0 ? "true" : "false");
    o += ", \"schema\": " + json_string(schema);
    o += ", \"solids\": " + std::to_string(solids);
    o += ", \"shells\": " + std::to_string(shells);
    o += ", \"faces\": " + std::to_string(faces);
    o += ", \"free_shells\": " + std::to_string(free_shells);
    o += ", \"free_faces\": " + std::to_string(free_faces);
    o += ", \"bbox\": " + json_box(shape);
    o += ", \"surface_types\": " + json_counts(surface_types);
    o += ", \"curve_types\": " + json_counts(curve_types);
    // The exact integrals come first: once BRepMesh has run, the faces carry triangulations.
    std::vector<TopoDS_Shape> solid_list;
    for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next())
        solid_list.push_back(ex.Current());
    const Handle(XSControl_TransferReader) transfer = reader.WS()->TransferReader();
    const Handle(StepData_StepModel) model = reader.StepModel();
    const StepIdOf step_id = [&](const TopoDS_Shape& s) -> long {
        try {
            Handle(Standard_Transient) e = transfer->EntityFromShapeResult(s, 0);
            if (e.IsNull())
                e = transfer->EntityFromShapeResult(s, -1);
            return e.IsNull() ? 0 : model->IdentLabel(e);
        } catch (const Standard_Failure&) {
            return -1;  // the transfer's map does not know the shape
        }
    };
    std::vector<std::string> per_solid;
    ChildOptions exact_only = opt;
    exact_only.mesh = 0.0;
    exact_only.faces = false;
    if (opt.mesh > 0.0 || opt.faces) {
        // BRepMesh throws on some files (NCollection_IndexedDataMap::FindKey on the KiCad
        // AMASS_XT60 connectors); the exact face integrals do not need it, so they are
        // written without the mesh's values and the record says why.
        ChildOptions with = opt;
        try {
            BRepMesh_IncrementalMesh mesher(shape, opt.mesh > 0.0 ? opt.mesh : 1e-3, true,
                                            kMeshAngle, false);
        } catch (const Standard_Failure& e) {
            with.mesh = 0.0;
            o += ", \"mesh_problem\": " + json_string(e.GetMessageString());
        }
        for (const TopoDS_Shape& s : solid_list)
            per_solid.push_back(solid_record(s, with, step_id));
    } else {
        for (const TopoDS_Shape& s : solid_list)
            per_solid.push_back(solid_record(s, exact_only, step_id));
    }
    o += ", \"per_solid\": [";
    for (std::size_t i = 0; i < per_solid.size(); ++i)
        o += (i ? ", " : "") + per_solid[i];
    return o + "]}";
}

// --- the parent -------------------------------------------------------------------------

struct Job {
    std::string label;
    std::string path;
};

struct Running {
    Job job;
    pid_t pid = -1;
    int fd = -1;
    std::string out;
    std::chrono::steady_clock::time_point start;
    bool timed_out = false;
};

struct ParentOptions {
    std::string out;
    bool resume = false;
    double timeout = kDefaultTimeoutSeconds;
    double wall_factor = kDefaultWallFactor;
    long memory_mb = kDefaultMemoryMb;
    int jobs = 1;
    bool interleave = false;
    ChildOptions child;
    std::vector<std::string> inputs;
};

bool is_step(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".stp" || ext == ".step";
}

std::vector<Job> collect(const std::vector<std::string>& inputs) {
    std::vector<Job> jobs;
    for (const std::string& in : inputs) {
        if (fs::is_directory(in)) {
            for (const auto& e : fs::recursive_directory_iterator(in)) {
                if (e.is_regular_file() && is_step(e.path()))
                    jobs.push_back(
                        {fs::relative(e.path(), in).generic_string(), e.path().string()});
            }
        } else if (fs::is_regular_file(in)) {
            jobs.push_back({in, in});
        } else {
            std::fprintf(stderr, "compare_occt: %s: no such file or folder\n", in.c_str());
        }
    }
    std::sort(jobs.begin(), jobs.end(),
              [](const Job& a, const Job& b) { return a.label < b.label; });
    return jobs;
}

/// The escaped "file" value of a record line written by this program (its first member),
/// or "" for a line that is not one (a record cut short by a killed run).
std::string record_key(const std::string& line) {
    static const std::string prefix = "{\"file\": \"";
    if (!line.starts_with(prefix) || !line.ends_with("}"))
        return "";
    std::size_t i = prefix.size();
    while (i < line.size() && line[i] != '"')
        i += line[i] == '\\' ? 2 : 1;
    return line.substr(prefix.size(), i - prefix.size());
}

std::string escaped(const std::string& label) {
    const std::string s = json_string(label);
    return s.substr(1, s.size() - 2);
}

std::vector<std::string> read_lines(const std::string& path) {
    std::vector<std::string> lines;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

Running spawn(const Job& job, const ParentOptions& opt) {
    Running r;
    r.job = job;
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        return r;
    const std::string eps = json_number(opt.child.eps);
    const std::string mesh = json_number(opt.child.mesh);
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return r;
    }
    if (pid == 0) {
        if (opt.memory_mb > 0) {
            const rlim_t bytes = static_cast<rlim_t>(opt.memory_mb) * 1024 * 1024;
            const rlimit lim{bytes, bytes};
            ::setrlimit(RLIMIT_AS, &lim);
        }
        if (opt.timeout > 0) {
            // SIGXCPU at the soft limit, SIGKILL a little later should it be caught.
            const auto cpu = static_cast<rlim_t>(std::ceil(opt.timeout));
            const rlimit lim{cpu, cpu + 5};
            ::setrlimit(RLIMIT_CPU, &lim);
        }
        ::dup2(fds[1], kRecordFd);
        const int null = ::open("/dev/null", O_RDWR);
        ::dup2(null, 0);
        ::dup2(null, 1);
        ::dup2(null, 2);
        const char* argv[] = {"compare_occt",
                              "--reference-child",
                              job.path.c_str(),
                              job.label.c_str(),
                              eps.c_str(),
                              mesh.c_str(),
                              opt.child.faces ? "1" : "0",
                              opt.child.check ? "1" : "0",
                              nullptr};
        ::execv("/proc/self/exe", const_cast<char* const*>(argv));
        ::_exit(127);
    }
    ::close(fds[1]);
    r.pid = pid;
    r.fd = fds[0];
    r.start = std::chrono::steady_clock::now();
    return r;
}

// The record of a finished child: its own line, or one saying how it ended.
std::string finish(Running& r, int status, const rusage& usage, double seconds, FILE* times) {
    std::string rec;
    std::string state;
    const std::string head = "{\"file\": " + json_string(r.job.label);
    while (!r.out.empty() && (r.out.back() == '\n' || r.out.back() == '\r'))
        r.out.pop_back();
    if (r.timed_out || (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)) {
        state = "timeout";
        rec = head + ", \"status\": \"timeout\", \"occt_ok\": false}";
    } else if (WIFSIGNALED(status)) {
        state = "crash";
        rec = head + ", \"status\": \"crash\", \"occt_ok\": false, \"signal\": " +
              std::to_string(WTERMSIG(status)) + "}";
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && record_key(r.out) != "") {
        rec = r.out;
        const auto p = rec.find("\"status\": \"");
        state = p == std::string::npos ? "?" : rec.substr(p + 11, rec.find('"', p + 11) - p - 11);
    } else {
        state = "error";
        rec = head + ", \"status\": \"error\", \"occt_ok\": false, \"exit_code\": " +
              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + "}";
    }
    const double cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    std::fprintf(times, "%s\t%s\t%.3f\t%.3f\t%.1f\n", r.job.label.c_str(), state.c_str(), seconds,
                 cpu, static_cast<double>(usage.ru_maxrss) / 1024.0);
    std::fflush(times);
    return rec;
}

int reference_usage() {
    std::fprintf(
        stderr,
        "usage: compare_occt --reference OUT.jsonl [--resume] [--timeout CPU_S] "
        "[--wall-factor F] [--interleave] "
        "[--memory-mb M] [--jobs N] [--eps E] [--mesh REL] [--faces] [--check] FILE|DIR...\n");
    return 2;
}

}  // namespace

int run_reference_child(int argc, char** argv) {
    if (argc != 8)
        return 2;
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    ChildOptions opt;
    opt.eps = std::atof(argv[4]);
    opt.mesh = std::atof(argv[5]);
    opt.faces = std::strcmp(argv[6], "1") == 0;
    opt.check = std::strcmp(argv[7], "1") == 0;
    const std::string label = argv[3];
    std::string rec;
    try {
        rec = file_record(argv[2], label, opt);
    } catch (const Standard_Failure& e) {
        rec = "{\"file\": " + json_string(label) +
              ", \"status\": \"exception\", \"occt_ok\": false, \"message\": " +
              json_string(e.GetMessageString()) + "}";
    } catch (const std::exception& e) {
        rec = "{\"file\": " + json_string(label) +
              ", \"status\": \"exception\", \"occt_ok\": false, \"message\": " +
              json_string(e.what()) + "}";
    }
    rec += "\n";
    for (std::size_t done = 0; done < rec.size();) {
        const ssize_t n = ::write(kRecordFd, rec.data() + done, rec.size() - done);
        if (n <= 0)
            return 1;
        done += static_cast<std::size_t>(n);
    }
    return 0;
}

int run_reference(int argc, char** argv) {
    ParentOptions opt;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool more = i + 1 < argc;
        if (a == "--reference" && more)
            opt.out = argv[++i];
        else if (a == "--resume")
            opt.resume = true;
        else if (a == "--timeout" && more)
            opt.timeout = std::atof(argv[++i]);
        else if (a == "--wall-factor" && more)
            opt.wall_factor = std::atof(argv[++i]);
        else if (a == "--memory-mb" && more)
            opt.memory_mb = std::atol(argv[++i]);
        else if (a == "--jobs" && more)
            opt.jobs = std::max(1, std::atoi(argv[++i]));
        else if (a == "--eps" && more)
            opt.child.eps = std::atof(argv[++i]);
        else if (a == "--mesh" && more)
            opt.child.mesh = std::atof(argv[++i]);
        else if (a == "--faces")
            opt.child.faces = true;
        else if (a == "--check")
            opt.child.check = true;
        else if (a == "--interleave")
            opt.interleave = true;
        else if (a.starts_with("--"))
            return reference_usage();
        else
            opt.inputs.push_back(a);
    }
    if (opt.out.empty() || opt.inputs.empty())
        return reference_usage();
    const std::vector<Job> all = collect(opt.inputs);
    std::set<std::string> have;
    if (opt.resume) {
        for (const std::string& line : read_lines(opt.out))
            if (const std::string k = record_key(line); !k.empty())
                have.insert(k);
    }
    std::vector<Job> todo;
    for (const Job& j : all)
        if (!have.contains(escaped(j.label)))
            todo.push_back(j);
    if (opt.interleave) {
        // Round robin over the folders (the first file of each, then the second, ...): a run
        // stopped early has read a sample of every kind of part, not the first few kinds.
        std::map<std::string, std::size_t> seen;
        std::vector<std::pair<std::size_t, std::size_t>> rank;  // (index in folder, position)
        for (std::size_t i = 0; i < todo.size(); ++i)
            rank.emplace_back(seen[fs::path(todo[i].label).parent_path().string()]++, i);
        std::sort(rank.begin(), rank.end());
        std::vector<Job> ordered;
        for (const auto& [k, i] : rank)
            ordered.push_back(todo[i]);
        todo = std::move(ordered);
    }
    std::fprintf(stderr, "compare_occt --reference: %zu files, %zu already in %s, %zu to read\n",
                 all.size(), all.size() - todo.size(), opt.out.c_str(), todo.size());

    FILE* out = std::fopen(opt.out.c_str(), opt.resume ? "a+" : "w");
    FILE* times = std::fopen((opt.out + ".times.tsv").c_str(), opt.resume ? "a" : "w");
    if (!out || !times) {
        std::fprintf(stderr, "compare_occt: cannot write %s\n", opt.out.c_str());
        return 1;
    }
    // A record cut short by a killed run must not swallow the next one.
    if (opt.resume && std::fseek(out, -1, SEEK_END) == 0 && std::fgetc(out) != '\n') {
        std::fseek(out, 0, SEEK_END);
        std::fputc('\n', out);
    }
    std::fseek(out, 0, SEEK_END);

    std::vector<Running> running;
    std::size_t next = 0, done = 0;
    std::map<std::string, long> states;
    const auto t0 = std::chrono::steady_clock::now();
    while (next < todo.size() || !running.empty()) {
        while (next < todo.size() && running.size() < static_cast<std::size_t>(opt.jobs)) {
            Running r = spawn(todo[next++], opt);
            if (r.pid < 0) {
                std::fprintf(stderr, "compare_occt: cannot start a child: %s\n",
                             std::strerror(errno));
                return 1;
            }
            running.push_back(std::move(r));
        }
        std::vector<pollfd> fds;
        for (const Running& r : running)
            fds.push_back({r.fd, POLLIN, 0});
        ::poll(fds.data(), fds.size(), 200);
        const auto now = std::chrono::steady_clock::now();
        for (std::size_t k = running.size(); k-- > 0;) {
            Running& r = running[k];
            const double seconds = std::chrono::duration<double>(now - r.start).count();
            bool eof = false;
            if (fds[k].revents & (POLLIN | POLLHUP | POLLERR)) {
                char buf[65536];
                const ssize_t n = ::read(r.fd, buf, sizeof buf);
                if (n > 0)
                    r.out.append(buf, static_cast<std::size_t>(n));
                else
                    eof = true;
            }
            if (!eof && !r.timed_out && opt.timeout > 0 &&
                seconds > opt.timeout * opt.wall_factor) {
                ::kill(r.pid, SIGKILL);
                r.timed_out = true;
            }
            if (!eof)
                continue;
            ::close(r.fd);
            int status = 0;
            rusage usage{};
            ::wait4(r.pid, &status, 0, &usage);
            const std::string rec = finish(r, status, usage, seconds, times);
            std::fprintf(out, "%s\n", rec.c_str());
            std::fflush(out);
            ++done;
            const auto p = rec.find("\"status\": \"");
            const std::string state =
                p == std::string::npos ? "?" : rec.substr(p + 11, rec.find('"', p + 11) - p - 11);
            ++states[state];
            std::fprintf(stderr, "[%zu/%zu %.0f s] %s: %s %.2f s\n", done, todo.size(),
                         std::chrono::duration<double>(now - t0).count(), r.job.label.c_str(),
                         state.c_str(), seconds);
            running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
        }
    }
    std::fclose(out);
    std::fclose(times);

    // Sorted, one record per file (the last one written wins), whatever order resumed runs
    // appended them in.
    std::map<std::string, std::string> by_key;
    for (const std::string& line : read_lines(opt.out))
        if (const std::string k = record_key(line); !k.empty())
            by_key[k] = line;
    const std::string tmp = opt.out + ".tmp";
    {
        std::ofstream o(tmp, std::ios::trunc);
        for (const auto& [k, line] : by_key)
            o << line << "\n";
    }
    fs::rename(tmp, opt.out);
    std::fprintf(stderr, "compare_occt --reference: %zu records in %s;", by_key.size(),
                 opt.out.c_str());
    for (const auto& [s, n] : states)
        std::fprintf(stderr, " %s %ld", s.c_str(), n);
    std::fprintf(stderr, " (this run)\n");
    return 0;
}

}  // namespace brepscope::bench
