// Whether a point lies inside, outside or on a solid: on when the closest boundary point is
// within the tolerance, else by the signed crossings of rays in fixed directions, a ray
// that passes near an edge or grazes a face deciding nothing (docs/queries.md).

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "query_index_impl.hpp"

namespace brepscope::topology {

std::string_view to_string(Containment c) {
    switch (c) {
        case Containment::outside:
            return "outside";
        case Containment::inside:
            return "inside";
        case Containment::on:
            return "on";
        case Containment::unknown:
            return "unknown";
    }
    return "unknown";
}

std::array<Vector3, QueryIndex::Impl::kRayDirections> QueryIndex::Impl::ray_directions() {
    std::array<Vector3, kRayDirections> out;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < kRayDirections; ++k) {
        // Offset from the poles and the axes, so that no direction is axis-aligned (the
        // axis directions meet the edges of boxes and of axis-aligned parts head on).
        const double z = 1.0 - (2.0 * k + 1.0) / kRayDirections;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double a = golden * k + 0.3;
        out[static_cast<std::size_t>(k)] =
            Vector3(r * std::cos(a), r * std::sin(a), z).normalized();
    }
    return out;
}

Classification QueryIndex::classify(SolidId solid, const Point3& p) const {
    const Impl& im = *impl_;
    Classification out;
    const Impl::Solids keep = Impl::Solids::one(solid);
    const auto cp = im.closest(p, keep);
    if (!cp) {
        out.reason = "the solid has no faces";
        return out;
    }
    if (cp->distance <= im.tol.linear()) {
        out.containment = Containment::on;
        out.on = cp;
        return out;
    }
    const double clearance = Impl::kBoundaryClearance * im.tol.linear();
    int grazing = 0, near_edges = 0, odd = 0, votes_in = 0, votes_out = 0;
    for (const Vector3& d : im.directions) {
        ++out.rays;
        const auto hits = im.all_hits(p, d, keep);
        int sum = 0;
        bool decided = true;
        for (const auto& h : hits) {
            if (h.in.boundary.distance <= clearance) {
                ++near_edges;
                decided = false;
                break;
            }
            const double c = h.normal.dot(d);
            if (std::abs(c) < kGrazingCosine) {
                ++grazing;
                decided = false;
                break;
            }
            sum += c > 0.0 ? 1 : -1;
        }
        if (!decided)
            continue;
        if (sum == 0 || sum == 1) {
            // Three rays that decide, by majority: a crossing missed or made up on one face
            // (a free-form face's seed, a face written against its loops) sways one ray.
            (sum == 1 ? votes_in : votes_out) += 1;
            if (votes_in == 2 || votes_out == 2) {
                out.containment = votes_in == 2 ? Containment::inside : Containment::outside;
                return out;
            }
            continue;
        }
        ++odd;
    }
    if (votes_in + votes_out > 0) {  // one decided and no second agreed with it or not
        out.containment = votes_in > votes_out ? Containment::inside : Containment::outside;
        return out;
    }
    out.reason = std::to_string(out.rays) + " rays decided nothing: " + std::to_string(near_edges) +
                 " passed an edge or vertex, " + std::to_string(grazing) + " grazed a face, " +
                 std::to_string(odd) +
                 " crossed the boundary an inconsistent number of times (a shell that is not "
                 "closed or not oriented)";
    return out;
}

}  // namespace brepscope::topology
