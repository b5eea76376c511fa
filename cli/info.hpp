#pragma once

#include <cstddef>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace brepscope::step {
struct ImportResult;
}

namespace brepscope::cli {

/// `brepscope info FILE... [--json] [--mm]`. Returns 0 when every file was read as a
/// B-Rep, 1 when some file could not be, 2 on usage errors.
int run_info(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

/// Surface area and enclosed volume of a solid definition, with the faces that could not
/// be integrated.
struct SolidMeasures {
    double area = 0.0, volume = 0.0;
    std::size_t failed_faces = 0;
};

/// Per entry of the import's solids, its definition's measures (placements are rigid, so a
/// part placed n times is integrated once), and the faces' areas by face index (NaN where
/// not measured) from the same integration, which `analyze` hands to the symmetry.
struct ImportMeasures {
    std::vector<SolidMeasures> solids;
    std::vector<double> face_areas;
};
ImportMeasures measure_import(const step::ImportResult& r);

/// One file's info as `info --json` prints it (one JSON object) and as text.
std::string file_json(const step::ImportResult& r);
void file_text(const step::ImportResult& r, std::ostream& out);
std::string file_json(const step::ImportResult& r, const ImportMeasures& m);
void file_text(const step::ImportResult& r, const ImportMeasures& m, std::ostream& out);

/// JSON scalars as every command writes them: shortest round-trip numbers (null when not
/// finite) and escaped strings.
std::string json_number(double v);
std::string json_string(std::string_view s);

}  // namespace brepscope::cli
