#include "tessellate.hpp"

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

#include "brepscope/analysis/measures/mesh_io.hpp"
#include "brepscope/analysis/measures/tessellation.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/import.hpp"
#include "import_report.hpp"

namespace brepscope::cli {

namespace {

constexpr std::string_view kUsage =
    "usage: brepscope tessellate FILE -o OUT.glb|OUT.obj [--definitions]\n"
    "  every placed solid and shell at its placement; --definitions: each definition once,\n"
    "  in its own coordinates\n";

}  // namespace

int run_tessellate(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    std::string input, output;
    bool definitions_only = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--definitions") {
            definitions_only = true;
        } else if (args[i] == "-o" || args[i] == "--output") {
            if (i + 1 >= args.size()) {
                err << "brepscope tessellate: " << args[i] << " needs a file name\n" << kUsage;
                return 2;
            }
            output = std::string(args[++i]);
        } else if (!args[i].empty() && args[i].front() == '-') {
            err << "brepscope tessellate: unknown option '" << args[i] << "'\n" << kUsage;
            return 2;
        } else if (input.empty()) {
            input = std::string(args[i]);
        } else {
            err << "brepscope tessellate: one input file only ('" << args[i] << "')\n" << kUsage;
            return 2;
        }
    }
    if (input.empty() || output.empty()) {
        err << "brepscope tessellate: an input file and -o OUT are required\n" << kUsage;
        return 2;
    }
    const std::string ext = std::filesystem::path(output).extension().string();
    const bool glb = ext == ".glb";
    if (!glb && ext != ".obj") {
        err << "brepscope tessellate: output must end in .glb or .obj, not '" << output << "'\n";
        return 2;
    }

    step::ImportOptions options;
    options.attach_pcurves = true;  // the file's p-curves give exact (u, v) boundaries
    if (definitions_only)
        options.placements = step::PlacementListing::first;  // no placement is written
    const step::ImportResult r = step::import_file(input, options);
    if (!r.has_brep()) {
        err << "brepscope tessellate: " << input << ": no B-Rep solid or shell could be read\n";
        import_diagnostics_text(r, err);
        return kExitUnreadable;
    }
    import_diagnostics_text(r, err);
    analysis::measures::Mesh mesh = analysis::measures::tessellate(r.model, r.tolerance);
    if (!definitions_only) {
        std::vector<analysis::measures::ShellPlacement> placements;
        for (const step::ImportedSolid& s : r.solids)
            for (const topology::ShellId shell : topology::solid_shells(r.model, s.solid))
                placements.push_back({shell, s.placement});
        for (const step::ImportedShell& s : r.free_shells)
            placements.push_back({s.shell, s.placement});
        mesh = analysis::measures::place_mesh(r.model, mesh, placements);
    }
    {
        std::ofstream f(output, glb ? std::ios::binary : std::ios::out);
        if (glb)
            analysis::measures::write_glb(f, mesh);
        else
            analysis::measures::write_obj(f, mesh);
        f.flush();
        if (!f) {
            err << "brepscope tessellate: cannot write '" << output << "'\n";
            return 1;
        }
    }
    const auto use = analysis::measures::mesh_edge_use(mesh);
    out << output << ": " << mesh.positions.size() << " vertices, " << mesh.triangles.size()
        << " triangles, " << use.edges << " mesh edges ("
        << (mesh.triangles.empty() ? std::string("an empty mesh")
            : use.watertight()
                ? std::string("watertight")
                : "not watertight: " + std::to_string(use.used_once) + " used once, " +
                      std::to_string(use.used_more) + " more than twice")
        << "); "
        << (definitions_only ? std::to_string(r.solid_definitions) + " solid definitions"
                             : std::to_string(r.solids.size()) + " placed solids, " +
                                   std::to_string(r.free_shells.size()) + " placed free shells")
        << "\n";
    for (const auto& [face, why] : mesh.failed_faces)
        err << "  face " << face.index() << " not triangulated: " << why << "\n";
    // Placements listed by definition only (an assembly past the listing limit): the mesh
    // holds each part at its first placement, not the assembly.
    const bool placements_missing = !definitions_only && !r.every_placement;
    if (placements_missing)
        err << "brepscope tessellate: " << input << ": the assembly places " << r.placements_total()
            << " B-Reps, more than the " << step::kMaxListedPlacements
            << " written one by one; the mesh holds each part once, at its first placement "
               "(incomplete; --definitions writes each part in its own coordinates)\n";
    // A face left out makes the mesh incomplete.
    return worse_exit_code(import_exit_code(r),
                           mesh.failed_faces.empty() && !placements_missing ? 0 : kExitIncomplete);
}

}  // namespace brepscope::cli
