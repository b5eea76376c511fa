#include "query.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "brepscope/kernel/topology/query_index.hpp"
#include "brepscope/step/import.hpp"
#include "import_report.hpp"
#include "json.hpp"

namespace brepscope::cli {

namespace {

using topology::ClosestPoint;
using topology::Containment;
using topology::EntityKind;
using topology::QueryIndex;
using topology::RayHit;

constexpr std::string_view kUsage =
    "usage: brepscope query FILE [--classify X,Y,Z]... [--distance X,Y,Z]...\n"
    "       [--ray OX,OY,OZ,DX,DY,DZ]... [--points FILE --as classify|distance|ray]\n"
    "       [--all] [--threads N] [--json]\n"
    "  containment, closest boundary point and ray hits (--all: every hit, not the first)\n"
    "  on the file's placed solids, in the file's length unit; --points reads one point (3\n"
    "  numbers) or ray (6) per line, separated by spaces or commas ('#' starts a comment)\n";

enum class Kind { classify, distance, ray };

struct Query {
    Kind kind = Kind::classify;
    Point3 point = Point3::Zero();
    Vector3 direction = Vector3::Zero();
};

// Numbers separated by commas or blanks; nullopt unless exactly `count` finite ones.
std::optional<std::vector<double>> numbers(std::string_view s, std::size_t count) {
    std::vector<double> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ',' || s[i] == ' ' || s[i] == '\t' || s[i] == '\r'))
            ++i;
        if (i >= s.size())
            break;
        double v = 0.0;
        const char* begin = s.data() + i;
        const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), v);
        if (ec != std::errc() || !std::isfinite(v))
            return std::nullopt;
        out.push_back(v);
        i += static_cast<std::size_t>(end - begin);
        if (i < s.size() && s[i] != ',' && s[i] != ' ' && s[i] != '\t' && s[i] != '\r')
            return std::nullopt;
    }
    if (out.size() != count)
        return std::nullopt;
    return out;
}

std::optional<Query> make_query(Kind kind, std::string_view text) {
    const auto v = numbers(text, kind == Kind::ray ? 6 : 3);
    if (!v)
        return std::nullopt;
    Query q;
    q.kind = kind;
    q.point = Point3((*v)[0], (*v)[1], (*v)[2]);
    if (kind == Kind::ray) {
        q.direction = Vector3((*v)[3], (*v)[4], (*v)[5]);
        if (!(q.direction.squaredNorm() > 0.0))
            return std::nullopt;
    }
    return q;
}

std::string_view entity_name(EntityKind k) {
    switch (k) {
        case EntityKind::vertex:
            return "vertex";
        case EntityKind::edge:
            return "edge";
        case EntityKind::face:
            return "face";
        default:
            return "entity";
    }
}

// Components + 0.0: a negated zero prints as 0.
Json json_vector(const Vector3& v) {
    return {v.x() + 0.0, v.y() + 0.0, v.z() + 0.0};
}

std::string text_vector(const Vector3& v) {
    return "(" + json_number(v.x() + 0.0) + ", " + json_number(v.y() + 0.0) + ", " +
           json_number(v.z() + 0.0) + ")";
}

Json json_id(const std::optional<std::int64_t>& id) {
    return id ? Json(*id) : Json();
}

// One answer, in world coordinates, with the placed solid it concerns.
struct Answer {
    Containment containment = Containment::unknown;
    std::string reason;
    std::optional<std::size_t> solid;  // index into ImportResult::solids
    std::optional<ClosestPoint> closest;
    std::vector<std::pair<std::size_t, RayHit>> hits;
};

Answer answer(const step::ImportResult& r, const QueryIndex& index, const Query& q, bool all) {
    Answer a;
    if (q.kind == Kind::classify) {
        bool unknown = false;
        for (std::size_t i = 0; i < r.solids.size(); ++i) {
            const Transform& place = r.solids[i].placement;
            const topology::Classification c =
                index.classify(r.solids[i].solid, place.inverse() * q.point);
            if (c.containment == Containment::on) {
                a.containment = Containment::on;
                a.solid = i;
                a.closest = c.on;
                a.closest->point = place * a.closest->point;
                return a;
            }
            if (c.containment == Containment::inside && !a.solid) {
                a.solid = i;
            } else if (c.containment == Containment::unknown && !unknown) {
                unknown = true;
                a.reason = "solid [" + std::to_string(i) + "]: " + c.reason;
            }
        }
        a.containment = a.solid   ? Containment::inside
                        : unknown ? Containment::unknown
                                  : Containment::outside;
        return a;
    }
    if (q.kind == Kind::distance) {
        for (std::size_t i = 0; i < r.solids.size(); ++i) {
            const Transform& place = r.solids[i].placement;
            auto c = index.closest(r.solids[i].solid, place.inverse() * q.point);
            if (c && (!a.closest || c->distance < a.closest->distance)) {
                c->point = place * c->point;
                a.closest = c;
                a.solid = i;
            }
        }
        return a;
    }
    for (std::size_t i = 0; i < r.solids.size(); ++i) {
        const Transform& place = r.solids[i].placement;
        const Transform inv = place.inverse();
        for (RayHit h :
             index.ray_cast(r.solids[i].solid, inv * q.point, inv.linear() * q.direction, all)) {
            h.point = place * h.point;
            h.normal = place.linear() * h.normal;
            a.hits.push_back({i, h});
        }
    }
    std::stable_sort(a.hits.begin(), a.hits.end(),
                     [](const auto& x, const auto& y) { return x.second.t < y.second.t; });
    if (!all && a.hits.size() > 1)
        a.hits.resize(1);
    return a;
}

