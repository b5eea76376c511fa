#pragma once
// Points drawn uniformly in a box, reproducibly (a fixed seed), for query tests.

#include <random>
#include <vector>

#include "brepscope/kernel/types.hpp"

namespace brepscope::test_support {

inline std::vector<Point3> random_points(int n, const Vector3& lo, const Vector3& hi,
                                         unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Point3> out;
    for (int i = 0; i < n; ++i)
        out.push_back(lo + (hi - lo).cwiseProduct(Vector3(unit(rng), unit(rng), unit(rng))));
    return out;
}

}  // namespace brepscope::test_support
