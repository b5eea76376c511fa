#include "brepscope/kernel/knot_vector.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope::knots {

void validate(std::span<const double> knots, int degree, int pole_count) {
    if (degree < 1 || degree > kMaxBSplineDegree) {
        throw GeometryError(GeometryErrorKind::unsupported_degree,
                            "B-spline degree " + std::to_string(degree) + " is outside [1, " +
                                std::to_string(kMaxBSplineDegree) + "]");
    }
    if (pole_count < degree + 1) {
        throw GeometryError(GeometryErrorKind::invalid_poles,
                            "B-spline of degree " + std::to_string(degree) + " needs at least " +
                                std::to_string(degree + 1) + " poles, got " +
                                std::to_string(pole_count));
    }
    const std::size_t expected = static_cast<std::size_t>(pole_count + degree + 1);
    if (knots.size() != expected) {
        throw GeometryError(
            GeometryErrorKind::invalid_knots,
            "knot vector has " + std::to_string(knots.size()) +
                " knots, expected poles + degree + 1 = " + std::to_string(expected));
    }
    for (std::size_t i = 0; i < knots.size(); ++i) {
        if (!std::isfinite(knots[i])) {
            throw GeometryError(GeometryErrorKind::invalid_knots,
                                "knot " + std::to_string(i) + " is not finite");
        }
        if (i > 0 && knots[i] < knots[i - 1]) {
            throw GeometryError(GeometryErrorKind::invalid_knots,
                                "knot vector decreases at index " + std::to_string(i));
        }
    }
    const Interval d = domain(knots, degree);
    if (!(d.hi > d.lo)) {
        throw GeometryError(GeometryErrorKind::invalid_knots, "knot vector has an empty domain");
    }
}

std::vector<double> expand(std::span<const double> values, std::span<const int> multiplicities) {
    if (values.size() != multiplicities.size()) {
        throw GeometryError(GeometryErrorKind::invalid_knots,
                            "knot values and multiplicities differ in count");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (multiplicities[i] < 1) {
            throw GeometryError(GeometryErrorKind::invalid_knots,
                                "knot multiplicity must be at least 1");
        }
        out.insert(out.end(), static_cast<std::size_t>(multiplicities[i]), values[i]);
    }
    return out;
}

Interval domain(std::span<const double> knots, int degree) {
    const std::size_t p = static_cast<std::size_t>(degree);
    return {knots[p], knots[knots.size() - 1 - p]};
}

int find_span(std::span<const double> knots, int degree, double u) {
    const int n = static_cast<int>(knots.size()) - degree - 2;  // index of the last pole
    // Written so that a NaN parameter takes this branch: every comparison with NaN is false,
    // and the binary search below would return one span past the last.
    if (!(u < knots[static_cast<std::size_t>(n + 1)])) {
        // Right end of the domain belongs to the last non-empty span.
        int i = n;
        while (i > degree &&
               !(knots[static_cast<std::size_t>(i)] < knots[static_cast<std::size_t>(i + 1)])) {
            --i;
        }
        return i;
    }
    if (u <= knots[static_cast<std::size_t>(degree)]) {
        int i = degree;
        while (i < n &&
               !(knots[static_cast<std::size_t>(i)] < knots[static_cast<std::size_t>(i + 1)])) {
            ++i;
        }
        return i;
    }
    // Binary search for knots[i] <= u < knots[i+1].
    const auto first = knots.begin() + degree;
    const auto last = knots.begin() + n + 2;
    const auto it = std::upper_bound(first, last, u);
    return static_cast<int>(it - knots.begin()) - 1;
}