Json query_json(const step::ImportResult& r, const Query& q, const Answer& a) {
    const auto solid = [](std::optional<std::size_t> i) { return i ? Json(*i) : Json(); };
    const auto add_closest = [](Json& o, const ClosestPoint& c) {
        o["distance"] = c.distance;
        o["closest"] = json_vector(c.point);
        o["entity"] = entity_name(c.entity.kind);
        o["step_id"] = json_id(c.step_id);
        o["u"] = c.u;
        o["v"] = c.v;
    };
    Json o;
    if (q.kind == Kind::classify) {
        o["kind"] = "classify";
        o["point"] = json_vector(q.point);
        o["containment"] = topology::to_string(a.containment);
        o["solid"] = solid(a.solid);
        if (a.solid)
            o["solid_step_id"] = r.solids[*a.solid].step_id;
        if (a.closest)
            add_closest(o, *a.closest);
        if (!a.reason.empty())
            o["reason"] = a.reason;
        return o;
    }
    if (q.kind == Kind::distance) {
        o["kind"] = "distance";
        o["point"] = json_vector(q.point);
        o["solid"] = solid(a.solid);
        if (a.closest)
            add_closest(o, *a.closest);
        else
            o["distance"] = nullptr;
        return o;
    }
    o["kind"] = "ray";
    o["origin"] = json_vector(q.point);
    o["direction"] = json_vector(q.direction);
    Json hits = Json::array();
    for (const auto& [i, h] : a.hits) {
        Json hit;
        hit["t"] = h.t;
        hit["point"] = json_vector(h.point);
        hit["normal"] = json_vector(h.normal);
        hit["entity"] = entity_name(h.entity.kind);
        hit["step_id"] = json_id(h.step_id);
        hit["solid"] = i;
        hit["u"] = h.u;
        hit["v"] = h.v;
        hits.push_back(std::move(hit));
    }
    o["hits"] = std::move(hits);
    return o;
}

void query_text(const step::ImportResult& r, const Query& q, const Answer& a, std::ostream& out) {
    const auto where = [&](const ClosestPoint& c) {
        return std::string(entity_name(c.entity.kind)) +
               (c.step_id ? " #" + std::to_string(*c.step_id) : std::string()) + " at " +
               text_vector(c.point);
    };
    const auto solid_name = [&](std::size_t i) {
        return "solid [" + std::to_string(i) + "] #" + std::to_string(r.solids[i].step_id);
    };
    if (q.kind == Kind::classify) {
        out << "  classify " << text_vector(q.point) << ": " << topology::to_string(a.containment);
        if (a.solid)
            out << " " << solid_name(*a.solid);
        if (a.closest)
            out << ", " << where(*a.closest) << " (distance " << json_number(a.closest->distance)
                << ")";
        if (!a.reason.empty())
            out << " (" << a.reason << ")";
        out << "\n";
    } else if (q.kind == Kind::distance) {
        out << "  distance " << text_vector(q.point) << ": ";
        if (a.closest)
            out << json_number(a.closest->distance) << " to " << solid_name(*a.solid) << ", "
                << where(*a.closest) << "\n";
        else
            out << "no solid\n";
    } else {
        out << "  ray " << text_vector(q.point) << " along " << text_vector(q.direction) << ": "
            << a.hits.size() << (a.hits.size() == 1 ? " hit" : " hits") << "\n";
        for (const auto& [i, h] : a.hits)
            out << "    t " << json_number(h.t) << " at " << text_vector(h.point) << " on "
                << solid_name(i) << " " << entity_name(h.entity.kind)
                << (h.step_id ? " #" + std::to_string(*h.step_id) : std::string()) << ", normal "
                << text_vector(h.normal) << "\n";
    }
}

}  // namespace

