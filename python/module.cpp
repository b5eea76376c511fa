// The Python module: a file read once, its analyses as the CLI's JSON objects (as Python
// dictionaries), its mesh as NumPy arrays.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "analyze.hpp"
#include "batch.hpp"
#include "batch_record.hpp"
#include "brepscope/analysis/measures/face_measures.hpp"
#include "brepscope/analysis/measures/tessellation.hpp"
#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/kernel/version.hpp"
#include "brepscope/step/import.hpp"
#include "complexity.hpp"
#include "import_report.hpp"
#include "info.hpp"
#include "symmetry.hpp"
#include "worker_pool.hpp"

namespace py = pybind11;
using namespace brepscope;

namespace {

py::object from_json(const std::string& text) {
    return py::module_::import("json").attr("loads")(text);
}

// The import's diagnostics as `info --json` lists them.
py::object diagnostics_of(const step::ImportResult& r) {
    cli::Json o;
    cli::add_import_diagnostics(o, r);
    return from_json(cli::json_text(o))["diagnostics"];
}

// One file read: the import and the analysis state every call shares (faces measured once).
class Part {
  public:
    explicit Part(step::ImportResult r)
        : result_(std::make_unique<step::ImportResult>(std::move(r))),
          part_(std::make_unique<analysis::PartAnalysis>(result_->model, result_->tolerance)) {}

    const step::ImportResult& result() const { return *result_; }
    const analysis::PartAnalysis& part() const {
        if (!measured_) {
            part_->measures().measure_all(1);
            measured_ = true;
        }
        return *part_;
    }

    py::object info() const {
        return from_json(cli::json_text(
            cli::file_json(result(), cli::measure_import(result(), part().measures()))));
    }

    py::object complexity(std::optional<double> element_size, const std::string& view,
                          bool all) const {
        cli::ComplexityCliOptions o;
        o.json = true;
        o.all = all;
        const auto v = analysis::parse_topology_view(view);
        if (!v)
            throw py::value_error("unknown view '" + view + "' (maximal or file)");
        o.view = *v;
        if (element_size && !(*element_size > 0.0))
            throw py::value_error("the element size must be positive");
        std::string j;
        cli::complexity_json(
            result(), element_size ? *element_size : cli::default_element_size(result().model), o,
            part(), j);
        return from_json(j);
    }

    py::object symmetry(const std::string& axis) const {
        std::optional<Axis> a;
        if (!cli::parse_axis_arg(axis, a))
            throw py::value_error(
                "axis must be 'auto', 'x', 'y', 'z' or 'ox,oy,oz,dx,dy,dz', not '" + axis + "'");
        return from_json(
            cli::json_text(cli::symmetry_json(result(), a, &part(), true), cli::kSymmetryJson));
    }

