#include "geometry_records.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "brepscope/kernel/geometry_error.hpp"

namespace brepscope::native {

using topology::PBSpline;
using topology::PConic;
using topology::PCurve;
using topology::PLine;

// An offset surface of an offset surface ...: deeper than any CAD system writes.
constexpr int kMaxSurfaceNesting = 16;

namespace {

void finite_or_throw(double v, const char* what) {
    if (!std::isfinite(v)) {
        throw std::invalid_argument(std::string("a native file cannot hold the non-finite ") +
                                    what + " of this model");
    }
}

}  // namespace

void put_point(SectionWriter& w, const Eigen::Vector3d& p, const char* what) {
    for (int i = 0; i < 3; ++i) {
        finite_or_throw(p[i], what);
        w.f64(p[i]);
    }
}
void put_point(SectionWriter& w, const Eigen::Vector2d& p, const char* what) {
    for (int i = 0; i < 2; ++i) {
        finite_or_throw(p[i], what);
        w.f64(p[i]);
    }
}
void put_real(SectionWriter& w, double v, const char* what) {
    finite_or_throw(v, what);
    w.f64(v);
}
namespace {

void put_frame(SectionWriter& w, const Frame& f) {
    put_point(w, f.origin(), "frame");
    put_point(w, f.x(), "frame");
    put_point(w, f.y(), "frame");
    put_point(w, f.z(), "frame");
}
void put_reals(SectionWriter& w, const std::vector<double>& v, const char* what) {
    for (const double x : v) {
        finite_or_throw(x, what);
    }
    w.f64s(v.data(), v.size());
}

void put_bspline(SectionWriter& w, const BSplineCurve& c) {
    w.u32(static_cast<std::uint32_t>(c.degree()));
    w.boolean(c.is_periodic());
    w.u64(c.knots().size());
    w.u64(c.poles().size());
    w.u64(c.weights().size());
    put_reals(w, c.knots(), "knot");
    for (const Point3& p : c.poles()) {
        put_point(w, p, "pole");
    }
    put_reals(w, c.weights(), "weight");
}

}  // namespace

void put_curve(SectionWriter& w, const Curve& curve) {
    w.u8(static_cast<std::uint8_t>(curve.index()));
    std::visit(
        [&](const auto& c) {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, Line>) {
                put_point(w, c.origin(), "line");
                put_point(w, c.direction(), "line");
            } else if constexpr (std::is_same_v<T, Circle>) {
                put_frame(w, c.frame());
                put_real(w, c.radius(), "radius");
            } else if constexpr (std::is_same_v<T, Ellipse>) {
                put_frame(w, c.frame());
                put_real(w, c.semi_axis_1(), "semi-axis");
                put_real(w, c.semi_axis_2(), "semi-axis");
            } else if constexpr (std::is_same_v<T, Parabola>) {
                put_frame(w, c.frame());
                put_real(w, c.focal_distance(), "focal distance");
            } else if constexpr (std::is_same_v<T, Hyperbola>) {
                put_frame(w, c.frame());
                put_real(w, c.semi_axis(), "semi-axis");
                put_real(w, c.semi_imag_axis(), "semi-axis");
            } else {
                put_bspline(w, c);
            }
        },
        curve);
}

void put_surface(SectionWriter& w, const Surface& surface) {
    w.u8(static_cast<std::uint8_t>(surface.index()));
    std::visit(
        [&](const auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, Plane>) {
                put_frame(w, s.frame());
            } else if constexpr (std::is_same_v<T, CylindricalSurface> ||
                                 std::is_same_v<T, SphericalSurface>) {
                put_frame(w, s.frame());
                put_real(w, s.radius(), "radius");
            } else if constexpr (std::is_same_v<T, ConicalSurface>) {
                put_frame(w, s.frame());
                put_real(w, s.radius(), "radius");
                put_real(w, s.semi_angle(), "semi-angle");
            } else if constexpr (std::is_same_v<T, ToroidalSurface>) {
                put_frame(w, s.frame());
                put_real(w, s.major_radius(), "radius");
                put_real(w, s.minor_radius(), "radius");
            } else if constexpr (std::is_same_v<T, BSplineSurface>) {
                w.u32(static_cast<std::uint32_t>(s.u_degree()));
                w.u32(static_cast<std::uint32_t>(s.v_degree()));
                w.boolean(s.is_u_periodic());
                w.boolean(s.is_v_periodic());
                w.u32(static_cast<std::uint32_t>(s.u_count()));
                w.u32(static_cast<std::uint32_t>(s.v_count()));
                w.u64(s.u_knots().size());
                w.u64(s.v_knots().size());
                w.u64(s.weights().size());
                put_reals(w, s.u_knots(), "knot");
                put_reals(w, s.v_knots(), "knot");
                for (const Point3& p : s.poles()) {
                    put_point(w, p, "pole");
                }
                put_reals(w, s.weights(), "weight");
            } else if constexpr (std::is_same_v<T, SurfaceOfRevolution>) {
                put_curve(w, s.swept_curve());
                put_point(w, s.axis().origin, "axis");
                put_point(w, s.axis().direction, "axis");
            } else if constexpr (std::is_same_v<T, SurfaceOfExtrusion>) {
                put_curve(w, s.swept_curve());
                put_point(w, s.direction(), "direction");
            } else {
                put_real(w, s.distance(), "offset distance");
                put_surface(w, basis(s));
            }
        },
        surface);
}

