#pragma once

// An axis-aligned bounding-box hierarchy over indexed items, built by median splits on the
// longest axis of the items' centres (ties by index: the same boxes give the same tree).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>
#include <vector>

#include "brepscope/kernel/types.hpp"

namespace brepscope::topology::detail {

struct Aabb {
    Vector3 lo = Vector3::Constant(std::numeric_limits<double>::infinity());
    Vector3 hi = Vector3::Constant(-std::numeric_limits<double>::infinity());

    bool empty() const { return !(lo.x() <= hi.x()); }
    void add(const Point3& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    void add(const Aabb& b) {
        if (!b.empty()) {
            lo = lo.cwiseMin(b.lo);
            hi = hi.cwiseMax(b.hi);
        }
    }
    void inflate(double d) {
        if (!empty()) {
            lo.array() -= d;
            hi.array() += d;
        }
    }
    Vector3 centre() const { return 0.5 * (lo + hi); }
    double diagonal() const { return empty() ? 0.0 : (hi - lo).norm(); }
    /// Squared distance from p to the box (0 inside).
    double distance2(const Point3& p) const {
        const Vector3 d = (lo - p).cwiseMax(p - hi).cwiseMax(Vector3::Zero());
        return d.squaredNorm();
    }
    /// The parameter interval [t0, t1] of o + t d inside the box, clipped to [0, tmax];
    /// false when the ray misses it. `inv` is 1 / d per component (infinite where 0).
    bool ray(const Point3& o, const Vector3& inv, double tmax, double& t0, double& t1) const {
        t0 = 0.0;
        t1 = tmax;
        for (int k = 0; k < 3; ++k) {
            double a = (lo[k] - o[k]) * inv[k], b = (hi[k] - o[k]) * inv[k];
            if (std::isnan(a) || std::isnan(b)) {  // a zero component: inside the slab or not
                if (o[k] < lo[k] || o[k] > hi[k])
                    return false;
                continue;
            }
            if (a > b)
                std::swap(a, b);
            t0 = std::max(t0, a);
            t1 = std::min(t1, b);
            if (t0 > t1)
                return false;
        }
        return true;
    }
};

class BoxTree {
  public:
    struct Node {
        Aabb box;
        std::uint32_t first = 0;  ///< leaf: first of `count` in order_; inner: left child
        std::uint32_t count = 0;  ///< 0 for an inner node (right child = first + 1... see build)
        std::uint32_t right = 0;
    };

    BoxTree() = default;
    explicit BoxTree(std::vector<Aabb> boxes) : boxes_(std::move(boxes)) {
        order_.resize(boxes_.size());
        std::iota(order_.begin(), order_.end(), 0u);
        if (!boxes_.empty()) {
            nodes_.reserve(2 * boxes_.size());
            build(0, static_cast<std::uint32_t>(order_.size()), 1);
        }
    }

    std::size_t nodes() const { return nodes_.size(); }
    std::size_t depth() const { return depth_; }
    const Aabb& box(std::uint32_t item) const { return boxes_[item]; }

    /// Best-first search: `exact(item, best2)` returns the squared distance of the item (or
    /// infinity) and may lower nothing itself; items whose boxes lie farther than the best
    /// so far are never visited. Returns the best squared distance.
    template <class Exact>
    double nearest(const Point3& p, Exact&& exact) const {
        double best = std::numeric_limits<double>::infinity();
        if (nodes_.empty())
            return best;
        using Entry = std::pair<double, std::uint32_t>;  // (box distance², node): ties by node
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
        queue.push({nodes_[0].box.distance2(p), 0});
        while (!queue.empty()) {
            const auto [d2, n] = queue.top();
            queue.pop();
            if (d2 > best)
                break;
            const Node& node = nodes_[n];
            if (node.count > 0) {
                for (std::uint32_t k = 0; k < node.count; ++k) {
                    const std::uint32_t item = order_[node.first + k];
                    if (boxes_[item].distance2(p) <= best)
                        best = std::min(best, exact(item, best));
                }
                continue;
            }
            for (const std::uint32_t child : {node.first, node.right}) {
                const double c2 = nodes_[child].box.distance2(p);
                if (c2 <= best)
                    queue.push({c2, child});
            }
        }
        return best;
    }

    /// Every item whose box the ray o + t d, 0 <= t <= tmax, passes through, in tree order.
    template <class Visit>
    void along_ray(const Point3& o, const Vector3& d, double tmax, Visit&& visit) const {
        if (nodes_.empty())
            return;
        const Vector3 inv = d.cwiseInverse();
        std::vector<std::uint32_t> stack{0};
        double t0 = 0.0, t1 = 0.0;
        while (!stack.empty()) {
            const Node& node = nodes_[stack.back()];
            stack.pop_back();
            if (!node.box.ray(o, inv, tmax, t0, t1))
                continue;
            if (node.count > 0) {
                for (std::uint32_t k = 0; k < node.count; ++k) {
                    const std::uint32_t item = order_[node.first + k];
                    if (boxes_[item].ray(o, inv, tmax, t0, t1))
                        visit(item);
                }
                continue;
            }
            stack.push_back(node.right);
            stack.push_back(node.first);
        }
    }

  private:
    static constexpr std::uint32_t kLeafSize = 4;

    std::uint32_t build(std::uint32_t begin, std::uint32_t end, std::size_t depth) {
        depth_ = std::max(depth_, depth);
        const auto index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.emplace_back();
        Aabb box, centres;
        for (std::uint32_t k = begin; k < end; ++k) {
            box.add(boxes_[order_[k]]);
            if (!boxes_[order_[k]].empty())
                centres.add(boxes_[order_[k]].centre());
        }
        nodes_[index].box = box;
        if (end - begin <= kLeafSize || centres.empty()) {
            nodes_[index].first = begin;
            nodes_[index].count = end - begin;
            return index;
        }
        int axis = 0;
        const Vector3 extent = centres.hi - centres.lo;
        if (extent.y() > extent[axis])
            axis = 1;
        if (extent.z() > extent[axis])
            axis = 2;
        const std::uint32_t mid = begin + (end - begin) / 2;
        const auto key = [&](std::uint32_t item) {
            return boxes_[item].empty() ? std::numeric_limits<double>::infinity()
                                        : boxes_[item].centre()[axis];
        };
        std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                         [&](std::uint32_t a, std::uint32_t b) {
                             const double ka = key(a), kb = key(b);
                             return ka < kb || (!(kb < ka) && a < b);
                         });
        const std::uint32_t left = build(begin, mid, depth + 1);
        const std::uint32_t right = build(mid, end, depth + 1);
        nodes_[index].first = left;
        nodes_[index].right = right;
        nodes_[index].count = 0;
        return index;
    }

    std::vector<Aabb> boxes_;
    std::vector<std::uint32_t> order_;
    std::vector<Node> nodes_;
    std::size_t depth_ = 0;
};

}  // namespace brepscope::topology::detail
