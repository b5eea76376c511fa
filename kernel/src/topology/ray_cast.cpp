// A ray's crossings with the model's faces, in order along it: analytic surfaces in closed
// form, free-form ones by Newton from their sample grids, crossings one tolerance apart
// taken as one hit (docs/queries.md).

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/LU>

#include "analytic_ray_roots.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "query_index_impl.hpp"

namespace brepscope::topology {

// Every crossing of the ray with face f's surface that lies in f (or on its boundary).
void QueryIndex::Impl::face_hits(std::uint32_t fi, const Point3& o, const Vector3& d,
                                 std::vector<FaceHit>& out) const {
    const FaceData& f = faces[fi];
    const Surface& s = surface(f);
    std::vector<std::array<double, 3>> found;  // (t, u, v)
    if (f.analytic) {
        for (const double t : detail::analytic_ray_roots(s, o, d)) {
            if (!(t > 0.0))
                continue;
            const SurfaceProjection sp = project(s, o + t * d, tol);
            found.push_back({t, sp.u, sp.v});
        }
    } else {
        free_form_hits(f, o, d, found);
    }
    for (const auto& [t, u, v] : found) {
        const Point3 q = o + t * d;
        FaceHit h{t, q, u, v, Vector3::Zero(), in_face(f, q, std::pair{u, v}), fi};
        if (h.in.side == Side::outside)
            continue;
        if (const auto n = unit_normal(s, u, v, tol))
            h.normal = f.sign * *n;
        out.push_back(h);
    }
}

// Newton on S(u, v) = o + t d from the crossings of the ray with the face's sample
// grid's triangles (widened by a quarter, so that crossings between samples are seeded).
void QueryIndex::Impl::free_form_hits(const FaceData& f, const Point3& o, const Vector3& d,
                                      std::vector<std::array<double, 3>>& found) const {
    const Surface& s = surface(f);
    const SurfaceDomain natural = domain(s);
    const auto at = [&](int i, int j) -> const Point3& {
        return f.grid[static_cast<std::size_t>(j * kFaceGrid + i)];
    };
    const double du = f.rect.u.length() / (kFaceGrid - 1), dv = f.rect.v.length() / (kFaceGrid - 1);
    const double dn = d.norm();
    for (int j = 0; j + 1 < kFaceGrid; ++j) {
        for (int i = 0; i + 1 < kFaceGrid; ++i) {
            const Point3 &p00 = at(i, j), &p10 = at(i + 1, j), &p01 = at(i, j + 1),
                         &p11 = at(i + 1, j + 1);
            for (int tri = 0; tri < 2; ++tri) {
                const Point3& a = tri == 0 ? p00 : p11;
                const Point3& b = tri == 0 ? p10 : p01;
                const Point3& c = tri == 0 ? p01 : p10;
                const Vector3 e1 = b - a, e2 = c - a;
                const Vector3 pv = d.cross(e2);
                const double det = e1.dot(pv);
                if (std::abs(det) < 1e-300)
                    continue;
                const Vector3 tv = o - a;
                const double bu = tv.dot(pv) / det;
                const Vector3 qv = tv.cross(e1);
                const double bv = d.dot(qv) / det;
                if (bu < -0.25 || bv < -0.25 || bu + bv > 1.25)
                    continue;
                double t = e2.dot(qv) / det;
                double u = f.rect.u.lo + du * (tri == 0 ? i + bu : i + 1 - bu);
                double v = f.rect.v.lo + dv * (tri == 0 ? j + bv : j + 1 - bv);
                bool ok = false;
                for (int it = 0; it < 30; ++it) {
                    const SurfaceDerivatives sd = first_derivatives(s, u, v);
                    const Vector3 r = sd.point - (o + t * d);
                    if (r.norm() <= 1e-3 * tol.linear()) {
                        ok = true;
                        break;
                    }
                    Eigen::Matrix3d jm;
                    jm.col(0) = sd.du;
                    jm.col(1) = sd.dv;
                    jm.col(2) = -d;
                    const Eigen::FullPivLU<Eigen::Matrix3d> lu(jm);
                    if (!lu.isInvertible())
                        break;
                    const Vector3 step = lu.solve(-r);
                    u += step.x();
                    v += step.y();
                    t += step.z();
                    if (natural.u.is_bounded() && !is_u_periodic(s))
                        u = std::clamp(u, natural.u.lo, natural.u.hi);
                    if (natural.v.is_bounded() && !is_v_periodic(s))
                        v = std::clamp(v, natural.v.lo, natural.v.hi);
                }
                if (!ok || !(t > 0.0))
                    continue;
                const bool seen = std::any_of(found.begin(), found.end(), [&](const auto& x) {
                    return std::abs(x[0] - t) * dn <= tol.linear();
                });
                if (!seen)
                    found.push_back({t, u, v});
            }
        }
    }
}

std::vector<QueryIndex::Impl::FaceHit> QueryIndex::Impl::all_hits(const Point3& o, const Vector3& d,
                                                                  Solids keep) const {
    std::vector<FaceHit> hits;
    const auto nf = static_cast<std::uint32_t>(faces.size());
    const SolidTree* st = solid_tree(keep.solid);
    (st ? st->tree : tree).along_ray(o, d, kInf, [&](std::uint32_t local) {
        const std::uint32_t item = st ? st->items[local] : local;
        if (item < nf && keep(faces[item].solid))
            face_hits(item, o, d, hits);
    });
    std::sort(hits.begin(), hits.end(), [](const FaceHit& a, const FaceHit& b) {
        return a.t < b.t || (a.t == b.t && a.face < b.face);
    });
    return hits;
}

std::vector<RayHit> QueryIndex::Impl::ray_cast(const Point3& origin, const Vector3& direction,
                                               bool all, Solids keep) const {
    const Impl& im = *this;
    std::vector<RayHit> out;
    if (!(direction.squaredNorm() > 0.0) || !direction.allFinite() || !origin.allFinite())
        return out;
    const auto hits = im.all_hits(origin, direction, keep);
    const double dn = direction.norm();
    for (std::size_t i = 0; i < hits.size();) {
        // Crossings one tolerance apart are one hit (an edge two faces share, a tangency).
        std::size_t j = i + 1;
        while (j < hits.size() && (hits[j].t - hits[i].t) * dn <= im.tol.linear())
            ++j;
        const FaceHit* boundary = nullptr;
        for (std::size_t k = i; k < j; ++k)
            if (hits[k].in.side == Side::on && (!boundary || hits[k].face < boundary->face))
                boundary = &hits[k];
        const FaceHit& first = *std::min_element(
            hits.begin() + static_cast<std::ptrdiff_t>(i),
            hits.begin() + static_cast<std::ptrdiff_t>(j), [&](const auto& a, const auto& b) {
                return im.faces[a.face].face.index() < im.faces[b.face].face.index();
            });
        RayHit h;
        h.t = first.t;
        h.point = first.point;
        h.normal = first.normal;
        h.face = im.faces[first.face].face;
        h.u = first.u;
        h.v = first.v;
        h.entity = ref(h.face);
        if (boundary != nullptr) {
            const ClosestPoint b =
                im.boundary_closest(im.faces[boundary->face], boundary->in.boundary);
            h.entity = b.entity;
        }
        h.step_id = im.model->source_id(h.entity);
        out.push_back(h);
        if (!all)
            break;
        i = j;
    }
    return out;
}

std::vector<RayHit> QueryIndex::ray_cast(const Point3& origin, const Vector3& direction,
                                         bool all) const {
    return impl_->ray_cast(origin, direction, all, Impl::Solids::every());
}

std::vector<RayHit> QueryIndex::ray_cast(SolidId solid, const Point3& origin,
                                         const Vector3& direction, bool all) const {
    return impl_->ray_cast(origin, direction, all, Impl::Solids::one(solid));
}

}  // namespace brepscope::topology
