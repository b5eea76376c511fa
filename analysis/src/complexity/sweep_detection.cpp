// Sweep detection (complexity paper Section 3.1.2): procedures 3 and 4 of auto sweep
// detection, primitives (Algorithm 1) and the partial sweep ζ(V) (Algorithm 2, Eq. 5).

#include "sweep_detection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>

#include "brepscope/analysis/measures/angles.hpp"
#include "brepscope/analysis/measures/bounding_box.hpp"
#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/surface_projection.hpp"
#include "brepscope/kernel/topology/geometry_match.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "session/solid_faces.hpp"
#include "sweep_internal.hpp"

namespace brepscope::analysis {

using namespace topology;
using namespace sweep;

std::string_view to_string(Primitive p) {
    switch (p) {
        case Primitive::none:
            return "none";
        case Primitive::sphere:
            return "sphere";
        case Primitive::half_sphere:
            return "half_sphere";
        case Primitive::torus:
            return "torus";
        case Primitive::tetrahedron:
            return "tetrahedron";
        case Primitive::cone:
            return "cone";
    }
    return "none";
}

std::string_view to_string(FaceScheme s) {
    switch (s) {
        case FaceScheme::submappable:
            return "submappable";
        case FaceScheme::band:
            return "band";
        case FaceScheme::rectangle:
            return "rectangle";
        case FaceScheme::unstructured:
            return "unstructured";
    }
    return "unstructured";
}

namespace {

// Mb by the number of axes on which the chains' box equals the volume's (Section 3.1.2).
constexpr std::array<double, 4> kBoxModifier = {0.9, 1.4, 2.0, 4.0};

// Eq. (5) needs area ratios to a few digits: 4 Gauss points per direction agree with the
// default 8 to 1e-7 relative on the corpus's largest part, at a quarter of the cost.
constexpr int kAreaGaussPoints = 4;

// Procedure 3, cached per edge: the dihedral angle's Cartesian type, or kUnmeasured.
constexpr std::int8_t kUnknown = 99, kUnmeasured = 100;

// An edge's type, and a second type it may equally have. A dihedral angle within the
// angular tolerance of a midpoint between two Cartesian angles (135, 225, 315 degrees:
// a 45-degree countersink's two edges) cannot be rounded by the geometry: round-off in
// the exporter's surfaces decides it, and two exports of one part read it differently.
// Such an edge takes either type, whichever the roles around it need (see `traverse`).
struct EdgeReading {
    std::int8_t type = kUnknown;
    std::int8_t alternative = kUnknown;  ///< kUnknown: the type is the only reading
    bool ambiguous() const { return alternative != kUnknown; }
};

class EdgeTypes {
  public:
    EdgeTypes(const Model& m, const Tolerance& tol, const measures::FaceSides& outward)
        : m_(m), tol_(tol), outward_(outward), readings_(m.edge_capacity()) {}
    EdgeReading operator()(EdgeId e) {
        EdgeReading& r = readings_[e.index()];
        if (r.type == kUnknown) {
            const auto a = measures::dihedral_angle(m_, e, tol_, outward_);
            r.type = a ? static_cast<std::int8_t>(cartesian_type(*a)) : kUnmeasured;
            if (a) {
                const double slack = measures::angle_resolution_degrees(tol_);
                const int below = cartesian_type(*a - slack), above = cartesian_type(*a + slack);
                if (below != above) {
                    r.alternative = static_cast<std::int8_t>(below == r.type ? above : below);
                }
            }
        }
        return r;
    }

  private:
    const Model& m_;
    const Tolerance& tol_;
    const measures::FaceSides& outward_;
    std::vector<EdgeReading> readings_;
};

enum class RoleKind : std::uint8_t { unset, source, target, linking };
struct Role {
    RoleKind kind = RoleKind::unset;
    int axis = 0;  ///< linking: the axis along which its chain crosses it
    int up = 0;    ///< linking: the side label facing the sources
    bool operator==(const Role& o) const {
        return kind == o.kind && (kind != RoleKind::linking || (axis == o.axis && up == o.up));
    }
};

struct SweepContext {
    const Model& m;
    const Tolerance& tol;
    const std::vector<FaceId>& faces;
    const std::vector<FaceSides>& sides;
    const Chains& chains;
    EdgeTypes& types;
    const measures::FaceSides& outward;

