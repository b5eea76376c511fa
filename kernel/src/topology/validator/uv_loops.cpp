// The rules of a face's loops in its (u, v) domain: no loop crosses itself, the outer
// loop runs counter-clockwise about the face normal and the inner ones clockwise, and the
// face is not thinner than the linear tolerance.

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "checker.hpp"

namespace brepscope::topology::detail {

namespace {

// The zero-area rule's screen: a face whose coarse area exceeds the limit by this many of
// the coarse rules' disagreements is not zero-area, as with the full rule.
constexpr double kAreaScreeningMargin = 8.0;

}  // namespace

void Checker::uv_rules() {
    for (const FaceId f : m_.faces()) {
        if (bad_face_[f.index()]) {
            continue;
        }
        bool usable = true;  // every loop images to a closed, simple polygon
        bool any_edge_loop = false;
        struct Info {
            LoopId loop;
            double area;
        };
        std::vector<Info> infos;
        std::vector<UvLoop> images;  // of the edge loops, for the area
        for (const LoopId l : face_loops(m_, f)) {
            if (!m_.loop(l).first.valid()) {
                continue;
            }
            any_edge_loop = true;
            if (!cycle(l) || bad_loop_[l.index()]) {
                usable = false;
                continue;
            }
            std::optional<UvLoop> uv;
            try {
                if (opt_.loop_image) {
                    uv = opt_.loop_image(m_, l);
                }
                if (!uv) {
                    uv = uv_loop(m_, l, tol_);
                }
            } catch (const std::exception&) {
                uv.reset();
            }
            if (!uv) {
                usable = false;
                continue;
            }
            if (!uv->through_pole && !uv->across_closure) {
                // Where two pieces meet, their images may miss each other by what the
                // vertex's tolerance allows and so cross there: not the loop crossing.
                const Surface& surface = m_.face_surface(f);
                std::vector<std::pair<Point3, double>> corners;
                for (const HalfEdgeId h : uv->pieces) {
                    const VertexId v = m_.start_vertex(h);
                    if (m_.contains(v)) {
                        corners.emplace_back(m_.vertex(v).point,
                                             std::max(tol_.linear(), m_.vertex(v).tolerance));
                    }
                }
                const auto at_corner = [&](const Point2& x) {
                    const Point3 p = point(surface, x.x(), x.y());
                    return std::any_of(corners.begin(), corners.end(), [&](const auto& c) {
                        return (p - c.first).norm() <= c.second;
                    });
                };
                if (const auto x =
                        first_self_intersection(uv->points, uv->closed, tol_, at_corner)) {
                    auto piece_of = [&](std::size_t seg) {
                        const auto it =
                            std::upper_bound(uv->piece_start.begin(), uv->piece_start.end(), seg);
                        const std::size_t k =
                            static_cast<std::size_t>(it - uv->piece_start.begin()) - 1;
                        return uv->pieces[std::min(k, uv->pieces.size() - 1)];
                    };
                    emit(DiagnosticKind::loop_self_intersection, ref(l),
                         {ref(f), ref(piece_of(x->first)), ref(piece_of(x->second))}, {},
                         "the loop crosses itself in the face's (u, v) domain");
                    usable = false;
                    continue;
                }
            }
            if (!uv->closed || uv->through_pole) {
                usable = false;
                continue;
            }
            const double sign = m_.face(f).same_sense ? 1.0 : -1.0;
            infos.push_back({l, sign * signed_area(uv->points)});
            images.push_back(std::move(*uv));
        }
        if (!usable || !any_edge_loop || infos.empty()) {
            continue;
        }
        // The outer loop: the declared one, or the largest when none or several are.
        std::size_t outer = infos.size();
        std::size_t declared = 0;
        for (std::size_t i = 0; i < infos.size(); ++i) {
            if (m_.loop(infos[i].loop).outer) {
                ++declared;
                outer = i;
            }
        }
        if (declared != 1) {
            outer = 0;
            for (std::size_t i = 1; i < infos.size(); ++i) {
                if (std::abs(infos[i].area) > std::abs(infos[outer].area)) {
                    outer = i;
                }
            }
        }
        bool oriented = true;
        for (std::size_t i = 0; i < infos.size(); ++i) {
            if (seam_only_loop(m_, infos[i].loop)) {
                continue;  // runs either way round for the same face
            }
            const bool want_positive = i == outer;
            const bool positive = infos[i].area > 0.0;
            const bool negative = infos[i].area < 0.0;
            if ((want_positive && negative) || (!want_positive && positive)) {
                oriented = false;
                emit(DiagnosticKind::loop_orientation, ref(infos[i].loop), {ref(f)},
                     std::abs(infos[i].area),
                     want_positive ? "outer loop runs clockwise about the face normal"
                                   : "inner loop runs counter-clockwise about the face normal");
            }
        }
        if (!oriented) {
            continue;
        }
        // Zero area: thinner than the linear tolerance on average, A <= tol * perimeter.
        double perimeter = 0.0;
        for (const LoopId l : face_loops(m_, f)) {
            const std::vector<Point3> pts = loop_points(m_, l);
            for (std::size_t i = 0; i < pts.size(); ++i) {
                perimeter += (pts[(i + 1) % pts.size()] - pts[i]).norm();
            }
        }
        const double limit = tol_.linear() * perimeter;
        std::optional<double> area;
        if (opt_.face_area) {
            area = opt_.face_area(m_, f);
        }
        if (!area) {
            try {
                // Almost every face is far above the limit, which two coarse rules
                // settle; the others get the full rule, which also gives the value.
                const AreaEstimate screen = face_area_estimate(m_, f, images);
                if (std::abs(screen.area) - limit > kAreaScreeningMargin * screen.error) {
                    continue;
                }
                area = face_area(m_, f, images);
            } catch (const std::exception&) {
                area.reset();
            }
        }
        if (!area) {
            continue;
        }
        if (std::abs(*area) <= limit) {
            emit(DiagnosticKind::zero_area_face, ref(f), {}, std::abs(*area),
                 "face area is below the linear tolerance times its perimeter");
        }
    }
}

}  // namespace brepscope::topology::detail
