#pragma once

// Internal to the builders: assembles one closed shell from vertices at points, edges
// between vertex pairs and faces given as vertex cycles, so a builder states its part's
// geometry and lets the assembler share vertices and edges and orient loops.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "brepscope/kernel/topology/builders.hpp"

namespace brepscope::topology::detail {

/// The angle of p about frame.z from frame.x, in [0, 2π).
inline double azimuth(const Frame& f, const Point3& p) {
    const Vector3 l = f.to_local(p);
    double a = std::atan2(l.y(), l.x());
    if (a < 0.0) {
        a += 2.0 * std::numbers::pi;
    }
    return a;
}

/// How a face is bounded beyond its outer cycle.
struct FaceSpec {
    /// A sphere's pole vertex of the outer cycle, where a degenerate edge closes the loop
    /// in (u, v) (when BuildOptions::degenerate_pole_edges).
    std::optional<VertexId> pole;
    /// P-curves given by edge (same-parameter with the edge's curve); others computed.
    std::map<EdgeId, PCurve> pcurves;
    /// Inner cycles (holes), turned clockwise about the outward direction.
    std::vector<std::vector<VertexId>> inner;
    /// Whether the face normal is the surface normal.
    bool same_sense = true;
};

class ShellAssembler {
  public:
    /// Points and directions are given in `frame`'s coordinates.
    ShellAssembler(Model& m, const Frame& frame, const BuildOptions& options)
        : m_(m), frame_(frame), options_(options) {
        solid_ = m_.add_solid();
        shell_ = m_.add_shell(solid_, true);
    }
    SolidId solid() const { return solid_; }
    Model& model() { return m_; }
    const Frame& frame() const { return frame_; }
    Point3 world(const Vector3& local) const { return frame_.to_world(local); }
    Vector3 world_dir(const Vector3& local) const {
        return local.x() * frame_.x() + local.y() * frame_.y() + local.z() * frame_.z();
    }

    /// The vertex at a local point, shared with an earlier vertex there (within the linear
    /// tolerance).
    VertexId vertex(const Vector3& local) {
        const Point3 p = world(local);
        for (const VertexId v : vertices_) {
            if (options_.tolerance.same_point(m_.vertex(v).point, p)) {
                return v;
            }
        }
        vertices_.push_back(m_.add_vertex(p));
        return vertices_.back();
    }
    /// A new vertex, not shared (for builders that know their vertices are distinct).
    VertexId new_vertex(const Vector3& local) {
        vertices_.push_back(m_.add_vertex(world(local)));
        return vertices_.back();
    }
    /// A straight edge a → b (an existing edge between them is returned instead).
    EdgeId line(VertexId a, VertexId b) {
        if (const auto e = find(a, b)) {
            return *e;
        }
        return remember(a, b, add_line_edge(m_, a, b));
    }
    /// An arc from a to b about `center` (local), turning the short way (< π).
    EdgeId arc(VertexId a, VertexId b, const Vector3& center) {
        if (const auto e = find(a, b)) {
            return *e;
        }
        const Point3 c = world(center);
        const Vector3 da = m_.vertex(a).point - c, db = m_.vertex(b).point - c;
        const Circle circle(Frame(c, da.cross(db), da), da.norm());
        return remember(a, b, add_arc_edge(m_, a, b, circle, 0.0, angle_between(da, db)));
    }
    /// An edge a → b on a world curve over `range`, running with it.
    EdgeId curve_edge(VertexId a, VertexId b, Curve curve, const Interval& range) {
        if (const auto e = find(a, b)) {
            return *e;
        }
        const CurveId c = m_.add_curve(std::move(curve));
        return remember(a, b, m_.add_edge(a, b, c, range, true));
    }