    std::optional<std::size_t> index_of(FaceId g) const {
        const auto it = std::lower_bound(faces.begin(), faces.end(), g);
        if (it == faces.end() || *it != g) {
            return std::nullopt;
        }
        return static_cast<std::size_t>(it - faces.begin());
    }
    bool good_chain(std::size_t k, int axis) const {
        const int c = chains.chain_of[k][static_cast<std::size_t>(axis)];
        if (c < 0) {
            return false;
        }
        const SweepChain& ch = chains.chains[static_cast<std::size_t>(c)];
        return ch.complete && !ch.self_intersecting;
    }
};

struct Attempt {
    bool ok = false;
    std::vector<Role> roles;
    std::string why;
};

int side_of(int label) {
    return ((label % 4) + 4) % 4;
}

// Procedure 4: depth-first traversal from `start` (a source) assigning source, target and
// linking faces; fails on the first contradiction. An edge with two readings (EdgeReading)
// takes the one the roles on both sides agree with. Entering an unassigned face across such
// an edge is put off until nothing else is left to follow, so that the face is usually
// reached first through edges that decide; if it is not, the reading that makes it a
// linking face is taken (else the nearer one). Either way the edge keeps the reading it
// was given from then on.
Attempt traverse(const SweepContext& cx, std::size_t start) {
    Attempt at;
    at.roles.assign(cx.faces.size(), Role{});
    std::vector<std::size_t> stack;
    struct Crossing {
        std::size_t face;
        HalfEdgeId half_edge;
    };
    std::deque<Crossing> deferred;
    std::map<std::uint32_t, std::int8_t> chosen;  // readings fixed on ambiguous edges
    at.roles[start] = {RoleKind::source, 0, 0};
    stack.push_back(start);
    const auto fail = [&](std::string why) {
        at.ok = false;
        at.why = std::move(why);
        return false;
    };
    const auto face_name = [&](std::size_t k) {
        return "face " + std::to_string(cx.faces[k].value());
    };
    // The role face k's role asks of the face across h for an edge of type t.
    const auto wanted = [&](std::size_t k, HalfEdgeId h, std::size_t kg, HalfEdgeId p,
                            std::int8_t t) -> std::optional<Role> {
        const Role r = at.roles[k];
        const FaceSides& gs = cx.sides[kg];
        const int lg = gs.scheme == FaceScheme::submappable || gs.scheme == FaceScheme::band
                           ? gs.label(p)
                           : kNoSide;
        // A linking face entered through its side lg, that side facing the sources
        // (up) or the targets.
        const auto linking = [&](bool lg_is_up) -> std::optional<Role> {
            if (lg == kNoSide) {
                return std::nullopt;
            }
            const int axis = 1 - axis_entered_by(lg);
            if (!cx.good_chain(kg, axis)) {
                return std::nullopt;
            }
            return Role{RoleKind::linking, axis, lg_is_up ? lg : side_of(lg + 2)};
        };
        if (r.kind != RoleKind::linking) {
            const bool src = r.kind == RoleKind::source;
            if (t == 0) {
                return r;
            }
            if (t == 1 || t == -1) {
                return linking(src == (t == 1));
            }
            return std::nullopt;
        }
        const int lf = cx.sides[k].label(h);
        if (chain_label(lf, r.axis)) {
            // Along the chain: the neighbour's up side is at the same end of the shared
            // edge (the two half-edges run opposite ways).
            if (lg == kNoSide) {
                return std::nullopt;
            }
            const int up = r.up == side_of(lf + 1) ? side_of(lg - 1) : side_of(lg + 1);
            return Role{RoleKind::linking, axis_entered_by(lg), up};
        }
        if (lf == r.up || lf == side_of(r.up + 2)) {
            const bool up_side = lf == r.up;
            if (t == 0) {
                return linking(!up_side);
            }
            if (t == 1) {
                return Role{up_side ? RoleKind::source : RoleKind::target, 0, 0};
            }
            if (t == -1) {
                return Role{up_side ? RoleKind::target : RoleKind::source, 0, 0};
            }
        }
        return std::nullopt;
    };
    // Follows face k across h; `may_defer`: an unassigned face across an ambiguous edge is
    // queued instead of decided.
    const auto cross = [&](std::size_t k, HalfEdgeId h, bool may_defer) -> bool {
        const EdgeId e = cx.m.half_edge(h).edge;
        const auto p = partner(cx.m, h);
        const auto kg = p ? cx.index_of(face_of(cx.m, *p)) : std::nullopt;
        if (!kg) {
            return fail("edge " + std::to_string(e.value()) + " is not manifold");
        }
        const EdgeReading reading = cx.types(e);
        if (reading.type == kUnmeasured) {
            return fail("no dihedral angle at edge " + std::to_string(e.value()));
        }
        std::array<std::int8_t, 2> readings = {reading.type, reading.alternative};
        std::size_t n = reading.ambiguous() ? 2 : 1;
        if (const auto it = chosen.find(e.value()); it != chosen.end()) {
            readings[0] = it->second;
            n = 1;
        }
        std::array<std::optional<Role>, 2> want;
        for (std::size_t i = 0; i < n; ++i) {
            want[i] = wanted(k, h, *kg, *p, readings[i]);
        }
        const auto fix = [&](std::size_t i) {
            if (n > 1) {
                chosen.emplace(e.value(), readings[i]);
            }
        };
        Role& have = at.roles[*kg];
        if (have.kind != RoleKind::unset) {
            for (std::size_t i = 0; i < n; ++i) {
                if (want[i] && *want[i] == have) {
                    if (n > 1 && !(want[1 - i] && *want[1 - i] == have)) {
                        fix(i);
                    }
                    return true;
                }
            }
            if (!want[0]) {
                return fail(face_name(*kg) + " cannot follow " + face_name(k) + " across edge " +
                            std::to_string(e.value()) + " (edge type " +
                            std::to_string(readings[0]) + ")");
            }
            return fail(face_name(*kg) + " would be both a " +
                        (have.kind == RoleKind::linking ? "linking" : "cap") + " and a " +
                        (want[0]->kind == RoleKind::linking ? "linking" : "cap") + " face (from " +
                        face_name(k) + ")");
        }
        const std::size_t viable = (want[0] ? 1 : 0) + (n > 1 && want[1] ? 1 : 0);
        if (viable == 0) {
            return fail(face_name(*kg) + " cannot follow " + face_name(k) + " across edge " +
                        std::to_string(e.value()) + " (edge type " + std::to_string(readings[0]) +
                        ")");
        }
        if (viable == 2 && may_defer) {
            deferred.push_back({k, h});
            return true;
        }
        // Of two readings the one that makes the face a linking face: a sweep wants as few
        // caps as it can have, and a chamfer between a cap and a wall links them.
        std::size_t i = want[0] ? 0 : 1;
        if (viable == 2 && want[1]->kind == RoleKind::linking &&
            want[0]->kind != RoleKind::linking) {
            i = 1;
        }
        fix(i);
        have = *want[i];
        stack.push_back(*kg);
        return true;
    };
    while (!stack.empty() || !deferred.empty()) {
        if (stack.empty()) {
            const Crossing c = deferred.front();
            deferred.pop_front();
            if (!cross(c.face, c.half_edge, false)) {
                return at;
            }
            continue;
        }
        const std::size_t k = stack.back();
        stack.pop_back();
        for (const LogicalLoop& l : cx.sides[k].loops) {
            for (const HalfEdgeId h : l.half_edges) {
                if (!cross(k, h, true)) {
                    return at;
                }
            }
        }
    }
    for (std::size_t k = 0; k < at.roles.size(); ++k) {
        if (at.roles[k].kind == RoleKind::unset) {
            fail(face_name(k) + " is not reached from the sources");
            return at;
        }
    }
    at.ok = true;
    return at;
}

// A unit outward normal of a face, at the middle of its first boundary edge.
std::optional<Vector3> face_normal(const Model& m, FaceId f, const FaceSides& fs,
                                   const measures::FaceSides& outward, const Tolerance& tol) {
    if (fs.loops.empty() || fs.loops[0].half_edges.empty()) {
        return std::nullopt;
    }
    const HalfEdgeId h = fs.loops[0].half_edges[0];
    const Edge& e = m.edge(m.half_edge(h).edge);
    const Point3 p = point(m.curve(e.curve), 0.5 * (e.range.lo + e.range.hi));
    const Surface& s = m.face_surface(f);
    const SurfaceProjection pr = project(s, p, tol);
    auto n = unit_normal(s, pr.u, pr.v, tol);
    if (n && !outward.along_surface_normal(m, f)) {
        *n = -*n;
    }
    return n;
}

std::optional<Vector3> sweep_direction(const SweepContext& cx, const SweepResult& r) {
    Vector3 d = Vector3::Zero();
    const auto add = [&](const std::vector<FaceId>& fs, double sign) {
        Vector3 sum = Vector3::Zero();
        for (const FaceId f : fs) {
            if (const auto n =
                    face_normal(cx.m, f, cx.sides[*cx.index_of(f)], cx.outward, cx.tol)) {
                sum += *n;
            }
        }
        d += sign * sum / static_cast<double>(fs.size());
    };
    add(r.target_faces, 1.0);
    add(r.source_faces, -1.0);
    if (cx.tol.is_zero_vector(d)) {
        return std::nullopt;
    }
    return Vector3(d.normalized());
}

// Runs procedure 4 from the paper's start faces; fills the sweepable part of `r`.
bool auto_sweep(const SweepContext& cx, SweepResult& r) {
    std::vector<std::size_t> starts;
    for (std::size_t k = 0; k < cx.faces.size(); ++k) {
        if (cx.sides[k].scheme == FaceScheme::unstructured) {
            starts.push_back(k);  // it must be a source or target: one start decides
            break;
        }
    }
    if (starts.empty()) {
        // Every face is structured: any face may start; try each, keep a one-to-one sweep
        // if there is one, else the first many-to-one.
        for (std::size_t k = 0; k < cx.faces.size(); ++k) {
            starts.push_back(k);
        }
    }
    std::optional<Attempt> best;
    std::size_t best_caps = 0;
    std::string first_why;
    for (const std::size_t s : starts) {
        Attempt at = traverse(cx, s);
        if (at.ok) {
            std::size_t ns = 0, nt = 0;
            for (const Role& ro : at.roles) {
                ns += ro.kind == RoleKind::source;
                nt += ro.kind == RoleKind::target;
            }
            if (ns == 0 || nt == 0) {
                at.ok = false;
                at.why = "no target faces";
            } else if (ns > 1 && nt > 1) {
                at.ok = false;
                at.why = "several sources and several targets";
            } else if (!best || ns + nt < best_caps) {
                best = std::move(at);
                best_caps = ns + nt;
                if (best_caps == 2) {
                    break;
                }
                continue;
            }
        }
        if (first_why.empty()) {
            first_why = at.why;
        }
    }
    if (!best) {
        r.reason = "not sweepable: " + first_why;
        return false;
    }
    std::size_t ns = 0, nt = 0;
    for (const Role& ro : best->roles) {
        ns += ro.kind == RoleKind::source;
        nt += ro.kind == RoleKind::target;
    }
    // Many-to-one: the single cap is the target (a sweep can run either way).
    const bool swap = ns == 1 && nt > 1;
    for (std::size_t k = 0; k < cx.faces.size(); ++k) {
        const RoleKind kind = best->roles[k].kind;
        if (kind == RoleKind::linking) {
            r.linking_faces.push_back(cx.faces[k]);
        } else if ((kind == RoleKind::source) != swap) {
            r.source_faces.push_back(cx.faces[k]);
        } else {
            r.target_faces.push_back(cx.faces[k]);
        }
    }
    r.direction = sweep_direction(cx, r);
    r.reason = "sweepable";
    return true;
}

template <class S>
bool all_of_kind(const Model& m, const std::vector<FaceId>& faces) {
    return std::all_of(faces.begin(), faces.end(),
                       [&](FaceId f) { return std::holds_alternative<S>(m.face_surface(f)); });
}

bool one_surface(const Model& m, const std::vector<FaceId>& faces, const Tolerance& tol) {
    return std::all_of(faces.begin(), faces.end(), [&](FaceId f) {
        return same_underlying_surface(m.face_surface(faces[0]), m.face_surface(f), tol);
    });
}

// Algorithm 1 step 5 (docs/complexity.md#primitives): from surface kinds and face counts.
Primitive primitive_shape(const Model& m, const std::vector<FaceId>& faces, const Tolerance& tol) {
    if (faces.empty()) {
        return Primitive::none;
    }
    if (one_surface(m, faces, tol)) {
        if (all_of_kind<SphericalSurface>(m, faces)) {
            return Primitive::sphere;
        }
        if (all_of_kind<ToroidalSurface>(m, faces)) {
            return Primitive::torus;
        }
    }
    std::vector<FaceId> planes, others;
    for (const FaceId f : faces) {
        (std::holds_alternative<Plane>(m.face_surface(f)) ? planes : others).push_back(f);
    }
    if (!planes.empty() && !others.empty() && one_surface(m, planes, tol) &&
        one_surface(m, others, tol)) {
        const Surface& s = m.face_surface(others[0]);
        const Plane& pl = std::get<Plane>(m.face_surface(planes[0]));
        if (const auto* sph = std::get_if<SphericalSurface>(&s)) {
            if (tol.is_zero(pl.signed_distance(sph->center()))) {
                return Primitive::half_sphere;
            }
        }
        if (std::holds_alternative<ConicalSurface>(s)) {
            return Primitive::cone;
        }
    }
    if (faces.size() == 4 && others.empty()) {
        std::vector<VertexId> vs;
        for (const FaceId f : faces) {
            const std::vector<EdgeId> es = face_edges(m, f);
            if (face_loops(m, f).size() != 1 || es.size() != 3) {
                return Primitive::none;
            }
            for (const EdgeId e : es) {
                vs.push_back(m.edge(e).start);
                vs.push_back(m.edge(e).end);
            }
        }
        std::sort(vs.begin(), vs.end());
        vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
        if (vs.size() == 4) {
            return Primitive::tetrahedron;
        }
    }
    return Primitive::none;
}

// Mb compares boxes axis by axis, which the paper does in the world axes; brepscope does it
// in the part's own axes so that the metric does not change when the part is moved
// (for a part modelled along the world axes they are the world axes, up to order and
// sign). The axes: the direction carrying the most area (plane normals, axes of
// cylinders, cones, tori and revolutions, extrusion directions), then the heaviest one
// perpendicular to it; the world axes when no face gives a direction.
constexpr double kFrameAngularTolerance = 1e-6;  // radians: exporters' round-off, not design

std::optional<Vector3> face_direction(const Surface& s) {
    return std::visit(
        [](const auto& x) -> std::optional<Vector3> {
            using S = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<S, Plane>) {
                return x.normal();
            } else if constexpr (std::is_same_v<S, CylindricalSurface> ||
                                 std::is_same_v<S, ConicalSurface> ||
                                 std::is_same_v<S, ToroidalSurface> ||
                                 std::is_same_v<S, SurfaceOfRevolution>) {
                return x.axis().direction;
            } else if constexpr (std::is_same_v<S, SurfaceOfExtrusion>) {
                return x.direction();
            } else {
                return std::nullopt;
            }
        },
        s);
}

Transform part_frame(const Model& m, const std::vector<FaceId>& faces,
                     const std::vector<double>& area, const Tolerance& tol) {
    const Tolerance atol = tol.with_angular(kFrameAngularTolerance);
    std::vector<std::pair<Vector3, double>> dirs;  // in order of first appearance
    for (std::size_t k = 0; k < faces.size(); ++k) {
        const auto d = face_direction(m.face_surface(faces[k]));
        if (!d) {
            continue;
        }
        const auto it = std::find_if(dirs.begin(), dirs.end(),
                                     [&](const auto& x) { return atol.parallel(x.first, *d); });
        if (it == dirs.end()) {
            dirs.emplace_back(d->normalized(), area[k]);
        } else {
            it->second += area[k];
        }
    }
    const auto heaviest = [&](auto&& keep) -> std::optional<Vector3> {
        std::optional<Vector3> best;
        double w = -1.0;
        for (const auto& [d, a] : dirs) {
            if (keep(d) && a > w) {
                best = d;
                w = a;
            }
        }
        return best;
    };
    const auto d1 = heaviest([](const Vector3&) { return true; });
    if (!d1) {
        return Transform::Identity();
    }
    const auto d2 = heaviest([&](const Vector3& d) { return atol.perpendicular(d, *d1); });
    const Frame f = d2 ? Frame(Point3::Zero(), *d1, *d2) : Frame::from_axis(Point3::Zero(), *d1);
    Eigen::Matrix3d r;
    r.row(0) = f.x().transpose();
    r.row(1) = f.y().transpose();
    r.row(2) = f.z().transpose();
    Transform t = Transform::Identity();
    t.linear() = r;  // world coordinates to the part's axes
    return t;
}

Model moved(const Model& m, const Transform& t) {
    Model c = m;
    for (std::size_t i = 0; i < c.curve_count(); ++i) {
        const CurveId id = CurveId::from_index(i);
        c.replace_curve(id, transformed(c.curve(id), t));
    }
    for (std::size_t i = 0; i < c.surface_count(); ++i) {
        const SurfaceId id = SurfaceId::from_index(i);
        c.replace_surface(id, transformed(c.surface(id), t));
    }
    for (const VertexId v : m.vertices()) {
        c.move_vertex(v, t * m.vertex(v).point);
    }
    return c;
}

// Algorithm 2 with Eq. (5).
void partial_sweep(const Model& m, const std::vector<FaceId>& faces, std::vector<FaceSides> sides,
                   const measures::FaceSides& outward, const measures::FaceMeasures* measured,
                   const Tolerance& tol, SweepResult& r) {
    r.partial = true;
    for (std::size_t k = 0; k < faces.size(); ++k) {
        if (sides[k].scheme == FaceScheme::unstructured &&
            sides[k].holes > kRectanglePrimitiveMinHoles && force_rectangle(m, sides[k])) {
            ++r.forced_rectangles;
            r.schemes[k] = FaceScheme::rectangle;
        }
    }
    const Chains chains = find_chains(m, faces, sides, outward, tol);
    r.chains.clear();
    for (const SweepChain& c : chains.chains) {
        if (c.complete && !c.self_intersecting) {
            r.chains.push_back(c);
        }
    }
    if (r.chains.empty()) {
        r.value = 0.0;
        r.reason = "no linking chains";
        return;
    }
    // A face whose area cannot be measured counts as 0 (the validator reports it).
    std::vector<std::optional<double>> areas;
    if (measured != nullptr) {
        for (const FaceId f : faces) {
            areas.push_back(measured->area(f));
        }
    } else {
        measures::MassOptions area_options;
        area_options.gauss_points = kAreaGaussPoints;
        areas = measures::face_areas(m, faces, tol, area_options);
    }
    std::vector<double> area(faces.size(), 0.0);
    double total_area = 0.0;
    for (std::size_t k = 0; k < faces.size(); ++k) {
        area[k] = areas[k].value_or(0.0);
        total_area += area[k];
    }
    // The boxes in the part's own frame: the measured faces moved, or a moved copy measured.
    const Transform frame = part_frame(m, faces, area, tol);
    std::vector<measures::Box3> boxes;
    if (measured != nullptr) {
        for (const FaceId f : faces) {
            boxes.push_back(measured->face_box(f, &frame));
        }
    } else {
        boxes = measures::face_boxes(moved(m, frame), faces, tol);
    }
    const auto index_of = [&](FaceId f) {
        return static_cast<std::size_t>(std::lower_bound(faces.begin(), faces.end(), f) -
                                        faces.begin());
    };
    double chain_area = 0.0;
    measures::Box3 chain_box, volume_box;
    std::size_t holes = 0;
    for (const SweepChain& c : r.chains) {
        r.chain_faces += c.faces.size();
        for (const FaceId f : c.faces) {
            chain_area += area[index_of(f)];
            chain_box.extend(boxes[index_of(f)]);
        }
        holes += c.cylinder_hole;
    }
    for (const measures::Box3& b : boxes) {
        volume_box.extend(b);
    }
    r.face_fraction = static_cast<double>(r.chain_faces) / static_cast<double>(faces.size());
    r.area_fraction = total_area > 0.0 ? chain_area / total_area : 0.0;

    for (int d = 0; d < 3; ++d) {
        const double slack =
            kBoxAxisRelativeTolerance * (volume_box.max()(d) - volume_box.min()(d));
        r.box_axes_equal += std::abs(chain_box.min()(d) - volume_box.min()(d)) <= slack &&
                            std::abs(chain_box.max()(d) - volume_box.max()(d)) <= slack;
    }
    const std::size_t nc = r.chains.size();
    r.mb = kBoxModifier[r.box_axes_equal];
    r.mh = std::max(kHoleModifierFloor, static_cast<double>(nc - holes) / static_cast<double>(nc));
    r.mc = nc > kManyChains && r.box_axes_equal < 3 ? 1.0 / static_cast<double>(nc) : 1.0;
    r.unclamped = r.mb * r.mh * r.mc * std::max(r.face_fraction, r.area_fraction);
    r.value = std::min(r.unclamped, kPartialSweepCap);
    r.reason = "partial";
}

}  // namespace

