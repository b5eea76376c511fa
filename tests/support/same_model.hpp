#pragma once
// Bit-for-bit comparison of two models' arenas (removed entities included), read through
// the public accessors only: an independent check of what a file writer and reader keep.

#include <bit>
#include <cstdint>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "brepscope/kernel/topology/model.hpp"

namespace brepscope::test_support {

class ModelDifference {
  public:
    /// The first difference, or empty when the arenas are identical.
    std::string operator()(const topology::Model& a, const topology::Model& b) {
        using namespace topology;
        if (a.vertex_capacity() != b.vertex_capacity() || a.edge_capacity() != b.edge_capacity() ||
            a.half_edge_capacity() != b.half_edge_capacity() ||
            a.loop_capacity() != b.loop_capacity() || a.face_capacity() != b.face_capacity() ||
            a.shell_capacity() != b.shell_capacity() || a.solid_capacity() != b.solid_capacity() ||
            a.instance_capacity() != b.instance_capacity() || a.curve_count() != b.curve_count() ||
            a.surface_count() != b.surface_count() || a.pcurve_count() != b.pcurve_count()) {
            return "arena sizes differ";
        }
        for (std::size_t i = 0; i < a.vertex_capacity() && ok(); ++i) {
            const Vertex &x = a.vertex(VertexId::from_index(i)),
                         &y = b.vertex(VertexId::from_index(i));
            at("vertex", i);
            vec(x.point, y.point);
            real(x.tolerance, y.tolerance);
            same(x.first_edge == y.first_edge && x.alive == y.alive);
        }
        for (std::size_t i = 0; i < a.edge_capacity() && ok(); ++i) {
            const Edge &x = a.edge(EdgeId::from_index(i)), &y = b.edge(EdgeId::from_index(i));
            at("edge", i);
            real(x.range.lo, y.range.lo);
            real(x.range.hi, y.range.hi);
            same(x.start == y.start && x.end == y.end && x.curve == y.curve &&
                 x.first_half_edge == y.first_half_edge && x.next_at_start == y.next_at_start &&
                 x.next_at_end == y.next_at_end && x.same_sense == y.same_sense &&
                 x.degenerate == y.degenerate && x.alive == y.alive);
        }
        for (std::size_t i = 0; i < a.half_edge_capacity() && ok(); ++i) {
            const HalfEdge &x = a.half_edge(HalfEdgeId::from_index(i)),
                           &y = b.half_edge(HalfEdgeId::from_index(i));
            at("half-edge", i);
            same(x.edge == y.edge && x.loop == y.loop && x.next == y.next && x.prev == y.prev &&
                 x.radial_next == y.radial_next && x.pcurve == y.pcurve && x.forward == y.forward &&
                 x.alive == y.alive);
        }
        for (std::size_t i = 0; i < a.loop_capacity() && ok(); ++i) {
            const Loop &x = a.loop(LoopId::from_index(i)), &y = b.loop(LoopId::from_index(i));
            at("loop", i);
            same(x.face == y.face && x.first == y.first && x.vertex == y.vertex &&
                 x.prev == y.prev && x.next == y.next && x.outer == y.outer && x.alive == y.alive);
        }
        for (std::size_t i = 0; i < a.face_capacity() && ok(); ++i) {
            const Face &x = a.face(FaceId::from_index(i)), &y = b.face(FaceId::from_index(i));
            at("face", i);
            same(x.shell == y.shell && x.surface == y.surface && x.first_loop == y.first_loop &&
                 x.prev == y.prev && x.next == y.next && x.same_sense == y.same_sense &&
                 x.alive == y.alive);
        }
        for (std::size_t i = 0; i < a.shell_capacity() && ok(); ++i) {
            const Shell &x = a.shell(ShellId::from_index(i)), &y = b.shell(ShellId::from_index(i));
            at("shell", i);
            same(x.solid == y.solid && x.first_face == y.first_face && x.next == y.next &&
                 x.closed == y.closed && x.is_void == y.is_void && x.alive == y.alive);
        }
        for (std::size_t i = 0; i < a.solid_capacity() && ok(); ++i) {
            const Solid &x = a.solid(SolidId::from_index(i)), &y = b.solid(SolidId::from_index(i));
            at("solid", i);
            same(x.first_shell == y.first_shell && x.alive == y.alive);
        }
        for (std::size_t i = 0; i < a.instance_capacity() && ok(); ++i) {
            const Instance &x = a.instance(InstanceId::from_index(i)),
                           &y = b.instance(InstanceId::from_index(i));
            at("instance", i);
            for (int k = 0; k < 16; ++k) {
                real(x.placement.matrix().data()[k], y.placement.matrix().data()[k]);
            }
            same(x.solid == y.solid && x.name == y.name && x.alive == y.alive);
        }
        for (std::size_t i = 0; i < a.curve_count() && ok(); ++i) {
            at("curve", i);
            curve(a.curve(CurveId::from_index(i)), b.curve(CurveId::from_index(i)));
        }
        for (std::size_t i = 0; i < a.surface_count() && ok(); ++i) {
            at("surface", i);
            surface(a.surface(SurfaceId::from_index(i)), b.surface(SurfaceId::from_index(i)));
        }
        for (std::size_t i = 0; i < a.pcurve_count() && ok(); ++i) {
            at("p-curve", i);
            pcurve(a.pcurve(PCurveId::from_index(i)), b.pcurve(PCurveId::from_index(i)));
        }
        for (std::size_t k = 0; k < kEntityKindCount && ok(); ++k) {
            const auto kind = static_cast<EntityKind>(k);
            const std::size_t n = std::max(a.capacity(kind), b.capacity(kind));
            for (std::size_t i = 0; i < n && ok(); ++i) {
                at("#id of", i);
                const EntityRef r{kind, static_cast<std::uint32_t>(i)};
                same(a.source_id(r) == b.source_id(r));
            }
        }
        return difference_;
    }

