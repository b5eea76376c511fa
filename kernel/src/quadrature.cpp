#include "brepscope/kernel/quadrature.hpp"

#include "brepscope/kernel/gauss_legendre.hpp"

#include <cmath>
#include <vector>

namespace brepscope {

namespace {

constexpr int kOrder = 10;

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
    };
    const double whole = apply(f, a, b);
    std::vector<Piece> stack{{a, b, whole}};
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
        if (diff <= budget || open >= max_intervals || !(mid > piece.a && mid < piece.b)) {
            total += left + right;
            error += diff;
            ++intervals;
            continue;
        }
        stack.push_back({mid, piece.b, right});
        stack.push_back({piece.a, mid, left});
        scale = std::max(scale, std::abs(total + left + right));
    }
    return {total, error, intervals};
}

}  // namespace brepscope