SweepResult detect_sweep(const Model& m, SolidId solid, const Tolerance& tol) {
    return detect_sweep(m, solid, tol, measures::FaceSides(m, tol));
}

SweepResult detect_sweep(const Model& m, SolidId solid, const Tolerance& tol,
                         const measures::FaceSides& outward,
                         const measures::FaceMeasures* measured) {
    SweepResult r;
    r.faces = solid_faces(m, solid);
    std::vector<FaceSides> sides;
    sides.reserve(r.faces.size());
    for (const FaceId f : r.faces) {
        sides.push_back(face_sides(m, f, tol, outward));
        r.schemes.push_back(sides.back().scheme);
    }
    const Chains chains = find_chains(m, r.faces, sides, outward, tol);
    for (const SweepChain& c : chains.chains) {
        if (c.complete && !c.self_intersecting) {
            r.chains.push_back(c);
        }
    }
    EdgeTypes types(m, tol, outward);
    const SweepContext cx{m, tol, r.faces, sides, chains, types, outward};
    const std::string why = r.faces.empty() ? "no faces" : "";
    if (!r.faces.empty() && auto_sweep(cx, r)) {
        r.sweepable = true;
        r.value = kSweepableValue;
        return r;
    }
    r.primitive = primitive_shape(m, r.faces, tol);
    if (r.primitive != Primitive::none) {
        r.value = kPrimitiveValue;
        r.reason = "primitive: " + std::string(to_string(r.primitive));
        return r;
    }
    const std::string failed = r.reason;
    partial_sweep(m, r.faces, std::move(sides), outward, measured, tol, r);
    r.reason += " (" + (why.empty() ? failed : why) + ")";
    return r;
}

}  // namespace brepscope::analysis