void put_pcurve(SectionWriter& w, const PCurve& pcurve) {
    w.u8(static_cast<std::uint8_t>(pcurve.index()));
    std::visit(
        [&](const auto& c) {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, PLine>) {
                put_point(w, c.origin, "p-curve");
                put_point(w, c.direction, "p-curve");
            } else if constexpr (std::is_same_v<T, PConic>) {
                put_point(w, c.center, "p-curve");
                put_point(w, c.a, "p-curve");
                put_point(w, c.b, "p-curve");
            } else {
                put_bspline(w, c.curve());
            }
        },
        pcurve);
}

Eigen::Vector3d get_point(SectionReader& r) {
    const std::uint64_t at = r.offset();
    Eigen::Vector3d p;
    r.f64s(p.data(), 3);  // one bounds check for the three
    if (!p.allFinite()) [[unlikely]] {
        r.fail_at(at, "a non-finite real");
    }
    return p;
}
namespace {

Eigen::Vector2d get2(SectionReader& r) {
    Eigen::Vector2d p;
    p.x() = r.finite();
    p.y() = r.finite();
    return p;
}

// Runs a constructor; its GeometryError becomes the file's error at the record's offset.
template <class F>
auto checked(SectionReader& r, std::uint64_t at, F&& make) {
    try {
        return make();
    } catch (const GeometryError& e) {
        r.fail_at(at, e.what());
    }
}

Frame get_frame(SectionReader& r) {
    const std::uint64_t at = r.offset();
    const Point3 o = get_point(r);
    const Vector3 x = get_point(r), y = get_point(r), z = get_point(r);
    return checked(r, at, [&] { return Frame::from_axes(o, x, y, z, Tolerance{}); });
}

std::vector<double> get_reals(SectionReader& r, std::size_t n) {
    std::vector<double> v(n);
    r.f64s(v.data(), n);
    for (const double x : v) {
        if (!std::isfinite(x)) {
            r.fail("a non-finite knot or weight");
        }
    }
    return v;
}

BSplineCurve get_bspline(SectionReader& r) {
    const std::uint64_t at = r.offset();
    const std::uint32_t degree = r.u32();
    const bool periodic = r.boolean();
    const std::size_t nk = r.count(8, "knots");
    const std::size_t np = r.count(24, "poles");
    const std::size_t nw = r.count(8, "weights");
    std::vector<double> knots = get_reals(r, nk);
    std::vector<Point3> poles(np);
    for (Point3& p : poles) {
        p = get_point(r);
    }
    std::vector<double> weights = get_reals(r, nw);
    if (degree > static_cast<std::uint32_t>(std::numeric_limits<int>::max())) {
        r.fail_at(at, "B-spline degree " + std::to_string(degree) + " out of range");
    }
    return checked(r, at, [&] {
        return BSplineCurve(static_cast<int>(degree), std::move(knots), std::move(poles),
                            std::move(weights), periodic);
    });
}

}  // namespace

Curve get_curve(SectionReader& r) {
    const std::uint64_t at = r.offset();
    const std::uint8_t kind = r.u8();
    switch (kind) {
        case 0: {
            const Point3 o = get_point(r);
            const Vector3 d = get_point(r);
            return checked(r, at, [&] { return Curve(Line(o, d)); });
        }
        case 1: {
            const Frame f = get_frame(r);
            const double radius = r.finite();
            return checked(r, at, [&] { return Curve(Circle(f, radius)); });
        }
        case 2: {
            const Frame f = get_frame(r);
            const double a = r.finite(), b = r.finite();
            return checked(r, at, [&] { return Curve(Ellipse(f, a, b)); });
        }
        case 3: {
            const Frame f = get_frame(r);
            const double focal = r.finite();
            return checked(r, at, [&] { return Curve(Parabola(f, focal)); });
        }
        case 4: {
            const Frame f = get_frame(r);
            const double a = r.finite(), b = r.finite();
            return checked(r, at, [&] { return Curve(Hyperbola(f, a, b)); });
        }
        case 5:
            return get_bspline(r);
        default:
            r.fail_at(at, "unknown curve kind " + std::to_string(kind));
    }
}

