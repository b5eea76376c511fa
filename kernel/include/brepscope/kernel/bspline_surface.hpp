#pragma once

#include <optional>
#include <span>
#include <vector>

#include "brepscope/kernel/derivatives.hpp"
#include "brepscope/kernel/surface_domain.hpp"
#include "brepscope/kernel/tolerance.hpp"

namespace brepscope {

/// A tensor-product B-spline surface, optionally rational. Poles are a grid of
/// `u_count` × `v_count`, stored u-major: pole(i, j) = poles[i * v_count + j], i along u.
/// Periodic directions use the unclamped wrapped representation (see BSplineCurve).
class BSplineSurface {
  public:
    /// Throws GeometryError on inconsistent knot / pole / weight counts, decreasing knots,
    /// non-positive weights or a degree out of range. Empty `weights` means non-rational.
    BSplineSurface(int u_degree, int v_degree, std::vector<double> u_knots,
                   std::vector<double> v_knots, int u_count, int v_count, std::vector<Point3> poles,
                   std::vector<double> weights = {}, bool u_periodic = false,
                   bool v_periodic = false);

    int u_degree() const { return p_; }
    int v_degree() const { return q_; }
    const std::vector<double>& u_knots() const { return u_knots_; }
    const std::vector<double>& v_knots() const { return v_knots_; }
    int u_count() const { return nu_; }
    int v_count() const { return nv_; }
    const std::vector<Point3>& poles() const { return poles_; }
    const Point3& pole(int i, int j) const { return poles_[static_cast<std::size_t>(i * nv_ + j)]; }
    const std::vector<double>& weights() const { return weights_; }
    bool is_rational() const { return !weights_.empty(); }
    double weight(int i, int j) const {
        return weights_.empty() ? 1.0 : weights_[static_cast<std::size_t>(i * nv_ + j)];
    }

    Point3 point(double u, double v) const;
    SurfaceDerivatives derivatives(double u, double v) const;
    /// The point, Su and Sv of derivatives() (bit for bit: the same operations), without
    /// the second derivatives (left zero) at about half the cost: for quadratures that
    /// need only the Jacobian.
    SurfaceDerivatives first_derivatives(double u, double v) const;
    /// first_derivatives() at every point (us[i], vs[j]) of a grid, into
    /// out[j * us.size() + i] (out.size() must be us.size() × vs.size()): to round-off the
    /// same values, at a fraction of the cost for high degrees, since the sums over the
    /// poles are factored (each v node's row sums serve every u node).
    void first_derivatives_grid(std::span<const double> us, std::span<const double> vs,
                                std::span<SurfaceDerivatives> out) const;
    /// Su × Sv normalised; at a degenerate point (a collapsed pole row) the limit normal
    /// from the second derivatives; nullopt when even that vanishes.
    std::optional<Vector3> unit_normal(double u, double v, const Tolerance& tol = {}) const;
    SurfaceDomain domain() const { return domain_; }
    bool is_u_periodic() const { return u_periodic_; }
    bool is_v_periodic() const { return v_periodic_; }
    double u_period() const { return u_periodic_ ? domain_.u.length() : 0.0; }
    double v_period() const { return v_periodic_ ? domain_.v.length() : 0.0; }
    /// Boundary rows/columns of the pole grid whose poles coincide within tol.linear.
    Singularities singularities(const Tolerance& tol = {}) const;

    /// The same surface over the rectangle u x v of its domain (BSplineCurve::restricted
    /// along each direction: where writers extend a patch beyond the face it carries, the
    /// face's own piece). Throws GeometryError for a periodic or unclamped direction.
    BSplineSurface restricted(Interval u, Interval v, const Tolerance& tol = {}) const;

    BSplineSurface transformed(const Transform& t) const;

  private:
    int p_, q_;
    std::vector<double> u_knots_, v_knots_;
    int nu_, nv_;
    std::vector<Point3> poles_;
    std::vector<double> weights_;
    bool u_periodic_, v_periodic_;
    SurfaceDomain domain_;
};

}  // namespace brepscope
