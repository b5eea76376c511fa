#include "brepscope/kernel/quadrature.hpp"

#include "brepscope/kernel/gauss_legendre.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace brepscope {

namespace {

constexpr int kOrder = 10;
// A piece whose halves disagree with it at least a tenth as much as its parent's did
// is not converging (a smooth integrand's disagreement falls by about 2^-20 per halving
// with this rule); when that disagreement is also below kStallRelative of the piece's value
// it is the integrand's own round-off (a B-spline's derivative evaluated far from the
// parameter origin is noisy at 1e-12), which no halving removes: the piece is accepted,
// its disagreement counted in the error estimate.
constexpr double kStallFraction = 0.1;
constexpr double kStallRelative = 1e-9;

// The kOrder-point rule on [a, b].
double apply(const std::function<double(double)>& f, double a, double b) {
    const GaussLegendre& g = gauss_legendre_rule(kOrder);
    double sum = 0.0;
    for (std::size_t i = 0; i < g.x.size(); ++i) {
        sum += g.w[i] * f(a + (b - a) * g.x[i]);
    }
    return sum * (b - a);
}

}  // namespace

QuadratureResult integrate(const std::function<double(double)>& f, double a, double b,
                           double relative_accuracy, int max_intervals) {
    if (!(b > a)) {
        return {0.0, 0.0, 0};
    }
    struct Piece {
        double a, b, whole;
        double parent_diff;  // its parent's disagreement; infinity for the whole interval
    };
    const double whole = apply(f, a, b);
    std::vector<Piece> stack{{a, b, whole, std::numeric_limits<double>::infinity()}};
    double total = 0.0, error = 0.0;
    int intervals = 0;
    const double span = b - a;
    // The accuracy target is relative to the magnitude of the whole integral; refined as
    // pieces are accepted.
    double scale = std::abs(whole);
    while (!stack.empty()) {
        const Piece piece = stack.back();
        stack.pop_back();
        const double mid = 0.5 * (piece.a + piece.b);
        const double left = apply(f, piece.a, mid);
        const double right = apply(f, mid, piece.b);
        const double diff = std::abs(left + right - piece.whole);
        const double budget = relative_accuracy * scale * (piece.b - piece.a) / span;
        const int open = intervals + static_cast<int>(stack.size()) + 2;
        const bool stalled = diff >= kStallFraction * piece.parent_diff &&
                             diff <= kStallRelative * std::abs(left + right);
        if (diff <= budget || stalled || open >= max_intervals ||
            !(mid > piece.a && mid < piece.b)) {
            total += left + right;
            error += diff;
            ++intervals;
            continue;
        }
        stack.push_back({mid, piece.b, right, diff});
        stack.push_back({piece.a, mid, left, diff});
        scale = std::max(scale, std::abs(total + left + right));
    }
    return {total, error, intervals};
}

}  // namespace brepscope
