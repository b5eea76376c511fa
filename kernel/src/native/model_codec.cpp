#include "brepscope/kernel/native/model_codec.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <variant>

#include "brepscope/kernel/geometry_error.hpp"
#include "brepscope/kernel/native/prefault.hpp"
#include "brepscope/kernel/topology/validator.hpp"
#include "geometry_records.hpp"

namespace brepscope::topology {

// The codec's view of the Model's private arenas (Model declares it a friend).
struct NativeModelAccess {
    // Mutable for the reader, const for the writer (M = Model or const Model).
    template <class M>
    static auto& vertices(M& m) {
        return m.vertices_;
    }
    template <class M>
    static auto& edges(M& m) {
        return m.edges_;
    }
    template <class M>
    static auto& half_edges(M& m) {
        return m.half_edges_;
    }
    template <class M>
    static auto& loops(M& m) {
        return m.loops_;
    }
    template <class M>
    static auto& faces(M& m) {
        return m.faces_;
    }
    template <class M>
    static auto& shells(M& m) {
        return m.shells_;
    }
    template <class M>
    static auto& solids(M& m) {
        return m.solids_;
    }
    template <class M>
    static auto& instances(M& m) {
        return m.instances_;
    }
    template <class M>
    static auto& curves(M& m) {
        return m.curves_;
    }
    template <class M>
    static auto& surfaces(M& m) {
        return m.surfaces_;
    }
    template <class M>
    static auto& pcurves(M& m) {
        return m.pcurves_;
    }
    template <class M>
    static auto& source_ids(M& m) {
        return m.source_ids_;
    }
};

}  // namespace brepscope::topology