    /// A face on `surface` bounded by `cycle` (the edges between consecutive vertices must
    /// exist), turned counter-clockwise about `outward` (local; the face normal's side).
    FaceId face(const Surface& surface, std::vector<VertexId> cycle, const Vector3& outward,
                const FaceSpec& spec = {}) {
        const Vector3 out = world_dir(outward);
        std::vector<LoopSpec> loops;
        loops.push_back(loop(surface, std::move(cycle), out, true, spec.pole, spec.pcurves));
        for (const std::vector<VertexId>& c : spec.inner) {
            loops.push_back(loop(surface, c, out, false, std::nullopt, spec.pcurves));
        }
        return face_from_loops(surface, spec.same_sense, loops);
    }
    /// The loop of a cycle on `surface`, turned counter-clockwise about `outward` (local)
    /// when outer, clockwise otherwise; p-curves computed.
    LoopSpec cycle_loop(const Surface& surface, std::vector<VertexId> cycle, const Vector3& outward,
                        bool outer) {
        return loop(surface, std::move(cycle), world_dir(outward), outer, std::nullopt, {});
    }
    /// A face from loops stated in full.
    FaceId face_from_loops(const Surface& surface, bool same_sense,
                           std::span<const LoopSpec> loops) {
        const SurfaceId sid = m_.add_surface(surface);
        return add_face_from_loops(m_, shell_, sid, same_sense, loops, options_.tolerance);
    }
    /// Finds the edge between two vertices (either order).
    std::optional<EdgeId> edge_between(VertexId a, VertexId b) const { return find(a, b); }

  private:
    LoopSpec loop(const Surface& surface, std::vector<VertexId> cycle, const Vector3& out,
                  bool outer, std::optional<VertexId> pole,
                  const std::map<EdgeId, PCurve>& pcurves) {
        // Newell's normal of the vertex polygon decides the turning sense.
        Vector3 n = Vector3::Zero();
        for (std::size_t i = 0; i < cycle.size(); ++i) {
            n += m_.vertex(cycle[i]).point.cross(m_.vertex(cycle[(i + 1) % cycle.size()]).point);
        }
        if ((n.dot(out) > 0.0) != outer) {
            std::reverse(cycle.begin(), cycle.end());
        }
        LoopSpec spec;
        spec.outer = outer;
        const std::size_t k = cycle.size();
        for (std::size_t i = 0; i < k; ++i) {
            const VertexId a = cycle[i], b = cycle[(i + 1) % k];
            const auto e = find(a, b);
            if (!e) {
                throw std::logic_error("shell assembler: a face side without an edge");
            }
            std::optional<PCurve> pc;
            if (const auto it = pcurves.find(*e); it != pcurves.end()) {
                pc = it->second;
            }
            spec.coedges.push_back({*e, m_.edge(*e).start == a, pc});
            if (pole && b == *pole && options_.degenerate_pole_edges) {
                const auto& sphere = std::get<SphericalSurface>(surface);
                const double u_in = azimuth(sphere.frame(), m_.vertex(a).point);
                const double u_out = azimuth(sphere.frame(), m_.vertex(cycle[(i + 2) % k]).point);
                const double v_pole = std::numbers::pi / 2;
                const EdgeId d = m_.add_degenerate_edge(b, {0.0, 1.0});
                spec.coedges.push_back(
                    {d, true, PLine{Point2(u_in, v_pole), Vector2(u_out - u_in, 0.0)}});
            }
        }
        return spec;
    }
    static std::pair<std::uint32_t, std::uint32_t> key(VertexId a, VertexId b) {
        return std::minmax(static_cast<std::uint32_t>(a.index()),
                           static_cast<std::uint32_t>(b.index()));
    }
    std::optional<EdgeId> find(VertexId a, VertexId b) const {
        const auto it = edges_.find(key(a, b));
        return it == edges_.end() ? std::nullopt : std::optional<EdgeId>(it->second);
    }
    EdgeId remember(VertexId a, VertexId b, EdgeId e) {
        edges_.emplace(key(a, b), e);
        return e;
    }

    Model& m_;
    Frame frame_;
    BuildOptions options_;
    SolidId solid_;
    ShellId shell_;
    std::vector<VertexId> vertices_;
    std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeId> edges_;
};

}  // namespace brepscope::topology::detail
