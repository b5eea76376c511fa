#include "analytic_ray_roots.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <type_traits>
#include <variant>

#include <Eigen/Eigenvalues>

namespace brepscope::topology::detail {

bool is_analytic(const Surface& s) {
    return std::holds_alternative<Plane>(s) || std::holds_alternative<CylindricalSurface>(s) ||
           std::holds_alternative<ConicalSurface>(s) ||
           std::holds_alternative<SphericalSurface>(s) ||
           std::holds_alternative<ToroidalSurface>(s);
}

namespace {

// The real roots of a polynomial (coefficients by ascending power), polished by Newton.
std::vector<double> real_roots(std::vector<double> c) {
    while (!c.empty() && c.back() == 0.0)  // exact zeros: the degree as written
        c.pop_back();
    std::vector<double> out;
    const int n = static_cast<int>(c.size()) - 1;
    if (n <= 0)
        return out;
    if (n == 1) {
        out.push_back(-c[0] / c[1]);
        return out;
    }
    if (n == 2) {
        const double a = c[2], b = c[1], cc = c[0];
        const double disc = b * b - 4 * a * cc;
        if (disc < 0.0) {
            // A tangency rounds either way: keep the double root when it nearly touches.
            if (disc > -1e-12 * b * b)
                out.push_back(-b / (2 * a));
            return out;
        }
        const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
        if (q != 0.0) {
            out.push_back(q / a);
            out.push_back(cc / q);
        } else {
            out.push_back(0.0);
        }
        std::sort(out.begin(), out.end());
        return out;
    }
    Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
    for (int i = 1; i < n; ++i)
        companion(i, i - 1) = 1.0;
    for (int i = 0; i < n; ++i)
        companion(i, n - 1) = -c[static_cast<std::size_t>(i)] / c[static_cast<std::size_t>(n)];
    const Eigen::EigenSolver<Eigen::MatrixXd> es(companion, false);
    const auto eval = [&](double t, double& df) {
        double f = 0.0;
        df = 0.0;
        for (int i = n; i >= 0; --i) {
            df = df * t + f;
            f = f * t + c[static_cast<std::size_t>(i)];
        }
        return f;
    };
    for (int i = 0; i < n; ++i) {
        const std::complex<double> z = es.eigenvalues()[i];
        if (std::abs(z.imag()) > 1e-6 * std::max(1.0, std::abs(z)))
            continue;
        double t = z.real();
        for (int it = 0; it < 8; ++it) {
            double df = 0.0;
            const double f = eval(t, df);
            if (df == 0.0)
                break;
            const double step = f / df;
            t -= step;
            if (std::abs(step) <= 1e-15 * std::max(1.0, std::abs(t)))
                break;
        }
        out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

// The ray o + t d against an analytic surface's implicit equation in its frame.
std::vector<double> analytic_ray_roots(const Surface& s, const Point3& o, const Vector3& d) {
    return std::visit(
        [&](const auto& surf) -> std::vector<double> {
            using S = std::decay_t<decltype(surf)>;
            if constexpr (std::is_same_v<S, Plane> || std::is_same_v<S, CylindricalSurface> ||
                          std::is_same_v<S, ConicalSurface> ||
                          std::is_same_v<S, SphericalSurface> ||
                          std::is_same_v<S, ToroidalSurface>) {
                const Frame& f = surf.frame();
                const Vector3 lo = f.to_local(o);
                const Vector3 ld(d.dot(f.x()), d.dot(f.y()), d.dot(f.z()));
                if constexpr (std::is_same_v<S, Plane>) {
                    return real_roots({lo.z(), ld.z()});
                } else if constexpr (std::is_same_v<S, CylindricalSurface>) {
                    const double r = surf.radius();
                    return real_roots({lo.x() * lo.x() + lo.y() * lo.y() - r * r,
                                       2 * (lo.x() * ld.x() + lo.y() * ld.y()),
                                       ld.x() * ld.x() + ld.y() * ld.y()});
                } else if constexpr (std::is_same_v<S, ConicalSurface>) {
                    // x² + y² = (r + z tan α)²; roots on the other nappe are kept (their
                    // points are still on the surface as parametrised with v unbounded).
                    const double r = surf.radius(), k = std::tan(surf.semi_angle());
                    const double a0 = r + lo.z() * k, a1 = ld.z() * k;
                    return real_roots({lo.x() * lo.x() + lo.y() * lo.y() - a0 * a0,
                                       2 * (lo.x() * ld.x() + lo.y() * ld.y()) - 2 * a0 * a1,
                                       ld.x() * ld.x() + ld.y() * ld.y() - a1 * a1});
                } else if constexpr (std::is_same_v<S, SphericalSurface>) {
                    const double r = surf.radius();
                    return real_roots({lo.squaredNorm() - r * r, 2 * lo.dot(ld), ld.squaredNorm()});
                } else {
                    // (|x|² + R² − r²)² = 4 R² (x² + y²)
                    const double big = surf.major_radius(), small = surf.minor_radius();
                    const double A = ld.squaredNorm(), B = 2 * lo.dot(ld),
                                 C = lo.squaredNorm() + big * big - small * small;
                    const double D = ld.x() * ld.x() + ld.y() * ld.y(),
                                 E = 2 * (lo.x() * ld.x() + lo.y() * ld.y()),
                                 F = lo.x() * lo.x() + lo.y() * lo.y();
                    const double k = 4 * big * big;
                    return real_roots({C * C - k * F, 2 * B * C - k * E, B * B + 2 * A * C - k * D,
                                       2 * A * B, A * A});
                }
            } else {
                return {};
            }
        },
        s);
}

}  // namespace brepscope::topology::detail
