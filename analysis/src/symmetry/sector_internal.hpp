#pragma once

// Internal pieces of the sector cut shared by sector_meridians.cpp (what a half-plane
// through the axis cuts from a surface, and where it crosses an edge), sector.cpp (the cut)
// and sector_plan.cpp (where to cut).

#include <cmath>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "brepscope/analysis/sector.hpp"
#include "brepscope/kernel/curve.hpp"
#include "brepscope/kernel/curve_projection.hpp"
#include "brepscope/kernel/surface.hpp"
#include "brepscope/kernel/tolerance.hpp"
#include "brepscope/kernel/topology/model.hpp"

#include "axis_frame.hpp"

namespace brepscope::analysis {

/// The surfaces a half-plane through `axis` may cut, because the cut curve has a closed
/// form: a plane normal to the axis (a radial line), a cylinder or cone about it (a line),
/// a sphere centred on it or a torus about it (a circle arc), a surface of revolution about
/// it whose profile lies in a half-plane through it (that profile, turned). Other
/// axisymmetric surfaces (B-spline and offset surfaces) are not cut.
bool cuttable_surface(const Surface& s, const Axis& axis, const Tolerance& tol);

/// The wedge of pattern instance `instance` (0-based) of a full-circle pattern: from the
/// cut half-plane before the instance, midway between it and the previous one, by `step`.
Wedge pattern_wedge(const Pattern& pattern, std::size_t instance);

/// A start angle near `preferred` at which both half-planes of a wedge of `span` cross
/// only faces on cuttable surfaces and pass no vertex: `preferred` itself when it is clear
/// of them by a hundredth of `window`, else the middle of the widest clear interval of
/// [preferred - window/2, preferred + window/2]. A face's angular extent is read from its
/// boundary (angular_extent). nullopt, with the faces in the way, when nothing is clear.
std::optional<double> clear_cut_start(const topology::Model& model, topology::SolidId solid,
                                      const Axis& axis, double preferred, double span,
                                      double window, const Tolerance& tol,
                                      SectorProblem* why = nullptr);

/// Cuts `solid` of `model` along the half-planes through `axis` at the wedge's two ends and
/// keeps what lies between them, closed by planar faces on the half-planes, as a solid the
/// validator finds clean (docs/sector.md). Each half-plane may cross only faces on
/// cuttable surfaces, and not through a vertex: clear_cut_start finds such angles. The
/// problem instead when a half-plane crosses another face, meets a pole or an apex, or the
/// topology it meets is one the cut does not handle (a solid with voids, a face it crosses
/// without meeting the face's boundary).
SectorResult cut_sector(const topology::Model& model, topology::SolidId solid, const Axis& axis,
                        const Wedge& wedge, const Tolerance& tol);

/// The sector of one instance of a full-circle pattern: pattern_wedge, its start moved by
/// clear_cut_start within the gap between the instance and the previous one (the whole step
/// when the instances overlap angularly), then cut_sector.
SectorResult pattern_sector(const topology::Model& model, topology::SolidId solid, const Axis& axis,
                            const Pattern& pattern, std::size_t instance, const Tolerance& tol);

/// Why turning the solid by 2π/order about the axis does not give it back (nullopt: it
/// does, so 2π/order of it stands for the whole): a face in no group that is not
/// axisymmetric (a keyway), a group that is not a full circle, or a full circle whose copies
/// are not a multiple of `order`. Group numbers are those of `symmetry`.
std::optional<std::string> repeat_breaker(const SolidSymmetry& symmetry, std::size_t order);

}  // namespace brepscope::analysis