namespace {

Surface get_surface_nested(SectionReader& r, int depth) {
    const std::uint64_t at = r.offset();
    const std::uint8_t kind = r.u8();
    switch (kind) {
        case 0:
            return Plane(get_frame(r));
        case 1: {
            const Frame f = get_frame(r);
            const double radius = r.finite();
            return checked(r, at, [&] { return Surface(CylindricalSurface(f, radius)); });
        }
        case 2: {
            const Frame f = get_frame(r);
            const double radius = r.finite(), angle = r.finite();
            return checked(r, at, [&] { return Surface(ConicalSurface(f, radius, angle)); });
        }
        case 3: {
            const Frame f = get_frame(r);
            const double radius = r.finite();
            return checked(r, at, [&] { return Surface(SphericalSurface(f, radius)); });
        }
        case 4: {
            const Frame f = get_frame(r);
            const double major = r.finite(), minor = r.finite();
            return checked(r, at, [&] { return Surface(ToroidalSurface(f, major, minor)); });
        }
        case 5: {
            const std::uint32_t p = r.u32(), q = r.u32();
            const bool up = r.boolean(), vp = r.boolean();
            const std::uint32_t nu = r.u32(), nv = r.u32();
            const std::size_t nuk = r.count(8, "knots");
            const std::size_t nvk = r.count(8, "knots");
            const std::size_t nw = r.count(8, "weights");
            const std::uint64_t poles = static_cast<std::uint64_t>(nu) * nv;
            std::vector<double> uk = get_reals(r, nuk);
            std::vector<double> vk = get_reals(r, nvk);
            // The grid's size is a product of two fields: check it against the bytes left
            // before allocating.
            if (poles > r.remaining() / 24) {
                r.fail_at(at, "a grid of " + std::to_string(nu) + " x " + std::to_string(nv) +
                                  " poles does not fit in the section");
            }
            std::vector<Point3> grid(static_cast<std::size_t>(poles));
            for (Point3& g : grid) {
                g = get_point(r);
            }
            std::vector<double> weights = get_reals(r, nw);
            const int max_int = std::numeric_limits<int>::max();
            if (p > static_cast<std::uint32_t>(max_int) ||
                q > static_cast<std::uint32_t>(max_int) ||
                nu > static_cast<std::uint32_t>(max_int) ||
                nv > static_cast<std::uint32_t>(max_int)) {
                r.fail_at(at, "B-spline degree or pole count out of range");
            }
            return checked(r, at, [&] {
                return Surface(BSplineSurface(static_cast<int>(p), static_cast<int>(q),
                                              std::move(uk), std::move(vk), static_cast<int>(nu),
                                              static_cast<int>(nv), std::move(grid),
                                              std::move(weights), up, vp));
            });
        }
        case 6: {
            Curve c = get_curve(r);
            Axis axis;
            axis.origin = get_point(r);
            axis.direction = get_point(r);
            return checked(r, at, [&] {
                return Surface(
                    SurfaceOfRevolution::with_unit_axis(std::move(c), axis, Tolerance{}));
            });
        }
        case 7: {
            Curve c = get_curve(r);
            const Vector3 d = get_point(r);
            return checked(r, at, [&] { return Surface(SurfaceOfExtrusion(std::move(c), d)); });
        }
        case 8: {
            const double distance = r.finite();
            if (depth >= kMaxSurfaceNesting) {
                r.fail_at(
                    at, "offset surfaces nested deeper than " + std::to_string(kMaxSurfaceNesting));
            }
            Surface b = get_surface_nested(r, depth + 1);
            return checked(r, at, [&] { return Surface(offset(std::move(b), distance)); });
        }
        default:
            r.fail_at(at, "unknown surface kind " + std::to_string(kind));
    }
}

}  // namespace

PCurve get_pcurve(SectionReader& r) {
    const std::uint64_t at = r.offset();
    const std::uint8_t kind = r.u8();
    switch (kind) {
        case 0: {
            PLine l;
            l.origin = get2(r);
            l.direction = get2(r);
            return l;
        }
        case 1: {
            PConic c;
            c.center = get2(r);
            c.a = get2(r);
            c.b = get2(r);
            return c;
        }
        case 2:
            return PBSpline{std::make_shared<const BSplineCurve>(get_bspline(r))};
        default:
            r.fail_at(at, "unknown p-curve kind " + std::to_string(kind));
    }
}

Surface get_surface(SectionReader& r) {
    return get_surface_nested(r, 0);
}

}  // namespace brepscope::native
