#include "small_features.hpp"

#include <algorithm>
#include <optional>
#include <string>

#include "brepscope/analysis/measures/bounding_box.hpp"
#include "brepscope/analysis/measures/distances.hpp"
#include "brepscope/analysis/measures/lengths.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/queries.hpp"

#include "negative_support.hpp"

namespace brepscope::analysis {

using namespace topology;

namespace {

// Gauss points per direction of the screening pass of the small-face test (the full rule
// has measures::kDefaultGaussPoints).
constexpr int kScreeningGaussPoints = 4;

bool within_limit(double value, double limit, const Tolerance& tol) {
    return value <= limit || tol.same_length(value, limit);
}

// Whole-loop pair: the measures' BVH search; a split boundary: every edge pair (the pieces
// of a split band are few edges each).
std::optional<measures::ClosestPair> boundary_distance(const Model& m, const FaceBoundary& a,
                                                       const FaceBoundary& b, const Tolerance& tol,
                                                       const measures::EdgePolylines& polylines) {
    if (a.whole_loop && b.whole_loop) {
        return measures::loop_distance(m, a.loop, b.loop, tol, polylines);
    }
    std::optional<measures::ClosestPair> best;
    for (const EdgeId ea : a.edges) {
        for (const EdgeId eb : b.edges) {
            const auto d = measures::edge_distance(m, ea, eb, tol, polylines);
            if (d && (!best || d->distance < best->distance))
                best = d;
        }
    }
    return best;
}

measures::Box3 boundary_box(const Model& m, const FaceBoundary& b, const Tolerance& tol) {
    measures::Box3 box;
    if (b.edges.empty()) {
        const Loop& l = m.loop(b.loop);
        if (m.contains(l.vertex))
            box.extend(m.vertex(l.vertex).point);
        return box;
    }
    for (const EdgeId e : b.edges)
        box.extend(measures::edge_box(m, e, tol));
    return box;
}

}  // namespace

EdgeLengths::EdgeLengths(const Model& m) : model_(m), length_(m.edge_capacity(), -1.0) {}

double EdgeLengths::operator()(EdgeId e) {
    double& l = length_[e.index()];
    if (l < 0.0)
        l = measures::edge_length(model_, e);
    return l;
}

double EdgeLengths::face_perimeter(FaceId f) {
    double p = 0.0;
    for (const LoopId l : face_loops(model_, f)) {
        for (const HalfEdgeId h : loop_half_edges(model_, l)) {
            const EdgeId e = model_.half_edge(h).edge;
            if (!is_seam(model_, e))
                p += (*this)(e);
        }
    }
    return p;
}

std::vector<NegativeItem> small_edges(const Model& m, std::span<const EdgeId> edges, double limit,
                                      const Provenance& prov, const Tolerance& tol,
                                      EdgeLengths& lengths) {
    std::vector<NegativeItem> out;
    for (const EdgeId e : edges) {
        if (is_seam(m, e) || is_degenerate(m, e))
            continue;
        const double len = lengths(e);
        if (!within_limit(len, limit, tol))
            continue;
        NegativeItem it;
        it.entities = {{EntityKind::edge, e.value()}};
        it.step_ids = prov.step_ids(it.entities);
        it.value = len;
        it.at = detail::edge_middle(m, e);
        out.push_back(std::move(it));
    }
    return out;
}

std::vector<NegativeItem> small_faces(const Model& m, std::span<const FaceId> faces, double limit,
                                      const Provenance& prov, const Tolerance& tol,
                                      EdgeLengths& lengths, std::vector<NegativeItem>& unmeasured,
                                      const measures::FaceMeasures* measured) {
    std::vector<NegativeItem> out;
    // The model size (the default chordal deviation's scale and the flux accuracy's), resolved
    // once for the model instead of once per face: face_mass_properties would measure the
    // whole model on every call, O(faces x model).
    measures::MassOptions mass, coarse;
    if (measured == nullptr) {
        mass.model_size = measures::model_size(m);
        mass.tessellation.chordal_deviation = mass.relative_chordal_deviation * mass.model_size;
        // The screening pass needs only its error estimate, not the adaptive refinement to
        // the full rule's accuracy (which would re-triangulate most B-spline faces three
        // times).
        coarse = mass;
        coarse.gauss_points = kScreeningGaussPoints;
        coarse.max_adaptive_levels = 0;
        coarse.max_quadrature_splits = 0;
    }
    for (const FaceId f : faces) {
        const double perimeter = lengths.face_perimeter(f);
        // No boundary but seams and poles (a whole sphere or torus): ACIS's face has no
        // edges, P = 0 and the hydraulic radius is unbounded; never small.
        if (tol.is_zero(perimeter))
            continue;
        // The face's area and area centroid, or why it has none.
        double area = 0.0, doubt = 0.0;
        Point3 centroid = Point3::Zero();
        std::string problem, remark;
        if (measured != nullptr) {
            // Measured once for the whole model at the full rule: no screening pass.
            const measures::FaceIntegrals fi = measured->integrals(f);
            problem = fi.problem;
            area = fi.area;
            doubt = fi.area_uncertainty;
            remark = fi.remark;
            centroid = measured->reference_point();
            if (fi.area > 0.0)
                centroid += fi.first_moment / fi.area;
        } else {
            const FaceId one[] = {f};
            // A low-order rule first: its error estimate (the difference to a rule two
            // points lower) settles most faces far from the limit; the others, and every
            // face counted, get the full rule.
            measures::MassProperties mp = measures::face_mass_properties(m, one, tol, coarse);
            if (mp.ok()) {
                const double lo = 4.0 * (mp.area - mp.area_error) / perimeter;
                if (lo > limit && !tol.same_length(lo, limit))
                    continue;
            }
            mp = measures::face_mass_properties(m, one, tol, mass);
            if (!mp.ok())
                problem = mp.failed_faces.front().second;
            area = mp.area;
            doubt = mp.area_uncertainty;
            if (!mp.remarks.empty())
                remark = mp.remarks.front().second;
            centroid = mp.area_centroid;
        }
        NegativeItem it;
        it.entities = {{EntityKind::face, f.value()}};
        it.step_ids = prov.step_ids(it.entities);
        if (!problem.empty()) {
            it.message = "area not measured: " + problem;
            it.at = detail::face_point(m, f);
            unmeasured.push_back(std::move(it));
            continue;
        }
        const double rh = 4.0 * area / perimeter;
        // An area the file leaves in doubt decides only where all of its range does (with no
        // doubt both ends are rh).
        const bool low_small = within_limit(4.0 * (area - doubt) / perimeter, limit, tol);
        const bool high_small = within_limit(4.0 * (area + doubt) / perimeter, limit, tol);
        if (low_small != high_small) {
            it.message = "area not decided against the limit: " + remark;
            it.at = detail::face_point(m, f);
            unmeasured.push_back(std::move(it));
            continue;
        }
        if (!high_small)
            continue;
        it.value = rh;
        // The area centroid of a curved face is off the face: project it onto the surface,
        // unless it lies on the surface's axis of revolution (a full band's does), where
        // every point round the axis is as near and rounding would pick one: then a point
        // of the face's boundary.
        const Surface& s = m.face_surface(f);
        const std::optional<Axis> axis = rotation_axis(s);
        if (axis && tol.is_zero(axis->distance(centroid))) {
            it.at = detail::face_point(m, f);
        } else {
            const SurfaceProjection pr = project(s, centroid, tol);
            it.at = point(s, pr.u, pr.v);
        }
        out.push_back(std::move(it));
    }
    return out;
}

std::vector<FaceBoundary> face_boundaries(const Model& m, FaceId f) {
    std::vector<FaceBoundary> out;
    for (const LoopId l : face_loops(m, f)) {
        const std::vector<HalfEdgeId> hs = loop_half_edges(m, l);
        if (hs.empty()) {
            out.push_back({l, {}, {}, true});
            continue;
        }
        std::vector<bool> seam(hs.size());
        bool any_seam = false;
        for (std::size_t i = 0; i < hs.size(); ++i) {
            const EdgeId e = m.half_edge(hs[i]).edge;
            // A seam of this loop (both uses here), not one whose other use is in another loop.
            if (is_seam(m, e)) {
                std::size_t uses = 0;
                for (const HalfEdgeId h : hs)
                    uses += m.half_edge(h).edge == e ? 1 : 0;
                seam[i] = uses >= 2;
            }
            any_seam = any_seam || seam[i];
        }
        auto real_edges = [&](std::vector<EdgeId> run) {
            return std::any_of(run.begin(), run.end(),
                               [&](EdgeId e) { return !is_degenerate(m, e); });
        };
        if (!any_seam) {
            std::vector<EdgeId> es;
            for (const HalfEdgeId h : hs)
                es.push_back(m.half_edge(h).edge);
            if (real_edges(es))
                out.push_back({l, hs, std::move(es), true});
            continue;
        }
        // Runs between seam uses, starting after the first seam use so no run wraps.
        const std::size_t first =
            static_cast<std::size_t>(std::find(seam.begin(), seam.end(), true) - seam.begin());
        std::vector<HalfEdgeId> run_h;
        std::vector<EdgeId> run;
        for (std::size_t k = 1; k <= hs.size(); ++k) {
            const std::size_t i = (first + k) % hs.size();
            if (seam[i]) {
                if (!run.empty() && real_edges(run))
                    out.push_back({l, run_h, run, false});
                run.clear();
                run_h.clear();
            } else {
                run_h.push_back(hs[i]);
                run.push_back(m.half_edge(hs[i]).edge);
            }
        }
    }
    return out;
}

namespace {

// The pairs (i < j, in increasing order) of boundaries whose boxes lie within `limit` of
// each other (boxes farther apart cannot hold a closer pair of points), and every pair with
// an empty box. A sweep along x over the boxes sorted by their low x: a face with thousands
// of holes costs about its loops' count times their neighbours, not its loops squared.
std::vector<std::pair<std::size_t, std::size_t>> candidate_pairs(
    const std::vector<measures::Box3>& boxes, double limit, const Tolerance& tol) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    std::vector<std::size_t> order, unboxed;
    for (std::size_t i = 0; i < boxes.size(); ++i)
        (boxes[i].isEmpty() ? unboxed : order).push_back(i);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return boxes[a].min().x() < boxes[b].min().x() ||
               (!(boxes[b].min().x() < boxes[a].min().x()) && a < b);
    });
    for (std::size_t k = 0; k < order.size(); ++k) {
        const measures::Box3& bi = boxes[order[k]];
        for (std::size_t l = k + 1; l < order.size(); ++l) {
            const measures::Box3& bj = boxes[order[l]];
            // Later boxes start farther still along x.
            const double gap = bj.min().x() - bi.max().x();
            if (gap > 0.0 && !within_limit(gap, limit, tol))
                break;
            if (within_limit(bi.exteriorDistance(bj), limit, tol))
                out.emplace_back(std::min(order[k], order[l]), std::max(order[k], order[l]));
        }
    }
    for (const std::size_t u : unboxed) {
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            if (i != u && (!boxes[i].isEmpty() || i > u))
                out.emplace_back(std::min(i, u), std::max(i, u));
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

std::vector<NegativeItem> close_loops(const Model& m, std::span<const FaceId> faces, double limit,
                                      const Provenance& prov, const Tolerance& tol) {
    std::vector<NegativeItem> out;
    const measures::EdgePolylines polylines(m);  // an edge bounds two faces: sampled once
    for (const FaceId f : faces) {
        const std::vector<FaceBoundary> bs = face_boundaries(m, f);
        if (bs.size() < 2)
            continue;
        std::vector<measures::Box3> boxes;
        for (const FaceBoundary& b : bs)
            boxes.push_back(boundary_box(m, b, tol));
        for (const auto& [i, j] : candidate_pairs(boxes, limit, tol)) {
            const auto d = boundary_distance(m, bs[i], bs[j], tol, polylines);
            if (!d || !within_limit(d->distance, limit, tol))
                continue;
            NegativeItem it;
            it.entities.push_back({EntityKind::face, f.value()});
            it.entities.push_back({EntityKind::loop, bs[i].loop.value()});
            if (bs[j].loop != bs[i].loop)
                it.entities.push_back({EntityKind::loop, bs[j].loop.value()});
            for (const EdgeId e : {d->edge_a, d->edge_b}) {
                if (e.valid())
                    it.entities.push_back({EntityKind::edge, e.value()});
            }
            it.step_ids = prov.step_ids(it.entities);
            it.value = d->distance;
            it.at = Point3(0.5 * (d->a + d->b));
            it.kind = bs[i].loop == bs[j].loop ? "band_rims" : "loops";
            out.push_back(std::move(it));
        }
    }
    return out;
}

}  // namespace brepscope::analysis