void basis_functions(std::span<const double> knots, int degree, int span, double u, double* n) {
    double left[kMaxBSplineDegree + 1], right[kMaxBSplineDegree + 1];
    n[0] = 1.0;
    for (int j = 1; j <= degree; ++j) {
        left[j] = u - knots[static_cast<std::size_t>(span + 1 - j)];
        right[j] = knots[static_cast<std::size_t>(span + j)] - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double temp = n[r] / (right[r + 1] + left[j - r]);
            n[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        n[j] = saved;
    }
}

namespace {

// A2.3 with the degree a compile-time constant when Degree >= 0 (the loops then unroll, as
// the pragmas ask: GCC's -O2 keeps small loops rolled; the operations are the same, so the
// values are bit for bit those of the run-time degree).
template <int Degree>
void basis_derivatives_of(std::span<const double> knots, int degree, int span, double u, int order,
                          double* ders) {
    const int p = Degree >= 0 ? Degree : degree;
    constexpr int kMax = kMaxBSplineDegree + 1;
    double ndu[kMax][kMax];
    double left[kMax], right[kMax];
    double a[2][kMax];
    ndu[0][0] = 1.0;
#pragma GCC unroll 8
    for (int j = 1; j <= p; ++j) {
        left[j] = u - knots[static_cast<std::size_t>(span + 1 - j)];
        right[j] = knots[static_cast<std::size_t>(span + j)] - u;
        double saved = 0.0;
#pragma GCC unroll 8
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];
            const double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
#pragma GCC unroll 8
    for (int j = 0; j <= p; ++j) {
        ders[j] = ndu[j][p];
    }
    const int n = std::min(order, p);
#pragma GCC unroll 8
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
#pragma GCC unroll 8
        for (int k = 1; k <= n; ++k) {
            double d = 0.0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
#pragma GCC unroll 8
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            ders[k * (p + 1) + r] = d;
            std::swap(s1, s2);
        }
    }
    double factor = p;
#pragma GCC unroll 8
    for (int k = 1; k <= n; ++k) {
#pragma GCC unroll 8
        for (int j = 0; j <= p; ++j) {
            ders[k * (p + 1) + j] *= factor;
        }
        factor *= (p - k);
    }
#pragma GCC unroll 8
    for (int k = n + 1; k <= order; ++k) {
#pragma GCC unroll 8
        for (int j = 0; j <= p; ++j) {
            ders[k * (p + 1) + j] = 0.0;
        }
    }
}

}  // namespace

void basis_derivatives(std::span<const double> knots, int degree, int span, double u, int order,
                       double* ders) {
    switch (degree) {
        case 1:
            return basis_derivatives_of<1>(knots, degree, span, u, order, ders);
        case 2:
            return basis_derivatives_of<2>(knots, degree, span, u, order, ders);
        case 3:
            return basis_derivatives_of<3>(knots, degree, span, u, order, ders);
        default:
            return basis_derivatives_of<-1>(knots, degree, span, u, order, ders);
    }
}

Distinct distinct(std::span<const double> knots, const Tolerance& tol) {
    Distinct out;
    for (double k : knots) {
        if (!out.values.empty() && tol.same_parameter(out.values.back(), k)) {
            ++out.multiplicities.back();
        } else {
            out.values.push_back(k);
            out.multiplicities.push_back(1);
        }
    }
    return out;
}

std::vector<double> normalized(std::span<const double> knots, int degree) {
    const Interval d = domain(knots, degree);
    const double scale = 1.0 / d.length();
    std::vector<double> out(knots.size());
    std::transform(knots.begin(), knots.end(), out.begin(),
                   [&](double k) { return (k - d.lo) * scale; });
    return out;
}

bool same_knot_vector(std::span<const double> a, std::span<const double> b, int degree,
                      const Tolerance& tol, bool normalize) {
    if (a.size() != b.size()) {
        return false;
    }
    if (!normalize) {
        return std::equal(a.begin(), a.end(), b.begin(),
                          [&](double x, double y) { return tol.same_parameter(x, y); });
    }
    const std::vector<double> na = normalized(a, degree), nb = normalized(b, degree);
    return std::equal(na.begin(), na.end(), nb.begin(),
                      [&](double x, double y) { return tol.same_parameter(x, y); });
}

}  // namespace brepscope::knots
