#pragma once

#include <span>
#include <vector>

#include "brepscope/kernel/interval.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// Highest B-spline degree the kernel evaluates; bounds the stack buffers of evaluation.
inline constexpr int kMaxBSplineDegree = 31;

/// Knot vectors are stored expanded (each knot repeated by its multiplicity), as in
/// Piegl & Tiller. These are the classic algorithms on them.
namespace knots {

/// Checks a knot vector for `pole_count` control points of `degree`: length
/// pole_count + degree + 1, non-decreasing, non-empty domain. Throws GeometryError.
void validate(std::span<const double> knots, int degree, int pole_count);

/// Expand (value, multiplicity) pairs, as STEP writes them, into a full knot vector.
std::vector<double> expand(std::span<const double> values, std::span<const int> multiplicities);

/// The valid parameter domain [k_p, k_{m-p}].
Interval domain(std::span<const double> knots, int degree);

/// Index i of the span [k_i, k_{i+1}) that holds u, with degree <= i <= n (n = poles-1);
/// u outside the domain is taken at the nearest end (A2.1).
int find_span(std::span<const double> knots, int degree, double u);

/// Non-zero basis functions N_{span-p..span, p}(u), written to n[0..p] (A2.2): the cheap
/// path when no derivative is needed.
void basis_functions(std::span<const double> knots, int degree, int span, double u, double* n);

/// Non-zero basis functions N_{span-p..span, p}(u) and their derivatives up to `order`
/// (<= 2), written to ders[k * (p + 1) + j] (A2.3).
void basis_derivatives(std::span<const double> knots, int degree, int span, double u, int order,
                       double* ders);

/// Distinct knot values with their multiplicities; values closer than tol.parametric
/// are merged.
struct Distinct {
    std::vector<double> values;
    std::vector<int> multiplicities;
};
Distinct distinct(std::span<const double> knots, const Tolerance& tol);

/// The knot vector mapped affinely so that its domain is [0, 1].
std::vector<double> normalized(std::span<const double> knots, int degree);

/// Same knot vector within tol.parametric, element by element (so multiplicities must
/// match). With `normalize`, both are first mapped to a [0, 1] domain, so knot vectors that
/// differ by an affine reparametrisation compare equal.
bool same_knot_vector(std::span<const double> a, std::span<const double> b, int degree,
                      const Tolerance& tol, bool normalize = true);

}  // namespace knots
}  // namespace brepscope
