#pragma once

#include <span>
#include <vector>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/interval.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/types.hpp"

namespace brepscope {

/// A B-spline curve of any degree, optionally rational (NURBS), clamped or not.
///
/// Knots are stored expanded. A periodic curve uses the usual unclamped representation in
/// which the last `degree` poles repeat the first `degree` ones; its parameter wraps over
/// the domain [k_p, k_{m-p}].
class BSplineCurve {
  public:
    /// Throws GeometryError on a wrong knot count, decreasing knots, non-positive weights,
    /// a weight count different from the pole count, or a degree out of range.
    /// An empty `weights` means non-rational.
    BSplineCurve(int degree, std::vector<double> knots, std::vector<Point3> poles,
                 std::vector<double> weights = {}, bool periodic = false);

    /// A periodic curve through the closed control polygon `poles` (not repeated) with
    /// uniform knots: the first `degree` poles (and weights) are appended to close it.
    static BSplineCurve periodic_uniform(int degree, std::vector<Point3> poles,
                                         std::vector<double> weights = {});

    int degree() const { return degree_; }
    const std::vector<double>& knots() const { return knots_; }
    const std::vector<Point3>& poles() const { return poles_; }
    /// Empty for a non-rational curve.
    const std::vector<double>& weights() const { return weights_; }
    bool is_rational() const { return !weights_.empty(); }
    double weight(std::size_t i) const { return weights_.empty() ? 1.0 : weights_[i]; }

    Point3 point(double t) const;
    CurveDerivatives derivatives(double t) const;
    Interval range() const { return domain_; }
    bool is_periodic() const { return periodic_; }
    double period() const { return periodic_ ? domain_.length() : 0.0; }

    /// Parameter mapped into the domain for a periodic curve; unchanged otherwise.
    double wrap(double t) const;

    /// The same curve with knot `t` inserted `times` times (Boehm, A5.1). A `t` within
    /// tol.parametric of an existing knot raises that knot's multiplicity, capped at the
    /// degree.
    BSplineCurve insert_knot(double t, int times = 1, const Tolerance& tol = {}) const;

    /// The same curve over the part `r` of its domain, clamped at both ends (knots raised
    /// to full multiplicity at r's ends, the poles outside dropped); parameters keep their
    /// values. Throws GeometryError for a periodic or unclamped curve or an `r` that is not
    /// a non-empty part of the domain.
    BSplineCurve restricted(Interval r, const Tolerance& tol = {}) const;

    BSplineCurve transformed(const Transform& t) const;

  private:
    int degree_;
    std::vector<double> knots_;
    std::vector<Point3> poles_;
    std::vector<double> weights_;
    bool periodic_;
    Interval domain_;
};

}  // namespace brepscope
