#pragma once

// The straight cuts that close a face's open loops (a periodic band, a cap): where an open
// loop starts, which cut candidates are tried first, and whether a cut is clear of every
// loop.

#include <cstddef>
#include <utility>
#include <vector>

#include "brepscope/analysis/measures/face_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "periods.hpp"

namespace brepscope::analysis::measures::detail {

// Rotates an open loop (its last point is its first a period on) to start at its point j.
void rotate_open(DomainLoop& dl, std::size_t j);

// The points of an open loop (its repeated last point excluded) in the order its cuts are
// tried: farthest first, in the periodic coordinate, from every closed loop's range (a cut
// through a point inside a hole's range would have to pass the hole), ties by index.
std::vector<std::size_t> cut_start_order(const DomainLoop& dl,
                                         const std::vector<DomainLoop>& holes);

// A straight piece of a loop's (u, v) polygon, for the cut checks.
struct UvSegment {
    Point2 a, b;
};

// Every segment of the loops' polygons: closed loops round, open loops from first to last.
void append_segments(const DomainLoop& dl, std::vector<UvSegment>& out);

// Point pairs tried for the cut of a periodic band, shortest first; a real face has a clear
// one among the first few, so this only bounds the work on a broken one.
constexpr std::size_t kMaxCutCandidates = 20000;
// Cut candidates put in order at a time.
constexpr std::size_t kCutBatch = 64;

// Whether the straight cut pq stays clear of every boundary segment and of its copies a
// whole period either side (the loops are unwrapped one by one, so a neighbour copy may be
// the one in the way).
bool cut_is_clear(const Point2& p, const Point2& q, const std::vector<UvSegment>& segs,
                  const detail::Periods& per, const Tolerance& tol);

// Moves every loop but the largest (the face's outer region: the outer loop, a band or a
// cap) by whole periods so that it lies in that region's copy of the periodic domain:
// loops are unwrapped one by one and a hole may come out a period away from its face.
void shift_into_container(const detail::Periods& per, std::vector<DomainLoop>& loops);

}  // namespace brepscope::analysis::measures::detail
