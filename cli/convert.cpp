#include "convert.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>
#include <string>

#include "brepscope/kernel/native/native_file.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "brepscope/step/export.hpp"
#include "brepscope/step/import.hpp"
#include "brepscope/step/native_document.hpp"
#include "import_report.hpp"

namespace brepscope::cli {

namespace {

constexpr std::string_view kUsage =
    "usage: brepscope convert IN OUT [--pcurves]\n"
    "  OUT.bsm: brepscope's native file (exact, loads in a fraction of the STEP time);\n"
    "  OUT.step|.stp|.p21: STEP AP214. IN: a STEP or a native file.\n"
    "  --pcurves: keep the STEP file's p-curves in the native file (for tessellate)\n";

enum class Format { native, step, unknown };

Format format_of(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == native::kExtension) {
        return Format::native;
    }
    if (ext == ".step" || ext == ".stp" || ext == ".p21") {
        return Format::step;
    }
    return Format::unknown;
}

}  // namespace

int run_convert(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    std::vector<std::string> files;
    bool pcurves = false;
    for (const std::string_view a : args) {
        if (a == "--pcurves") {
            pcurves = true;
        } else if (!a.empty() && a.front() == '-') {
            err << "brepscope convert: unknown option '" << a << "'\n" << kUsage;
            return kExitUsage;
        } else {
            files.emplace_back(a);
        }
    }
    if (files.size() != 2) {
        err << "brepscope convert: an input and an output file are required\n" << kUsage;
        return kExitUsage;
    }
    const std::string& input = files[0];
    const std::string& output = files[1];
    const Format to = format_of(output);
    if (to == Format::unknown) {
        err << "brepscope convert: '" << output << "' ends in neither " << native::kExtension
            << " nor .step / .stp / .p21\n"
            << kUsage;
        return kExitUsage;
    }
    std::error_code ec;
    if (std::filesystem::equivalent(input, output, ec)) {
        err << "brepscope convert: the output is the input file\n";
        return kExitUsage;
    }

    step::ImportOptions options;
    options.entity_lines = true;  // so that `check` on the native file names lines too
    options.attach_pcurves = pcurves;
    const step::ImportResult r = step::import_file(input, options);
    import_diagnostics_text(r, err);
    if (!r.has_brep()) {
        err << "brepscope convert: " << input << ": no B-Rep solid or shell could be read; "
            << output << " not written\n";
        return kExitUnreadable;
    }
    try {
        if (to == Format::native) {
            step::write_native(r, output);
        } else {
            step::WriteOptions w;
            w.length_unit_m = r.length_unit_m;
            w.tolerance = r.tolerance;
            w.file_name = std::filesystem::path(output).filename().string();
            if (!r.solids.empty() && !r.solids.front().name.empty()) {
                w.product_name = r.solids.front().name;
            }
            step::write(r.model, output, step::Schema::ap214, w);
        }
    } catch (const std::exception& e) {
        err << "brepscope convert: cannot write '" << output << "': " << e.what() << "\n";
        return kExitUnreadable;
    }
    const auto size = std::filesystem::file_size(output, ec);
    out << output << ": " << (to == Format::native ? "native" : "STEP") << ", " << size
        << " bytes; " << r.solids.size() << " placed solids (" << r.solid_definitions
        << " definitions), " << r.free_shells.size() << " free shells, "
        << topology::counts(r.model).faces << " faces\n";
    return import_exit_code(r);
}

}  // namespace brepscope::cli