int run_query(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
    std::string file, points_file;
    std::optional<Kind> points_kind;
    std::vector<Query> queries;
    bool json = false, all = false;
    unsigned threads = 0;
    const auto usage = [&](const std::string& why) {
        err << "brepscope query: " << why << "\n" << kUsage;
        return kExitUsage;
    };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        const auto value = [&]() -> std::optional<std::string_view> {
            if (i + 1 >= args.size())
                return std::nullopt;
            return args[++i];
        };
        if (a == "--json") {
            json = true;
        } else if (a == "--all") {
            all = true;
        } else if (a == "--classify" || a == "--distance" || a == "--ray") {
            const Kind k = a == "--classify"   ? Kind::classify
                           : a == "--distance" ? Kind::distance
                                               : Kind::ray;
            const auto v = value();
            const auto q = v ? make_query(k, *v) : std::nullopt;
            if (!q)
                return usage(
                    std::string(a) + " needs " +
                    (k == Kind::ray ? "OX,OY,OZ,DX,DY,DZ with a non-zero direction" : "X,Y,Z") +
                    (v ? ", not '" + std::string(*v) + "'" : std::string()));
            queries.push_back(*q);
        } else if (a == "--points") {
            const auto v = value();
            if (!v)
                return usage("--points needs a file name");
            points_file = std::string(*v);
        } else if (a == "--as") {
            const auto v = value();
            if (v == "classify")
                points_kind = Kind::classify;
            else if (v == "distance")
                points_kind = Kind::distance;
            else if (v == "ray")
                points_kind = Kind::ray;
            else
                return usage("--as needs classify, distance or ray");
        } else if (a == "--threads") {
            const auto v = value();
            unsigned n = 0;
            if (!v || std::from_chars(v->data(), v->data() + v->size(), n).ec != std::errc())
                return usage("--threads needs a whole number (0: one per core)");
            threads = n;
        } else if (!a.empty() && a.front() == '-') {
            return usage("unknown option '" + std::string(a) + "'");
        } else if (file.empty()) {
            file = std::string(a);
        } else {
            return usage("one input file only ('" + std::string(a) + "')");
        }
    }
    if (file.empty())
        return usage("no input file");
    if (!points_file.empty() != points_kind.has_value())
        return usage("--points and --as go together");
    if (!points_file.empty()) {
        std::ifstream in(points_file);
        if (!in)
            return usage("cannot read '" + points_file + "'");
        std::string line;
        for (std::size_t n = 1; std::getline(in, line); ++n) {
            std::string_view l = line;
            if (const auto hash = l.find('#'); hash != std::string_view::npos)
                l = l.substr(0, hash);
            if (l.find_first_not_of(" \t\r,") == std::string_view::npos)
                continue;
            const auto q = make_query(*points_kind, l);
            if (!q) {
                err << "brepscope query: " << points_file << ":" << n << ": expected "
                    << (*points_kind == Kind::ray ? "six numbers (a non-zero direction)"
                                                  : "three numbers")
                    << ", not '" << line << "'\n";
                return kExitUsage;
            }
            queries.push_back(*q);
        }
    }
    if (queries.empty())
        return usage("nothing to ask: give --classify, --distance, --ray or --points");

    const step::ImportResult r = step::import_file(file);
    if (r.solids.empty()) {
        err << "brepscope query: " << file << ": no B-Rep solid could be read\n";
        import_diagnostics_text(r, err);
        return kExitUnreadable;
    }
    const QueryIndex index(r.model, r.tolerance);
    std::vector<Answer> answers(queries.size());
    {
        unsigned t = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
        t = static_cast<unsigned>(std::min<std::size_t>(t, queries.size()));
        std::vector<std::thread> pool;
        for (unsigned k = 0; k < t; ++k)
            pool.emplace_back([&, k] {
                for (std::size_t i = k; i < queries.size(); i += t)
                    answers[i] = answer(r, index, queries[i], all);
            });
        for (std::thread& th : pool)
            th.join();
    }
    int rc = import_exit_code(r);
    for (const Answer& a : answers)
        if (a.containment == Containment::unknown && !a.reason.empty())
            rc = worse_exit_code(rc, kExitIncomplete);
    if (json) {
        Json o;
        o["file"] = r.file;
        o["length_unit"] = r.length_unit_name;
        add_import_diagnostics(o, r);
        Json answered = Json::array();
        for (std::size_t i = 0; i < queries.size(); ++i)
            answered.push_back(query_json(r, queries[i], answers[i]));
        o["queries"] = std::move(answered);
        out << json_text(o) << "\n";
    } else {
        out << r.file << " (lengths in " << r.length_unit_name << ")\n";
        import_diagnostics_text(r, out);
        for (std::size_t i = 0; i < queries.size(); ++i)
            query_text(r, queries[i], answers[i], out);
    }
    return rc;
}

}  // namespace brepscope::cli