  private:
    bool ok() const { return difference_.empty(); }
    void at(const char* what, std::size_t i) {
        where_ = std::string(what) + " " + std::to_string(i);
    }
    void same(bool equal) {
        if (!equal && ok()) {
            difference_ = where_ + " differs";
        }
    }
    // Bits, not values: -0.0 against 0.0 or two NaNs must be told apart.
    void real(double x, double y) {
        same(std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y));
    }
    template <class V>
    void vec(const V& x, const V& y) {
        for (int k = 0; k < x.size(); ++k) {
            real(x[k], y[k]);
        }
    }
    void reals(const std::vector<double>& x, const std::vector<double>& y) {
        same(x.size() == y.size());
        for (std::size_t k = 0; k < x.size() && k < y.size(); ++k) {
            real(x[k], y[k]);
        }
    }
    void points(const std::vector<Point3>& x, const std::vector<Point3>& y) {
        same(x.size() == y.size());
        for (std::size_t k = 0; k < x.size() && k < y.size(); ++k) {
            vec(x[k], y[k]);
        }
    }
    void frame(const Frame& x, const Frame& y) {
        vec(x.origin(), y.origin());
        vec(x.x(), y.x());
        vec(x.y(), y.y());
        vec(x.z(), y.z());
    }
    void bspline(const BSplineCurve& x, const BSplineCurve& y) {
        same(x.degree() == y.degree() && x.is_periodic() == y.is_periodic());
        reals(x.knots(), y.knots());
        points(x.poles(), y.poles());
        reals(x.weights(), y.weights());
        real(x.range().lo, y.range().lo);
        real(x.range().hi, y.range().hi);
    }
    // Same alternative, then `f(x, y)` on the two values of that alternative.
    template <class V, class F>
    void alternatives(const V& a, const V& b, F&& f) {
        same(a.index() == b.index());
        if (ok()) {
            std::visit([&](const auto& x) { f(x, std::get<std::decay_t<decltype(x)>>(b)); }, a);
        }
    }
    void curve(const Curve& a, const Curve& b) {
        alternatives(a, b, [&](const auto& x, const auto& y) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, Line>) {
                vec(x.origin(), y.origin());
                vec(x.direction(), y.direction());
            } else if constexpr (std::is_same_v<T, Circle>) {
                frame(x.frame(), y.frame());
                real(x.radius(), y.radius());
            } else if constexpr (std::is_same_v<T, Ellipse>) {
                frame(x.frame(), y.frame());
                real(x.semi_axis_1(), y.semi_axis_1());
                real(x.semi_axis_2(), y.semi_axis_2());
            } else if constexpr (std::is_same_v<T, Parabola>) {
                frame(x.frame(), y.frame());
                real(x.focal_distance(), y.focal_distance());
            } else if constexpr (std::is_same_v<T, Hyperbola>) {
                frame(x.frame(), y.frame());
                real(x.semi_axis(), y.semi_axis());
                real(x.semi_imag_axis(), y.semi_imag_axis());
            } else {
                bspline(x, y);
            }
        });
    }
    void surface(const Surface& a, const Surface& b) {
        alternatives(a, b, [&](const auto& x, const auto& y) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, Plane>) {
                frame(x.frame(), y.frame());
            } else if constexpr (std::is_same_v<T, CylindricalSurface> ||
                                 std::is_same_v<T, SphericalSurface>) {
                frame(x.frame(), y.frame());
                real(x.radius(), y.radius());
            } else if constexpr (std::is_same_v<T, ConicalSurface>) {
                frame(x.frame(), y.frame());
                real(x.radius(), y.radius());
                real(x.semi_angle(), y.semi_angle());
                real(x.apex_parameter(), y.apex_parameter());
            } else if constexpr (std::is_same_v<T, ToroidalSurface>) {
                frame(x.frame(), y.frame());
                real(x.major_radius(), y.major_radius());
                real(x.minor_radius(), y.minor_radius());
            } else if constexpr (std::is_same_v<T, BSplineSurface>) {
                same(x.u_degree() == y.u_degree() && x.v_degree() == y.v_degree() &&
                     x.u_count() == y.u_count() && x.v_count() == y.v_count() &&
                     x.is_u_periodic() == y.is_u_periodic() &&
                     x.is_v_periodic() == y.is_v_periodic());
                reals(x.u_knots(), y.u_knots());
                reals(x.v_knots(), y.v_knots());
                points(x.poles(), y.poles());
                reals(x.weights(), y.weights());
            } else if constexpr (std::is_same_v<T, SurfaceOfRevolution>) {
                curve(x.swept_curve(), y.swept_curve());
                vec(x.axis().origin, y.axis().origin);
                vec(x.axis().direction, y.axis().direction);
            } else if constexpr (std::is_same_v<T, SurfaceOfExtrusion>) {
                curve(x.swept_curve(), y.swept_curve());
                vec(x.direction(), y.direction());
            } else {
                real(x.distance(), y.distance());
                surface(basis(x), basis(y));
            }
        });
    }
    void pcurve(const topology::PCurve& a, const topology::PCurve& b) {
        using namespace topology;
        alternatives(a, b, [&](const auto& x, const auto& y) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, PLine>) {
                vec(x.origin, y.origin);
                vec(x.direction, y.direction);
            } else if constexpr (std::is_same_v<T, PConic>) {
                vec(x.center, y.center);
                vec(x.a, y.a);
                vec(x.b, y.b);
            } else {
                bspline(x.curve(), y.curve());
            }
        });
    }

    std::string where_, difference_;
};

/// The first difference between two models' arenas, or empty.
inline std::string model_difference(const topology::Model& a, const topology::Model& b) {
    return ModelDifference{}(a, b);
}

}  // namespace brepscope::test_support
