#pragma once

#include <cmath>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "brepscope/analysis/part_analysis.hpp"
#include "brepscope/analysis/sector.hpp"
#include "brepscope/kernel/topology/diagnostic.hpp"

namespace brepscope::step {
struct ImportResult;
}

namespace brepscope::cli {

/// One file's sector as `sector` cuts it (and `report` draws it): the plan, the sector or
/// why there is none, its volume against the part's and what the validator finds in it.
/// How far n copies of a repeating sector may differ from the part's volume, relative:
/// both are integrated to about 1e-9 (the fixtures and the KiCad sectors agree to 2e-10).
inline constexpr double kCopiesTolerance = 1e-6;

struct SectorOutcome {
    std::optional<Axis> axis;  ///< world coordinates, canonical
    bool axis_proposed = false;
    std::optional<std::size_t> solid;  ///< index into the import's placed solids
    std::optional<analysis::SectorPlan> plan;
    std::optional<analysis::Sector> sector;  ///< in the solid's own coordinates
    std::string problem;                     ///< no sector: why
    std::vector<std::string> problem_faces;  ///< the faces in the way, as STEP #ids
    double part_volume = std::nan("");
    double sector_volume = std::nan("");
    std::vector<topology::Diagnostic> findings;
    /// What the validator finds in the input model: a sector keeps the defects of the faces
    /// it keeps (an edge off its surface in the file stays off it).
    std::size_t input_findings = 0;

    bool repeats() const { return plan && !plan->not_repeating; }
    /// n x the sector's volume against the part's, relative.
    double copies_error() const;
    /// A sector said to repeat the part whose n copies do not make up its volume (beyond
    /// kCopiesTolerance, or unknown): the cut is wrong there, and is not presented as sound.
    bool volume_mismatch() const;
};

/// The sector of placed solid `solid` (default: the first with a full-circle group) about
/// `axis` (nullopt: proposed), of `pattern` (default: plan_sector's). `part`: the model's
/// shared analysis state, or null; `symmetry`: the import's symmetry about `axis` when the
/// caller has it (analyse_symmetry), else computed here. `solid` must be a valid index.
SectorOutcome part_sector(const step::ImportResult& r, const std::optional<Axis>& axis,
                          std::optional<std::size_t> pattern, std::optional<std::size_t> solid,
                          const analysis::PartAnalysis* part = nullptr,
                          const analysis::ModelSymmetry* symmetry = nullptr);

/// `brepscope sector FILE -o SECTOR.step [--pattern K] [--solid I] [--axis ...|auto]
/// [--json]`: one sector of a cyclic solid cut out as a solid of its own and written as
/// STEP (docs/sector.md), with what it stands for. Exit codes as for info, and 3 when no
/// sector could be cut, the sector does not stand for the whole part (the part does not
/// repeat every sector) or the validator finds anything in it.
int run_sector(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brepscope::cli
