// The only translation unit that includes CGAL (compile time: keep it that way).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>
#include <limits>

#include "cdt.hpp"

namespace brepscope::analysis::measures::detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();

struct VertexInfo {
    std::uint32_t index = kNoIndex;
};
struct FaceInfo {
    int nesting = -1;
};

using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: crossing constraints (a self-intersecting trimming loop in a bad
// file) are split at a computed intersection point instead of throwing.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

}  // namespace

struct DomainTriangulation::Impl {
    Cdt cdt;
    bool marked = false;
};

DomainTriangulation::DomainTriangulation(
    const std::vector<Point2>& points,
    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& segments)
    : impl_(std::make_unique<Impl>()) {
    // points_[i] is input point i; points merged by CGAL (coincident) share the vertex of
    // the first of them, which alias_ names.
    points_ = points;
    std::vector<Cdt::Vertex_handle> handles;
    handles.reserve(points.size());
    // Boundary points come loop by loop in order: each is located from the last one's face,
    // a step or two away, rather than walked to from wherever the triangulation starts (on
    // a face with thousands of holes, a walk across all of them per point).
    Cdt::Face_handle near;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Cdt::Vertex_handle v =
            impl_->cdt.insert(K::Point_2(points[i].x(), points[i].y()), near);
        near = v->face();
        if (v->info().index == kNoIndex) {
            v->info().index = static_cast<std::uint32_t>(i);
        }
        alias_.push_back(v->info().index);
        handles.push_back(v);
    }
    for (const auto& [a, b] : segments) {
        if (handles[a] != handles[b]) {
            impl_->cdt.insert_constraint(handles[a], handles[b]);
        }
    }
    // Steiner points at crossing constraints carry no index yet.
    for (auto v = impl_->cdt.finite_vertices_begin(); v != impl_->cdt.finite_vertices_end(); ++v) {
        if (v->info().index == kNoIndex) {
            v->info().index = static_cast<std::uint32_t>(points_.size());
            points_.emplace_back(v->point().x(), v->point().y());
            ++steiner_;
        }
    }
}

DomainTriangulation::~DomainTriangulation() = default;

std::uint32_t DomainTriangulation::insert(const Point2& p) {
    const Cdt::Vertex_handle v = impl_->cdt.insert(K::Point_2(p.x(), p.y()));
    if (v->info().index == kNoIndex) {
        v->info().index = static_cast<std::uint32_t>(points_.size());
        points_.push_back(p);
    }
    impl_->marked = false;
    return v->info().index;
}

std::vector<std::array<std::uint32_t, 3>> DomainTriangulation::domain_triangles() {
    Cdt& cdt = impl_->cdt;
    if (cdt.dimension() < 2) {
        return {};  // collinear or too few points: no area
    }
    // Nesting depth by flood fill from the infinite face, crossing one constraint per
    // level (CGAL's polygon-with-holes recipe): odd depth is inside the trimmed domain.
    for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) {
        f->info().nesting = -1;
    }
    std::deque<Cdt::Edge> border;
    auto flood = [&](Cdt::Face_handle start, int level) {
        if (start->info().nesting != -1) {
            return;
        }
        std::deque<Cdt::Face_handle> queue{start};
        while (!queue.empty()) {
            const Cdt::Face_handle fh = queue.front();
            queue.pop_front();
            if (fh->info().nesting != -1) {
                continue;
            }
            fh->info().nesting = level;
            for (int i = 0; i < 3; ++i) {
                const Cdt::Face_handle n = fh->neighbor(i);
                if (n->info().nesting == -1) {
                    if (cdt.is_constrained(Cdt::Edge(fh, i))) {
                        border.emplace_back(fh, i);
                    } else {
                        queue.push_back(n);
                    }
                }
            }
        }
    };
    flood(cdt.infinite_face(), 0);
    while (!border.empty()) {
        const Cdt::Edge e = border.front();
        border.pop_front();
        const Cdt::Face_handle n = e.first->neighbor(e.second);
        if (n->info().nesting == -1) {
            flood(n, e.first->info().nesting + 1);
        }
    }
    impl_->marked = true;
    std::vector<std::array<std::uint32_t, 3>> out;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (f->info().nesting % 2 == 1) {
            // CGAL faces are counter-clockwise.
            out.push_back({f->vertex(0)->info().index, f->vertex(1)->info().index,
                           f->vertex(2)->info().index});
        }
    }
    return out;
}

}  // namespace brepscope::analysis::measures::detail
