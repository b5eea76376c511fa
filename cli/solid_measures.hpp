// The area, volume and box of each solid an import lists, with what the data leaves in
// doubt: what info prints, check reports on and analyze includes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "brepscope/analysis/measures/face_measures.hpp"

namespace brepscope::step {
struct ImportResult;
}

namespace brepscope::cli {

/// A face that could not be integrated, or one measured with a remark (how it was read
/// where the file does not say it plainly): its index, its STEP #id when it came from a
/// file, why, and the area the file leaves in doubt (remarks only).
struct FaceNote {
    std::size_t face = 0;
    std::optional<std::int64_t> step_id;
    std::string reason;
    double area_uncertainty = 0.0;
};

/// Surface area and enclosed volume of a solid definition, and its tight box in its own
/// coordinates. With a face left unmeasured the sums are partial: they are printed as such,
/// never as the solid's area and volume.
/// A solid whose shells do not bound a region (a free edge, an edge used twice the same
/// way) has no volume: `volume_unknown` says why, and the volume is not printed.
struct SolidMeasures {
    double area = 0.0, volume = 0.0;
    std::vector<FaceNote> unmeasured;
    analysis::measures::Box3 box;
    std::string volume_unknown;  ///< empty when the shells enclose a volume
    /// |∮ n dA| over the faces (0 when they close, to the quadrature's relative accuracy of
    /// the area), and what it leaves the volume uncertain by: its change as the point it is
    /// taken about moves across the solid's box, |∮ n dA| × diagonal / 3.
    double closure = 0.0, volume_uncertainty = 0.0;
    /// What faces the file leaves in doubt (loops written across themselves) leave the area
    /// uncertain by, and their share of volume_uncertainty (the rest is the closure's).
    double area_uncertainty = 0.0, doubt_volume_uncertainty = 0.0;
    std::vector<FaceNote> remarks;  ///< faces measured with a remark
    bool area_known() const { return unmeasured.empty(); }
    bool volume_known() const { return area_known() && volume_unknown.empty(); }
    bool complete() const { return volume_known(); }
};

/// A volume or area uncertain by more than this (relative) is said to be in text output
/// (info's line, check's finding); JSON always has the figure.
inline constexpr double kReportedVolumeUncertainty = 1e-6;

/// Per entry of the import's solids, its definition's measures (placements are rigid, so a
/// part placed n times is measured once), read from the model's faces measured once (shared
/// with the other analyses `analyze` runs).
struct ImportMeasures {
    std::vector<SolidMeasures> solids;
};
ImportMeasures measure_import(const step::ImportResult& r,
                              const analysis::measures::FaceMeasures& faces);
/// Every solid measured whole.
bool measures_complete(const ImportMeasures& m);

}  // namespace brepscope::cli
