#pragma once

#include <vector>

namespace brepscope {

/// The n-point Gauss–Legendre rule on [0, 1]: nodes x (ascending) and weights w summing
/// to 1, exact for polynomials of degree 2n − 1. Computed, not tabulated: the nodes are the
/// roots of P_n by Newton's method from Chebyshev-like guesses, to a few ulps.
struct GaussLegendre {
    std::vector<double> x, w;
};

/// Rules of up to this many points are computed once and kept.
inline constexpr int kMaxKeptGaussPoints = 32;

/// The rule with n >= 1 points, by value: a copy of the kept rule for n <=
/// kMaxKeptGaussPoints, computed for the call beyond.
GaussLegendre gauss_legendre(int n);
/// The same for 1 <= n <= kMaxKeptGaussPoints, computed once (on first use of any) and
/// shared, also between threads; std::invalid_argument for other n.
const GaussLegendre& gauss_legendre_rule(int n);

}  // namespace brepscope
