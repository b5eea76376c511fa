#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "brepscope/kernel/frame.hpp"

namespace brepscope::step {
struct ImportResult;
}
namespace brepscope::analysis {
class PartAnalysis;
struct ModelSymmetry;
}  // namespace brepscope::analysis

namespace brepscope::cli {

/// `brepscope report FILE... -o OUT [--element-size S] [--axis ...|auto] [--three DIR]`: one
/// self-contained HTML page per file (a 3D view of the part coloured by each finding, and
/// the analysis in a side panel), opened from disk with no network. One file: OUT is the
/// page; several: OUT is a directory with a page per file and an index.html. three.js comes
/// from Debian's libjs-three (DIR, else $BREPSCOPE_THREE_DIR, else /usr/share/javascript/
/// three) and is inlined. Exit codes as for analyze; 1 also when three.js is missing or a
/// page cannot be written.
int run_report(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

/// three.js r111's build/three.min.js and examples/js/controls/OrbitControls.js, read from
/// `dir`; nullopt (and `why` says what is missing) when they are not there.
struct ThreeJs {
    std::string three, orbit_controls;
};
std::optional<ThreeJs> load_three(const std::string& dir, std::string& why);

/// The page of one imported file: `analysis` is the file's `analyze --json` object, `axis`
/// the symmetry axis it was analysed about (nullopt: proposed), for the sector it draws.
std::string report_page(const step::ImportResult& r, const analysis::PartAnalysis& part,
                        const std::string& analysis, const ThreeJs& three,
                        const std::optional<Axis>& axis = std::nullopt,
                        const analysis::ModelSymmetry* symmetry = nullptr);

}  // namespace brepscope::cli