namespace brepscope::native {

namespace {

using namespace topology;
using Access = NativeModelAccess;

// Smallest record of each arena, in bytes: the bound a hostile count is checked against.
constexpr std::size_t kVertexBytes = 4 * 8 + 4 + 1;
constexpr std::size_t kEdgeBytes = 3 * 4 + 2 * 8 + 3 * 4 + 1;
constexpr std::size_t kHalfEdgeBytes = 6 * 4 + 1;
constexpr std::size_t kLoopBytes = 5 * 4 + 1;
constexpr std::size_t kFaceBytes = 5 * 4 + 1;
constexpr std::size_t kShellBytes = 3 * 4 + 1;
constexpr std::size_t kSolidBytes = 4 + 1;
constexpr std::size_t kInstanceBytes = 4 + 12 * 8 + 4 + 1;

// ---- writing ----------------------------------------------------------------------------

template <class IdT>
void put_id(SectionWriter& w, IdT id) {
    w.u32(id.value());
}

std::uint8_t flags(std::initializer_list<bool> bits) {
    std::uint8_t f = 0, bit = 1;
    for (const bool b : bits) {
        if (b) {
            f |= bit;
        }
        bit = static_cast<std::uint8_t>(bit << 1);
    }
    return f;
}

// ---- reading ----------------------------------------------------------------------------

// Bounds of every id kind, known once all counts are read (the arenas refer to each other).
struct Capacities {
    std::size_t of[kEntityKindCount] = {};
    std::size_t operator[](EntityKind k) const { return of[static_cast<std::size_t>(k)]; }
};

[[noreturn]] [[gnu::noinline]] [[gnu::cold]] void id_beyond(const SectionReader& r,
                                                            std::uint64_t at, EntityKind kind,
                                                            std::uint32_t v, std::size_t cap) {
    r.fail_at(at, std::string(to_string(kind)) + " id " + std::to_string(v) + " beyond the " +
                      std::to_string(cap) + " in the file");
}

// Inlined: an arena's records are a few ids each, read in a tight loop.
template <class IdT>
[[gnu::always_inline]] inline IdT get_id(SectionReader& r, const Capacities& caps,
                                         EntityKind kind) {
    const std::uint64_t at = r.offset();
    const std::uint32_t v = r.u32();
    const IdT id(v);
    if (id.valid() && id.index() >= caps[kind]) [[unlikely]] {
        id_beyond(r, at, kind, v, caps[kind]);
    }
    return id;
}

[[noreturn]] [[gnu::noinline]] [[gnu::cold]] void unknown_flags(const SectionReader& r,
                                                                std::uint64_t at, std::uint8_t f) {
    r.fail_at(at, "unknown flag bits " + std::to_string(f));
}

[[gnu::always_inline]] inline std::uint8_t get_flags(SectionReader& r, int bits) {
    const std::uint64_t at = r.offset();
    const std::uint8_t f = r.u8();
    if ((f >> bits) != 0) [[unlikely]] {
        unknown_flags(r, at, f);
    }
    return f;
}

// The arena counts come first in each section; read them all before any record so that
// ids can be checked as they are read.
Capacities read_capacities(const FileReader& file) {
    Capacities caps;
    const std::pair<const char*, EntityKind> arenas[] = {
        {"VERT", EntityKind::vertex},    {"EDGE", EntityKind::edge},
        {"HALF", EntityKind::half_edge}, {"LOOP", EntityKind::loop},
        {"FACE", EntityKind::face},      {"SHEL", EntityKind::shell},
        {"SOLD", EntityKind::solid},     {"INST", EntityKind::instance},
        {"CURV", EntityKind::curve},     {"SURF", EntityKind::surface},
        {"PCRV", EntityKind::pcurve},
    };
    const std::size_t min_bytes[] = {
        kVertexBytes,         kEdgeBytes,           kHalfEdgeBytes,      kLoopBytes,
        kFaceBytes,           kShellBytes,          kSolidBytes,         kInstanceBytes,
        kGeometryRecordBytes, kGeometryRecordBytes, kGeometryRecordBytes};
    for (std::size_t i = 0; i < std::size(arenas); ++i) {
        SectionReader r = file.section(arenas[i].first);
        const std::size_t n = r.count(min_bytes[i], "records");
        if (n >= Id<VertexTag>::kInvalidValue) {
            r.fail("more records than 32-bit ids can name");
        }
        caps.of[static_cast<std::size_t>(arenas[i].second)] = n;
    }
    return caps;
}

void check_solid_shell_lists(const Model& m, const FileReader& file) {
    for (const SolidId s : m.solids()) {
        std::size_t steps = 0;
        for (ShellId sh = m.solid(s).first_shell; sh.valid(); sh = m.shell(sh).next) {
            if (!m.contains(sh) || m.shell(sh).solid != s || ++steps > m.shell_capacity()) {
                throw FormatError("SOLD", file.section("SOLD").offset(),
                                  "solid " + std::to_string(s.value()) +
                                      "'s shell list does not end in its own shells");
            }
        }
    }
}

// A section of one arena: the count, then each record.
template <class E, class F>
void put_arena(FileWriter& file, const char* tag, const std::vector<E>& arena, F&& record) {
    SectionWriter w;
    w.u64(arena.size());
    for (const E& e : arena) {
        record(w, e);
    }
    file.add(tag, std::move(w).take());
}

// Room for n values, backed with pages before they are written.
template <class V>
void reserve_backed(std::vector<V>& v, std::size_t n) {
    v.reserve(n);
    prefault_for_writing(v.data(), n * sizeof(V));
}

// An arena of plain records, each filled in place and then appended (the arena's memory
// is written once, not defaulted first).
template <class E, class F>
void get_arena(const FileReader& file, const char* tag, std::size_t min_bytes,
               std::vector<E>& arena, F&& record) {
    SectionReader r = file.section(tag);
    const std::size_t n = r.count(min_bytes, "records");
    reserve_backed(arena, n);
    for (std::size_t i = 0; i < n; ++i) {
        E e;
        record(r, e);
        arena.push_back(std::move(e));
    }
    r.expect_end();
}

// An arena of geometry values (variants, built by their decoders).
template <class V, class F>
void get_values(const FileReader& file, const char* tag, std::vector<V>& arena, F&& decode) {
    SectionReader r = file.section(tag);
    const std::size_t n = r.count(kGeometryRecordBytes, "records");
    reserve_backed(arena, n);
    for (std::size_t i = 0; i < n; ++i) {
        arena.push_back(decode(r));
    }
    r.expect_end();
}

}  // namespace

void write_model(FileWriter& file, const Model& m) {
    put_arena(file, "VERT", Access::vertices(m), [](SectionWriter& w, const Vertex& v) {
        put_point(w, v.point, "vertex");
        put_real(w, v.tolerance, "vertex tolerance");
        put_id(w, v.first_edge);
        w.u8(flags({v.alive}));
    });
    put_arena(file, "EDGE", Access::edges(m), [](SectionWriter& w, const Edge& e) {
        put_id(w, e.start);
        put_id(w, e.end);
        put_id(w, e.curve);
        w.f64(e.range.lo);
        w.f64(e.range.hi);
        put_id(w, e.first_half_edge);
        put_id(w, e.next_at_start);
        put_id(w, e.next_at_end);
        w.u8(flags({e.same_sense, e.degenerate, e.alive}));
    });
    put_arena(file, "HALF", Access::half_edges(m), [](SectionWriter& w, const HalfEdge& h) {
        put_id(w, h.edge);
        put_id(w, h.loop);
        put_id(w, h.next);
        put_id(w, h.prev);
        put_id(w, h.radial_next);
        put_id(w, h.pcurve);
        w.u8(flags({h.forward, h.alive}));
    });
    put_arena(file, "LOOP", Access::loops(m), [](SectionWriter& w, const Loop& l) {
        put_id(w, l.face);
        put_id(w, l.first);
        put_id(w, l.vertex);
        put_id(w, l.prev);
        put_id(w, l.next);
        w.u8(flags({l.outer, l.alive}));
    });
    put_arena(file, "FACE", Access::faces(m), [](SectionWriter& w, const Face& f) {
        put_id(w, f.shell);
        put_id(w, f.surface);
        put_id(w, f.first_loop);
        put_id(w, f.prev);
        put_id(w, f.next);
        w.u8(flags({f.same_sense, f.alive}));
    });
    put_arena(file, "SHEL", Access::shells(m), [](SectionWriter& w, const Shell& s) {
        put_id(w, s.solid);
        put_id(w, s.first_face);
        put_id(w, s.next);
        w.u8(flags({s.closed, s.is_void, s.alive}));
    });
    put_arena(file, "SOLD", Access::solids(m), [](SectionWriter& w, const Solid& s) {
        put_id(w, s.first_shell);
        w.u8(flags({s.alive}));
    });
    put_arena(file, "INST", Access::instances(m), [](SectionWriter& w, const Instance& i) {
        put_id(w, i.solid);
        write_placement(w, i.placement);
        w.string(i.name);
        w.u8(flags({i.alive}));
    });
    put_arena(file, "CURV", Access::curves(m), put_curve);
    put_arena(file, "SURF", Access::surfaces(m), put_surface);
    put_arena(file, "PCRV", Access::pcurves(m), put_pcurve);
    SectionWriter w;
    const auto& ids = Access::source_ids(m);
    w.boolean(!ids.empty());
    // Each kind's #ids as zigzag varints of the difference from the previous one: an
    // exporter numbers an entity's kind mostly in order, so most take one or two bytes.
    for (const auto& v : ids) {
        w.u64(v.size());
        std::int64_t previous = 0;
        for (const std::int64_t id : v) {
            w.zigzag(static_cast<std::int64_t>(static_cast<std::uint64_t>(id) -
                                               static_cast<std::uint64_t>(previous)));
            previous = id;
        }
    }
    file.add("SRCI", std::move(w).take());
}

Model read_model(const FileReader& file) {
    const Capacities caps = read_capacities(file);
    Model m;
    get_arena(file, "VERT", kVertexBytes, Access::vertices(m), [&](SectionReader& r, Vertex& v) {
        v.point = get_point(r);
        v.tolerance = r.finite();
        if (v.tolerance < 0.0) {
            r.fail("a negative vertex tolerance");
        }
        v.first_edge = get_id<EdgeId>(r, caps, EntityKind::edge);
        v.alive = get_flags(r, 1) & 1;
    });
    get_arena(file, "EDGE", kEdgeBytes, Access::edges(m), [&](SectionReader& r, Edge& e) {
        e.start = get_id<VertexId>(r, caps, EntityKind::vertex);
        e.end = get_id<VertexId>(r, caps, EntityKind::vertex);
        e.curve = get_id<CurveId>(r, caps, EntityKind::curve);
        const std::uint64_t at = r.offset();
        e.range.lo = r.f64();
        e.range.hi = r.f64();
        if (std::isnan(e.range.lo) || std::isnan(e.range.hi) || !(e.range.lo <= e.range.hi)) {
            r.fail_at(at, "an edge range that is not an interval");
        }
        e.first_half_edge = get_id<HalfEdgeId>(r, caps, EntityKind::half_edge);
        e.next_at_start = get_id<EdgeId>(r, caps, EntityKind::edge);
        e.next_at_end = get_id<EdgeId>(r, caps, EntityKind::edge);
        const std::uint8_t f = get_flags(r, 3);
        e.same_sense = f & 1;
        e.degenerate = f & 2;
        e.alive = f & 4;
    });
    get_arena(file, "HALF", kHalfEdgeBytes, Access::half_edges(m),
              [&](SectionReader& r, HalfEdge& h) {
                  h.edge = get_id<EdgeId>(r, caps, EntityKind::edge);
                  h.loop = get_id<LoopId>(r, caps, EntityKind::loop);
                  h.next = get_id<HalfEdgeId>(r, caps, EntityKind::half_edge);
                  h.prev = get_id<HalfEdgeId>(r, caps, EntityKind::half_edge);
                  h.radial_next = get_id<HalfEdgeId>(r, caps, EntityKind::half_edge);
                  h.pcurve = get_id<PCurveId>(r, caps, EntityKind::pcurve);
                  const std::uint8_t f = get_flags(r, 2);
                  h.forward = f & 1;
                  h.alive = f & 2;
              });
    get_arena(file, "LOOP", kLoopBytes, Access::loops(m), [&](SectionReader& r, Loop& l) {
        l.face = get_id<FaceId>(r, caps, EntityKind::face);
        l.first = get_id<HalfEdgeId>(r, caps, EntityKind::half_edge);
        l.vertex = get_id<VertexId>(r, caps, EntityKind::vertex);
        l.prev = get_id<LoopId>(r, caps, EntityKind::loop);
        l.next = get_id<LoopId>(r, caps, EntityKind::loop);
        const std::uint8_t f = get_flags(r, 2);
        l.outer = f & 1;
        l.alive = f & 2;
    });
    get_arena(file, "FACE", kFaceBytes, Access::faces(m), [&](SectionReader& r, Face& f) {
        f.shell = get_id<ShellId>(r, caps, EntityKind::shell);
        f.surface = get_id<SurfaceId>(r, caps, EntityKind::surface);
        f.first_loop = get_id<LoopId>(r, caps, EntityKind::loop);
        f.prev = get_id<FaceId>(r, caps, EntityKind::face);
        f.next = get_id<FaceId>(r, caps, EntityKind::face);
        const std::uint8_t fl = get_flags(r, 2);
        f.same_sense = fl & 1;
        f.alive = fl & 2;
    });
    get_arena(file, "SHEL", kShellBytes, Access::shells(m), [&](SectionReader& r, Shell& s) {
        s.solid = get_id<SolidId>(r, caps, EntityKind::solid);
        s.first_face = get_id<FaceId>(r, caps, EntityKind::face);
        s.next = get_id<ShellId>(r, caps, EntityKind::shell);
        const std::uint8_t f = get_flags(r, 3);
        s.closed = f & 1;
        s.is_void = f & 2;
        s.alive = f & 4;
    });
    get_arena(file, "SOLD", kSolidBytes, Access::solids(m), [&](SectionReader& r, Solid& s) {
        s.first_shell = get_id<ShellId>(r, caps, EntityKind::shell);
        s.alive = get_flags(r, 1) & 1;
    });
    get_arena(file, "INST", kInstanceBytes, Access::instances(m),
              [&](SectionReader& r, Instance& i) {
                  i.solid = get_id<SolidId>(r, caps, EntityKind::solid);
                  i.placement = read_placement(r);
                  i.name = r.string();
                  i.alive = get_flags(r, 1) & 1;
              });
    get_values(file, "CURV", Access::curves(m), get_curve);
    get_values(file, "SURF", Access::surfaces(m), get_surface);
    get_values(file, "PCRV", Access::pcurves(m), get_pcurve);
    {
        SectionReader r = file.section("SRCI");
        auto& ids = Access::source_ids(m);
        if (r.boolean()) {
            ids.resize(kEntityKindCount);
            for (auto& v : ids) {
                const std::size_t n = r.count(1, "#ids");
                reserve_backed(v, n);
                v.resize(n);
                std::uint64_t previous = 0;  // unsigned: a hostile delta wraps, never overflows
                for (std::int64_t& id : v) {
                    previous += static_cast<std::uint64_t>(r.zigzag());
                    id = static_cast<std::int64_t>(previous);
                }
            }
        }
        r.expect_end();
    }
    // Links an alive entity needs before the structural rules can walk them.
    // An edge's range lies in its curve's domain and, on a periodic curve, spans at most
    // one turn: what every import gives (code that steps along an edge relies on it).
    const double slack = Tolerance{}.parametric();
    for (const EdgeId e : m.edges()) {
        const Edge& edge = m.edge(e);
        const auto refuse = [&](const std::string& why) {
            throw FormatError("EDGE", file.section("EDGE").offset(),
                              "edge " + std::to_string(e.value()) + " " + why);
        };
        if (edge.degenerate) {
            continue;
        }
        if (!edge.curve.valid()) {
            refuse("has no curve");
        }
        const Curve& c = m.curve(edge.curve);
        const Interval d = range(c);
        if (is_periodic(c)) {
            if (!(edge.range.hi - edge.range.lo <= period(c) + slack)) {
                refuse("runs more than one turn of its periodic curve");
            }
        } else if ((std::isfinite(d.lo) && edge.range.lo < d.lo - slack) ||
                   (std::isfinite(d.hi) && edge.range.hi > d.hi + slack)) {
            refuse("runs outside its curve's parameter range");
        }
    }
    for (const FaceId f : m.faces()) {
        if (!m.face(f).surface.valid()) {
            throw FormatError("FACE", file.section("FACE").offset(),
                              "face " + std::to_string(f.value()) + " has no surface");
        }
    }
    for (const Diagnostic& d : check_structure(m)) {
        if (d.kind != DiagnosticKind::loop_vertex_gap) {
            throw FormatError("model", 0,
                              "the topology is inconsistent: " + format(d) +
                                  " (a file written by brepscope never is: it was altered)");
        }
    }
    check_solid_shell_lists(m, file);
    return m;
}

void write_placement(SectionWriter& w, const Transform& t) {
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            put_real(w, t.linear()(r, c), "placement");
        }
    }
    put_point(w, Vector3(t.translation()), "placement");
}

