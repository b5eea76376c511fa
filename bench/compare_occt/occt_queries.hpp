// brepscope's geometric queries against Open CASCADE's (see occt_queries.cpp).
#pragma once

#include <vector>

#include "bench_support.hpp"

namespace brepscope::bench {

/// `compare_occt --queries [--points N] [--distances M] [FILE|DIR...]`: on every placed solid
/// of each file (a point is inside the part when inside one of them), N random points of the
/// file's box classified by both (BRepClass3d_SolidClassifier), the first M also measured
/// (BRepExtrema_DistShapeShape on all the solids) and cast a ray from
/// (IntCurvesFace_ShapeIntersector); agreement and time per query. Returns 1 when a
/// classification differs.
int compare_queries(const std::vector<InputFile>& files, int points, int distances);

}  // namespace brepscope::bench