    py::dict tessellate(bool definitions) const {
        using namespace analysis::measures;
        Mesh mesh = analysis::measures::tessellate(result().model, result().tolerance);
        if (!definitions) {
            std::vector<ShellPlacement> placements;
            for (const step::ImportedSolid& s : result().solids)
                for (const topology::ShellId shell :
                     topology::solid_shells(result().model, s.solid))
                    placements.push_back({shell, s.placement});
            for (const step::ImportedShell& s : result().free_shells)
                placements.push_back({s.shell, s.placement});
            mesh = place_mesh(result().model, mesh, placements);
        }
        const auto n = static_cast<py::ssize_t>(mesh.positions.size());
        const auto m = static_cast<py::ssize_t>(mesh.triangles.size());
        py::array_t<double> vertices({n, py::ssize_t{3}});
        py::array_t<std::uint32_t> triangles({m, py::ssize_t{3}});
        py::array_t<std::uint32_t> faces(m);
        auto v = vertices.mutable_unchecked<2>();
        for (py::ssize_t i = 0; i < n; ++i)
            for (py::ssize_t k = 0; k < 3; ++k)
                v(i, k) = mesh.positions[static_cast<std::size_t>(i)][k];
        auto t = triangles.mutable_unchecked<2>();
        auto f = faces.mutable_unchecked<1>();
        for (py::ssize_t i = 0; i < m; ++i) {
            for (py::ssize_t k = 0; k < 3; ++k)
                t(i, k) = mesh.triangles[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
            f(i) = mesh.triangle_faces[static_cast<std::size_t>(i)].index();
        }
        py::dict out;
        out["vertices"] = vertices;
        out["triangles"] = triangles;
        out["face_ids"] = faces;
        py::list failed;
        for (const auto& [face, why] : mesh.failed_faces)
            failed.append(py::make_tuple(face.index(), why));
        out["failed_faces"] = failed;
        return out;
    }

    py::object diagnostics() const { return diagnostics_of(result()); }

  private:
    std::unique_ptr<step::ImportResult> result_;
    std::unique_ptr<analysis::PartAnalysis> part_;
    mutable bool measured_ = false;
};

// The results' lines read back as the commands' JSON values (keys in the order written).
std::vector<cli::Json> parsed(const std::vector<std::string>& lines) {
    std::vector<cli::Json> records;
    for (const std::string& l : lines)
        records.push_back(cli::Json::parse(l));
    return records;
}

PyObject* g_error = nullptr;

[[noreturn]] void raise_read_error(const step::ImportResult& r, const std::string& why) {
    const py::object diags = diagnostics_of(r);
    std::string msg = r.file + ": " + why;
    if (!r.diagnostics.empty())
        msg += " (" + step::to_string(r.diagnostics.front()) + ")";
    py::object err = py::reinterpret_borrow<py::object>(g_error)(msg);
    err.attr("diagnostics") = diags;
    err.attr("file") = r.file;
    PyErr_SetObject(g_error, err.ptr());
    throw py::error_already_set();
}

std::unique_ptr<Part> read_part(const std::string& path, bool strict, bool definitions) {
    step::ImportOptions options;
    if (definitions)
        options.placements = step::PlacementListing::first;
    step::ImportResult r = step::import_file(path, options);
    if (!r.has_brep())
        raise_read_error(r, "no B-Rep solid could be read");
    if (strict && cli::import_exit_code(r) != 0)
        raise_read_error(r, "read with errors that change the answers");
    return std::make_unique<Part>(std::move(r));
}

}  // namespace

PYBIND11_MODULE(_brepscope, m) {
    m.doc() = "brepscope: STEP B-Rep reading, meshing complexity and cyclic symmetry";
    static py::exception<std::runtime_error> error(m, "ReadError");
    g_error = error.ptr();
    m.attr("__version__") = std::string(version());

    py::class_<Part>(m, "Part")
        .def_property_readonly("file", [](const Part& p) { return p.result().file; })
        .def_property_readonly("diagnostics", &Part::diagnostics,
                               "The import's diagnostics: kind, severity, line, column, step_id, "
                               "message (as the CLI's JSON).")
        .def_property_readonly(
            "exit_code", [](const Part& p) { return cli::import_exit_code(p.result()); },
            "What the import alone makes the CLI's exit code (0, or 4: read with errors).")
        .def("info", &Part::info, "Units, tolerance, counts and measures: `info --json`.")
        .def("complexity", &Part::complexity, py::arg("element_size") = py::none(),
             py::arg("view") = "maximal", py::arg("all") = false,
             "Meshing complexity of every solid: `complexity --json` (element size: analyze's "
             "default when None).")
        .def("symmetry", &Part::symmetry, py::arg("axis") = "auto",
             "Cyclic symmetry about a proposed axis ('auto'), 'x', 'y', 'z' or "
             "'ox,oy,oz,dx,dy,dz': `symmetry --json`.")
        .def("tessellate", &Part::tessellate, py::arg("definitions") = false,
             "Triangle mesh of every placed solid (or each definition once): vertices (n, 3), "
             "triangles (m, 3), face_ids (m,), failed_faces.");

    m.def("read", &read_part, py::arg("path"), py::arg("strict") = false,
          py::arg("definitions") = false,
          "Reads a STEP file. Raises ReadError (with .diagnostics) when no B-Rep could be read, "
          "or, with strict=True, when it was read with errors. definitions=True lists each "
          "B-Rep of an assembly once, at its first placement (info()['assembly'] keeps the "
          "structure).");

    // For the Dask driver: the batch's own file listing and records, so both give the same
    // results file.
    m.def(
        "batch_files",
        [](const std::vector<std::string>& inputs, std::size_t shard, std::size_t shards) {
            cli::BatchOptions o;
            o.inputs = inputs;
            o.shard = shard;
            o.shards = shards;
            std::vector<std::string> files;
            std::ostringstream err;
            if (!cli::batch_files(o, files, err))
                throw py::value_error(err.str());
            return files;
        },
        py::arg("inputs"), py::arg("shard") = 1, py::arg("shards") = 1);
    m.def(
        "worker_argv",
        [](const std::string& worker, const std::string& path,
           std::optional<std::string> element_size, std::optional<std::string> axis,
           std::size_t max_memory_mb) {
            return cli::worker_argv(worker, path, element_size, axis, max_memory_mb);
        },
        py::arg("worker"), py::arg("path"), py::arg("element_size") = py::none(),
        py::arg("axis") = py::none(), py::arg("max_memory_mb") = 0);
    m.def(
        "outcome_record",
        [](const std::string& path, bool started, bool timed_out, int exit_code, int signal,
           const std::string& out, const std::string& err, double seconds, double cpu_seconds,
           double peak_memory_mb, double timeout_seconds, std::size_t max_memory_mb) {
            cli::WorkerOutcome w;
            w.started = started;
            w.timed_out = timed_out;
            w.exit_code = exit_code;
            w.signal = signal;
            w.out = out;
            w.err = err;
            w.seconds = seconds;
            w.cpu_seconds = cpu_seconds;
            w.peak_memory_mb = peak_memory_mb;
            // The line `brepscope batch` writes for it, byte for byte.
            return cli::record_line(
                cli::outcome_record(path, w, timeout_seconds, max_memory_mb));
        },
        py::arg("path"), py::arg("started"), py::arg("timed_out"), py::arg("exit_code"),
        py::arg("signal"), py::arg("out"), py::arg("err"), py::arg("seconds"),
        py::arg("cpu_seconds"), py::arg("peak_memory_mb"), py::arg("timeout_seconds"),
        py::arg("max_memory_mb"));
    m.def(
        "batch_summary",
        [](const std::vector<std::string>& lines, double wall_seconds) {
            return cli::batch_summary_text(parsed(lines), wall_seconds);
        },
        py::arg("lines"), py::arg("wall_seconds"));
    m.def(
        "histogram_svg",
        [](const std::vector<std::string>& lines, const std::string& title) {
            return cli::log10_c_histogram_svg(parsed(lines), title);
        },
        py::arg("lines"), py::arg("title"));
    m.def(
        "batch_exit_code",
        [](const std::vector<std::string>& lines) {
            int rc = 0;
            for (const cli::Json& r : parsed(lines))
                rc =
                    cli::worse_exit_code(rc, cli::exit_code_of_status(r.value("status", "failed")));
            return rc;
        },
        py::arg("lines"));
}