Transform read_placement(SectionReader& r) {
    const std::uint64_t at = r.offset();
    Transform t = Transform::Identity();
    for (int c = 0; c < 3; ++c) {
        for (int row = 0; row < 3; ++row) {
            t.linear()(row, c) = r.finite();
        }
    }
    t.translation() = get_point(r);
    const Eigen::Matrix3d gram = t.linear().transpose() * t.linear();
    if (!((gram - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= Tolerance{}.angular()) ||
        !(t.linear().determinant() > 0.0)) {
        r.fail_at(at, "a placement that is not a rigid motion");
    }
    return t;
}

void write_tolerance(SectionWriter& w, const Tolerance& tol) {
    put_real(w, tol.linear(), "tolerance");
    put_real(w, tol.angular(), "tolerance");
    put_real(w, tol.parametric(), "tolerance");
}

Tolerance read_tolerance(SectionReader& r) {
    const std::uint64_t at = r.offset();
    const double linear = r.finite(), angular = r.finite(), parametric = r.finite();
    if (!(linear > 0.0) || !(angular > 0.0) || !(parametric > 0.0)) {
        r.fail_at(at, "a tolerance that is not positive");
    }
    return Tolerance(linear, angular, parametric);
}

std::string write_model_file(const Model& model, const Tolerance& tolerance) {
    FileWriter file;
    write_model(file, model);
    SectionWriter w;
    write_tolerance(w, tolerance);
    file.add("TOLR", std::move(w).take());
    return file.finish();
}

ModelFile read_model_file(std::string_view bytes) {
    const FileReader file(bytes);
    ModelFile out{read_model(file), Tolerance{}};
    SectionReader r = file.section("TOLR");
    out.tolerance = read_tolerance(r);
    r.expect_end();
    return out;
}

}  // namespace brepscope::native
