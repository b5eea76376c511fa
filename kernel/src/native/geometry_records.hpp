#pragma once
// The records of the CURV, SURF and PCRV sections (docs/native-format.md): a kind byte, then
// the kind's fields. Internal to the model codec.

#include <cstddef>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/native/section_io.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/topology/pcurve.hpp"

namespace brepscope::native {

/// The smallest geometry record: a kind byte and one real.
inline constexpr std::size_t kGeometryRecordBytes = 1 + 8;

/// Writers throw std::invalid_argument for a non-finite value (the reader would refuse it).
void put_point(SectionWriter& w, const Eigen::Vector3d& p, const char* what);
void put_point(SectionWriter& w, const Eigen::Vector2d& p, const char* what);
void put_real(SectionWriter& w, double v, const char* what);
void put_curve(SectionWriter& w, const Curve& curve);
void put_surface(SectionWriter& w, const Surface& surface);
void put_pcurve(SectionWriter& w, const topology::PCurve& pcurve);

/// Readers check every value and run the kind's constructor checks; FormatError at the
/// record's offset.
Eigen::Vector3d get_point(SectionReader& r);
Curve get_curve(SectionReader& r);
Surface get_surface(SectionReader& r);
topology::PCurve get_pcurve(SectionReader& r);

}  // namespace brepscope::native
