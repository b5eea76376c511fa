#include "brepscope/kernel/quadrature.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace brepscope {

namespace {

constexpr int kOrder = 10;

struct GaussLegendreRule {
    std::array<double, kOrder> nodes{};
    std::array<double, kOrder> weights{};

    // Nodes are the roots of P_n, found by Newton from Chebyshev-like guesses; computed
    // once, so no table of magic numbers is needed.
    GaussLegendreRule() {
        for (int i = 0; i < kOrder; ++i) {
            double x = std::cos(std::numbers::pi * (i + 0.75) / (kOrder + 0.5));
            double dp = 0.0;
            for (int it = 0; it < 100; ++it) {
                double p0 = 1.0, p1 = x;
                for (int k = 2; k <= kOrder; ++k) {
                    const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = kOrder * (x * p1 - p0) / (x * x - 1.0);
                const double dx = p1 / dp;
                x -= dx;
                if (std::abs(dx) <= 4.0 * std::numeric_limits<double>::epsilon()) {
                    break;
                }
            }
            nodes[static_cast<std::size_t>(i)] = x;
            weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * dp * dp);
        }
    }

    double apply(const std::function<double(double)>& f, double a, double b) const {
        const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
        double sum = 0.0;
        for (int i = 0; i < kOrder; ++i) {
            sum += weights[static_cast<std::size_t>(i)] *
                   f(mid + half * nodes[static_cast<std::size_t>(i)]);
        }
        return sum * half;
    }
};

const GaussLegendreRule& rule() {
    static const GaussLegendreRule r;
    return r;
}

}  // namespace

QuadratureResult integrate(const std::function<double(double)>& f, double a, double b,
                           double relative_accuracy, int max_intervals) {
    const GaussLegendreRule& gl = rule();
    if (!(b > a)) {
        return {0.0, 0.0, 0};
    }
    struct Piece {
        double a, b, whole;
    };
    const double whole = gl.apply(f, a, b);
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
        const double left = gl.apply(f, piece.a, mid);
        const double right = gl.apply(f, mid, piece.b);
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
