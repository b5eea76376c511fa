#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "brepscope/kernel/gauss_legendre.hpp"

using namespace brepscope;

TEST_CASE("Gauss-Legendre rules on [0, 1] integrate x^k exactly up to k = 2n - 1",
          "[kernel][quadrature]") {
    for (int n = 1; n <= kMaxKeptGaussPoints; ++n) {
        INFO(n << " points");
        const GaussLegendre& g = gauss_legendre_rule(n);
        REQUIRE(g.x.size() == static_cast<std::size_t>(n));
        double total = 0.0;
        for (std::size_t i = 0; i < g.x.size(); ++i) {
            CHECK(g.x[i] > 0.0);
            CHECK(g.x[i] < 1.0);
            CHECK(g.w[i] > 0.0);
            if (i > 0) {
                CHECK(g.x[i] > g.x[i - 1]);
            }
            // Symmetric about 1/2.
            CHECK(std::abs(g.x[i] + g.x[g.x.size() - 1 - i] - 1.0) < 1e-15);
            total += g.w[i];
        }
        CHECK(std::abs(total - 1.0) < 1e-14);
        for (int k = 0; k <= 2 * n - 1; ++k) {
            double sum = 0.0;
            for (std::size_t i = 0; i < g.x.size(); ++i) {
                sum += g.w[i] * std::pow(g.x[i], k);
            }
            CHECK(std::abs(sum - 1.0 / (k + 1)) < 1e-14);
        }
        // And not beyond: x^(2n) is missed by (n!)^4 / ((2n + 1) ((2n)!)^2), the rule's
        // error term (measurable above round-off for the smaller rules).
        if (n <= 8) {
            double beyond = 0.0;
            for (std::size_t i = 0; i < g.x.size(); ++i) {
                beyond += g.w[i] * std::pow(g.x[i], 2 * n);
            }
            const double nf = std::tgamma(n + 1.0), n2f = std::tgamma(2.0 * n + 1.0);
            const double error = std::pow(nf, 4) / ((2 * n + 1) * n2f * n2f);
            CHECK(std::abs((1.0 / (2 * n + 1) - beyond) - error) < 1e-6 * error + 1e-15);
        }
    }
}

TEST_CASE("Gauss-Legendre: kept rules are the computed ones; other sizes are refused",
          "[kernel][quadrature]") {
    const GaussLegendre direct = gauss_legendre(7);
    CHECK(direct.x == gauss_legendre_rule(7).x);
    CHECK(direct.w == gauss_legendre_rule(7).w);
    CHECK(gauss_legendre(40).x.size() == 40);
    CHECK_THROWS_AS(gauss_legendre_rule(0), std::invalid_argument);
    CHECK_THROWS_AS(gauss_legendre_rule(kMaxKeptGaussPoints + 1), std::invalid_argument);
    CHECK_THROWS_AS(gauss_legendre(0), std::invalid_argument);
}