namespace brepscope::analysis::sector {

inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Intervals an edge is sampled in to find where it crosses a half-plane. The edges that
// can cross one are coaxial circles and meridians (at most one crossing per half-plane);
// more samples only guard curves of other kinds.
inline constexpr int kCrossingSamples = 64;
inline constexpr int kBisections = 200;

inline double wrap(double a) {
    a = std::fmod(a, kTwoPi);
    return a < 0.0 ? a + kTwoPi : a;
}
inline double wrap_pm(double a) {
    a = wrap(a);
    return a > std::numbers::pi ? a - kTwoPi : a;
}

struct Refusal {
    SectorProblem problem;
};
[[noreturn]] inline void refuse(std::string reason, std::vector<topology::FaceId> faces = {}) {
    throw Refusal{{std::move(reason), std::move(faces)}};
}

// The half-plane through the axis at `angle`: er points into it, et is its plane's normal.
struct HalfPlane {
    double angle = 0.0;
    Point3 origin;
    Vector3 d, er, et;
    HalfPlane(const AxisFrame& f, double a)
        : angle(wrap(a)),
          origin(f.axis.origin),
          d(f.axis.direction),
          er(std::cos(a) * f.x + std::sin(a) * f.y),
          et(-std::sin(a) * f.x + std::cos(a) * f.y) {}
    double side(const Point3& p) const { return (p - origin).dot(et); }
    double reach(const Point3& p) const { return (p - origin).dot(er); }
};

// The cut curve of a cuttable surface in a half-plane, with its own parameter.
struct Meridian {
    Curve curve = Line(Point3::Zero(), Vector3::UnitX());
    bool periodic = false;
    std::optional<double> axis_lo, axis_hi;  ///< parameters where it meets the axis
    bool circular = false;
    bool profile = false;  ///< a surface of revolution's profile, turned into the half-plane
    Point3 origin;         ///< a line's origin or a circle's centre
    Vector3 x, y;          ///< a line's unit direction (x) or a circle's plane
    Tolerance tol;

    double parameter(const Point3& p) const {
        if (profile)
            return project(curve, p, tol).parameter;
        if (!circular)
            return (p - origin).dot(x);
        return std::atan2((p - origin).dot(y), (p - origin).dot(x));
    }
    Point3 at(double s) const { return point(curve, s); }
    Vector3 direction(double s) const { return derivatives(curve, s).d1; }
};

// The polar angle all the points share, those on the axis passed over (nullopt when they do
// not share one, or all are on the axis): the half-plane through the axis they lie in.
std::optional<double> common_angle(std::span<const Point3> points, const AxisFrame& frame,
                                   const Tolerance& tol);

// `hint`: a point of the face on the half-plane (it tells a cone's nappe). Refuses a surface
// with no closed-form meridian, a cone's apex and a spindle torus, naming `face`.
Meridian meridian_of(const Surface& s, const AxisFrame& frame, const HalfPlane& h,
                     const Point3& hint, const Tolerance& tol, const std::string& face);

// Where f changes sign in [lo, hi]: between consecutive ones of kCrossingSamples samples
// (a zero counts as positive, so a sample exactly on the root is not missed) that
// `accept(f0, f1)` lets pass, each bisected to the parametric tolerance.
template <class F, class Accept>
std::vector<double> sign_changes(const F& f, double lo, double hi, const Tolerance& tol,
                                 const Accept& accept) {
    std::vector<double> out;
    double t0 = lo, f0 = f(lo);
    for (int i = 1; i <= kCrossingSamples; ++i) {
        const double t1 = lo + (hi - lo) * i / kCrossingSamples;
        const double f1 = f(t1);
        if ((f0 < 0.0) != (f1 < 0.0) && accept(f0, f1)) {
            double a = t0, b = t1;
            const bool a_negative = f0 < 0.0;
            for (int k = 0; k < kBisections && !tol.same_parameter(a, b); ++k) {
                const double mid = 0.5 * (a + b);
                if (!(mid > a && mid < b))
                    break;
                ((f(mid) < 0.0) == a_negative ? a : b) = mid;
            }
            out.push_back(0.5 * (a + b));
        }
        t0 = t1;
        f0 = f1;
    }
    return out;
}

// Where an edge crosses a half-plane (curve parameters strictly inside its range); refuses a
// crossing at a vertex, naming `faces`.
std::vector<double> edge_crossings(const topology::Model& m, topology::EdgeId e, const HalfPlane& h,
                                   const Tolerance& tol,
                                   const std::vector<topology::FaceId>& faces);

}  // namespace brepscope::analysis::sector
