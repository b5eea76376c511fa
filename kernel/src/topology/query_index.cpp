// The query index's construction and its batch queries; the queries themselves live beside
// it, one concept a file (query_index_impl.hpp says which).

#include "brepscope/kernel/topology/query_index.hpp"

#include <algorithm>
#include <memory>
#include <thread>

#include "query_index_impl.hpp"

namespace brepscope::topology {

QueryIndex::QueryIndex(const Model& model, const Tolerance& tol) : impl_(std::make_unique<Impl>()) {
    impl_->model = &model;
    impl_->tol = tol;
    impl_->build();
}
QueryIndex::~QueryIndex() = default;
QueryIndex::QueryIndex(QueryIndex&&) noexcept = default;
QueryIndex& QueryIndex::operator=(QueryIndex&&) noexcept = default;

const Model& QueryIndex::model() const {
    return *impl_->model;
}
const Tolerance& QueryIndex::tolerance() const {
    return impl_->tol;
}

QueryIndex::Stats QueryIndex::stats() const {
    return {impl_->faces.size(), impl_->edges.size(), impl_->tree.nodes(), impl_->tree.depth()};
}

namespace {

template <class Out, class F>
std::vector<Out> in_parallel(std::size_t n, unsigned threads, F&& one) {
    std::vector<Out> out(n);
    unsigned t = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    t = static_cast<unsigned>(std::min<std::size_t>(t, std::max<std::size_t>(n, 1)));
    if (t <= 1) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = one(i);
        return out;
    }
    std::vector<std::thread> pool;
    for (unsigned k = 0; k < t; ++k)
        pool.emplace_back([&, k] {
            for (std::size_t i = k; i < n; i += t)  // interleaved: costs vary along a scan
                out[i] = one(i);
        });
    for (std::thread& th : pool)
        th.join();
    return out;
}

}  // namespace

std::vector<Classification> QueryIndex::classify(SolidId solid, std::span<const Point3> points,
                                                 unsigned threads) const {
    return in_parallel<Classification>(points.size(), threads,
                                       [&](std::size_t i) { return classify(solid, points[i]); });
}

std::vector<std::optional<ClosestPoint>> QueryIndex::closest(std::span<const Point3> points,
                                                             unsigned threads) const {
    return in_parallel<std::optional<ClosestPoint>>(
        points.size(), threads, [&](std::size_t i) { return closest(points[i]); });
}

std::vector<std::vector<RayHit>> QueryIndex::ray_cast(std::span<const Ray> rays, bool all,
                                                      unsigned threads) const {
    return in_parallel<std::vector<RayHit>>(rays.size(), threads, [&](std::size_t i) {
        return ray_cast(rays[i].origin, rays[i].direction, all);
    });
}

}  // namespace brepscope::topology
