// The point of a model's boundary closest to a query point: faces' interiors by projection
// onto their surfaces, edges by projection onto their curves, walked nearest box first so
// that most of the model is never looked at (docs/queries.md).

#include <algorithm>
#include <utility>

#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "query_index_impl.hpp"

namespace brepscope::topology {

ClosestPoint QueryIndex::Impl::boundary_closest(const FaceData& f, const BoundaryPoint& b) const {
    ClosestPoint cp;
    cp.distance = b.distance;
    cp.point = b.point;
    cp.face = f.face;
    if (b.vertex.valid()) {
        cp.entity = ref(b.vertex);
    } else {
        cp.entity = ref(model->half_edge(b.half_edge).edge);
        cp.u = b.t;
    }
    cp.step_id = model->source_id(cp.entity);
    return cp;
}

// The closest point of the face's interior (not of its boundary), when it has one that
// is a local minimum of the distance.
std::optional<ClosestPoint> QueryIndex::Impl::interior_closest(const FaceData& f, const Point3& p,
                                                               const BoundaryPoint* from) const {
    const Surface& s = surface(f);
    std::optional<ClosestPoint> best;
    const auto consider = [&](const SurfaceProjection& sp) {
        if (best && sp.distance >= best->distance)
            return;
        // A foot within the tolerance of the boundary is a point of the face too (the
        // file's edges stray from their surfaces by up to that much).
        const InFace in = in_face(f, sp.point, std::pair{sp.u, sp.v});
        if (in.side == Side::outside)
            return;
        ClosestPoint cp;
        cp.distance = sp.distance;
        cp.point = sp.point;
        cp.entity = ref(f.face);
        cp.step_id = model->source_id(cp.entity);
        cp.face = f.face;
        cp.u = sp.u;
        cp.v = sp.v;
        best = cp;
    };
    consider(project(s, p, tol));
    if (!f.analytic && from != nullptr && from->distance < kInf) {
        // Another local minimum inside the face, downhill from the boundary's closest.
        const auto [u0, v0] = surface_uv(f, from->point);
        consider(project_near(s, p, u0, v0, tol, kInf));
    }
    return best;
}

std::optional<ClosestPoint> QueryIndex::Impl::face_closest(const FaceData& f,
                                                           const Point3& p) const {
    const BoundaryPoint b = nearest_boundary(f, p);
    std::optional<ClosestPoint> best;
    if (b.distance < kInf)
        best = boundary_closest(f, b);
    if (auto in = interior_closest(f, p, &b); in && (!best || in->distance < best->distance))
        best = in;
    return best;
}

std::optional<ClosestPoint> QueryIndex::Impl::edge_closest(const EdgeData& ed,
                                                           const Point3& p) const {
    const Model& m = *model;
    const Edge& e = m.edge(ed.edge);
    ClosestPoint cp;
    cp.face = ed.face;
    if (e.degenerate || !e.curve.valid()) {
        cp.point = m.vertex(e.start).point;
        cp.distance = (cp.point - p).norm();
        cp.entity = ref(e.start);
    } else {
        const CurveProjection pr = project(m.curve(e.curve), p, tol, e.range);
        cp.point = pr.point;
        cp.distance = pr.distance;
        const VertexId lo = e.same_sense ? e.start : e.end, hi = e.same_sense ? e.end : e.start;
        if (tol.same_parameter(pr.parameter, e.range.lo) ||
            (m.vertex(lo).point - pr.point).norm() <= tol.linear()) {
            cp.entity = ref(lo);
        } else if (tol.same_parameter(pr.parameter, e.range.hi) ||
                   (m.vertex(hi).point - pr.point).norm() <= tol.linear()) {
            cp.entity = ref(hi);
        } else {
            cp.entity = ref(ed.edge);
            cp.u = pr.parameter;
        }
    }
    cp.step_id = m.source_id(cp.entity);
    return cp;
}

std::optional<ClosestPoint> QueryIndex::Impl::closest(const Point3& p, Solids keep) const {
    std::optional<ClosestPoint> best;
    const auto better = [&](const ClosestPoint& c) {
        // Ties (a point equidistant from two entities) go to the lower-dimensional
        // entity and then to the lower id, so that answers are reproducible.
        if (!best || c.distance < best->distance - tol.linear() * 1e-3)
            return true;
        if (c.distance > best->distance + tol.linear() * 1e-3)
            return false;
        const auto rank = [](EntityKind k) {
            return k == EntityKind::vertex ? 0 : k == EntityKind::edge ? 1 : 2;
        };
        return std::pair(rank(c.entity.kind), c.entity.index) <
               std::pair(rank(best->entity.kind), best->entity.index);
    };
    const auto nf = static_cast<std::uint32_t>(faces.size());
    const SolidTree* st = solid_tree(keep.solid);
    (st ? st->tree : tree).nearest(p, [&](std::uint32_t local, double) {
        const std::uint32_t item = st ? st->items[local] : local;
        std::optional<ClosestPoint> c;
        if (item < nf) {
            const FaceData& f = faces[item];
            if (!keep(f.solid))
                return kInf;
            if (f.analytic) {
                c = interior_closest(f, p, nullptr);  // one local minimum: project's
            } else {
                const BoundaryPoint b = nearest_boundary(f, p);
                c = interior_closest(f, p, &b);
            }
        } else {
            const EdgeData& ed = edges[item - nf];
            if (std::none_of(ed.solids.begin(), ed.solids.end(), keep))
                return kInf;
            c = edge_closest(ed, p);
        }
        if (!c)
            return kInf;
        if (better(*c))
            best = c;
        return c->distance * c->distance;
    });
    return best;
}

std::optional<ClosestPoint> QueryIndex::closest(const Point3& p) const {
    return impl_->closest(p, Impl::Solids::every());
}

std::optional<ClosestPoint> QueryIndex::closest(SolidId solid, const Point3& p) const {
    return impl_->closest(p, Impl::Solids::one(solid));
}

std::optional<ClosestPoint> QueryIndex::closest(FaceId face, const Point3& p) const {
    if (face.index() >= impl_->face_slot.size() || impl_->face_slot[face.index()] == 0)
        return std::nullopt;
    return impl_->face_closest(impl_->faces[impl_->face_slot[face.index()] - 1], p);
}

}  // namespace brepscope::topology
