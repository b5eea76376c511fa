#include "brepscope/kernel/gauss_legendre.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace brepscope {

namespace {

GaussLegendre computed(int n) {
    if (n < 1) {
        throw std::invalid_argument("a Gauss-Legendre rule needs at least one point");
    }
    // Newton stops a few ulps of 1 from the root, the accuracy of the nodes themselves.
    constexpr double kNewtonStop = 4.0 * std::numeric_limits<double>::epsilon();
    constexpr int kNewtonMaxIterations = 100;
    GaussLegendre r;
    r.x.resize(static_cast<std::size_t>(n));
    r.w.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < (n + 1) / 2; ++i) {
        double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
        double pp = 1.0;
        for (int it = 0; it < kNewtonMaxIterations; ++it) {
            double p1 = 1.0, p2 = 0.0;
            for (int j = 0; j < n; ++j) {
                const double p3 = p2;
                p2 = p1;
                p1 = ((2.0 * j + 1.0) * z * p2 - j * p3) / (j + 1.0);
            }
            pp = n * (z * p1 - p2) / (z * z - 1.0);
            const double z1 = z;
            z = z1 - p1 / pp;
            if (std::abs(z - z1) <= kNewtonStop) {
                break;
            }
        }
        const double w = 2.0 / ((1.0 - z * z) * pp * pp);
        const auto lo = static_cast<std::size_t>(i), hi = static_cast<std::size_t>(n - 1 - i);
        r.x[lo] = 0.5 * (1.0 - z);
        r.x[hi] = 0.5 * (1.0 + z);
        r.w[lo] = r.w[hi] = 0.5 * w;
    }
    return r;
}

}  // namespace

GaussLegendre gauss_legendre(int n) {
    return n >= 1 && n <= kMaxKeptGaussPoints ? gauss_legendre_rule(n) : computed(n);
}

const GaussLegendre& gauss_legendre_rule(int n) {
    static const std::array<GaussLegendre, kMaxKeptGaussPoints> kept = [] {
        std::array<GaussLegendre, kMaxKeptGaussPoints> t;
        for (int k = 1; k <= kMaxKeptGaussPoints; ++k) {
            t[static_cast<std::size_t>(k - 1)] = computed(k);
        }
        return t;
    }();
    if (n < 1 || n > kMaxKeptGaussPoints) {
        throw std::invalid_argument("no kept Gauss-Legendre rule of " + std::to_string(n) +
                                    " points");
    }
    return kept[static_cast<std::size_t>(n - 1)];
}

}  // namespace brepscope
