// Where to cut a sector: the wedge of a pattern instance, a start whose half-planes cross
// only faces the cut handles, and the plan that picks the order and the pattern from a
// solid's symmetry.

#include <algorithm>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "brepscope/analysis/sector.hpp"
#include "brepscope/kernel/topology/queries.hpp"

#include "sector_internal.hpp"

namespace brepscope::analysis {

using topology::EdgeId;
using topology::FaceId;
using topology::Model;
using topology::ShellId;
using topology::SolidId;
using topology::VertexId;

using namespace sector;

Wedge pattern_wedge(const Pattern& pattern, std::size_t instance) {
    const double gap = std::max(0.0, pattern.step - pattern.extent.span);
    const double start = pattern.extent.start + static_cast<double>(instance) * pattern.step;
    return {wrap(start - 0.5 * gap), pattern.step};
}

std::optional<double> clear_cut_start(const Model& model, SolidId solid, const Axis& axis,
                                      double preferred, double span, double window,
                                      const Tolerance& tol, SectorProblem* why) {
    const AxisFrame frame = AxisFrame::about(axis);
    struct Blocked {
        double lo, hi;  // offsets from `preferred`
        FaceId face;    // invalid: a vertex
    };
    std::vector<Blocked> blocked;
    const double half = 0.5 * window;
    // An arc [a, a + s] of the circle, seen from both half-planes, as offsets in the window.
    auto block = [&](double a, double s, FaceId f) {
        for (const double shift : {0.0, -span}) {
            const double lo = wrap_pm(a + shift - preferred);
            for (const double k : {-kTwoPi, 0.0, kTwoPi}) {
                const double l = lo + k, hgh = lo + k + s;
                if (hgh >= -half && l <= half)
                    blocked.push_back({l, hgh, f});
            }
        }
    };
    std::vector<char> seen(model.vertex_capacity(), 0);
    for (const ShellId sh : topology::solid_shells(model, solid)) {
        for (const FaceId f : topology::shell_faces(model, sh)) {
            if (!cuttable_surface(model.face_surface(f), frame.axis, tol)) {
                const FaceId one[] = {f};
                const AngularArc arc = angular_extent(model, one, frame, tol);
                const double m = std::max(tol.angular(), 1e-3 * arc.span);
                block(arc.start - m, arc.span + 2.0 * m, f);
            }
            for (const EdgeId e : topology::face_edges(model, f)) {
                for (const VertexId v : {model.edge(e).start, model.edge(e).end}) {
                    if (seen[v.index()])
                        continue;
                    seen[v.index()] = 1;
                    const Point3& p = model.vertex(v).point;
                    const double r = frame.radius(p);
                    if (tol.is_zero(r))
                        continue;
                    // Ten linear tolerances clear of it at its radius, at least the angular one.
                    const double m = std::max(tol.angular(), 10.0 * tol.linear() / r);
                    block(frame.polar_angle(p) - m, 2.0 * m, FaceId());
                }
            }
        }
    }
    std::sort(blocked.begin(), blocked.end(),
              [](const Blocked& a, const Blocked& b) { return a.lo < b.lo; });
    // The clear intervals of [-half, half].
    std::vector<std::pair<double, double>> clear;
    double at = -half;
    for (const Blocked& b : blocked) {
        if (b.lo > at)
            clear.push_back({at, std::min(b.lo, half)});
        at = std::max(at, b.hi);
    }
    if (at < half)
        clear.push_back({at, half});
    const double keep = 0.01 * window;
    for (const auto& [lo, hi] : clear)
        if (lo + keep <= 0.0 && 0.0 <= hi - keep)
            return wrap(preferred);
    std::optional<std::pair<double, double>> widest;
    for (const auto& c : clear)
        if (c.second > c.first && (!widest || c.second - c.first > widest->second - widest->first))
            widest = c;
    if (widest)
        return wrap(preferred + 0.5 * (widest->first + widest->second));
    if (why) {
        why->reason =
            "every half-plane near the cut crosses a face whose surface the cut "
            "cannot follow (not a plane normal to the axis, nor a cylinder, cone, "
            "sphere or torus about it)";
        for (const Blocked& b : blocked)
            if (b.face.valid())
                why->faces.push_back(b.face);
        std::sort(why->faces.begin(), why->faces.end());
        why->faces.erase(std::unique(why->faces.begin(), why->faces.end()), why->faces.end());
    }
    return std::nullopt;
}

SectorResult pattern_sector(const Model& model, SolidId solid, const Axis& axis,
                            const Pattern& pattern, std::size_t instance, const Tolerance& tol) {
    if (!pattern.full_circle || pattern.n < 2)
        return {std::nullopt, {"only a full-circle pattern repeats one sector all round", {}}};
    const Wedge w = pattern_wedge(pattern, instance % pattern.n);
    const double gap = pattern.step - pattern.extent.span;
    const double window = gap > tol.angular() ? gap : pattern.step;
    SectorProblem why;
    const auto start = clear_cut_start(model, solid, axis, w.start, w.span, window, tol, &why);
    if (!start)
        return {std::nullopt, why};
    return cut_sector(model, solid, axis, {*start, w.span}, tol);
}

std::optional<std::string> repeat_breaker(const SolidSymmetry& symmetry, std::size_t order) {
    std::size_t features = 0;
    for (const FaceSymmetry& f : symmetry.faces)
        if (!f.group && f.face_class == FaceClass::non_axisymmetric)
            ++features;
    if (features)
        return std::to_string(features) + (features == 1 ? " face is" : " faces are") +
               " in no cyclic group and not axisymmetric";
    for (std::size_t g = 0; g < symmetry.groups.size(); ++g) {
        const CyclicGroup& grp = symmetry.groups[g];
        if (!grp.full_circle)
            return "group " + std::to_string(g) + " is not a full circle (" +
                   std::to_string(grp.n) + " copies)";
        if (order == 0 || grp.n % order != 0)
            return "group " + std::to_string(g) + " has " + std::to_string(grp.n) +
                   " copies, not a multiple of " + std::to_string(order);
    }
    return std::nullopt;
}

std::optional<SectorPlan> plan_sector(const SolidSymmetry& symmetry,
                                      std::optional<std::size_t> pattern, SectorProblem* why) {
    auto fail = [&](std::string reason) -> std::optional<SectorPlan> {
        if (why)
            *why = {std::move(reason), {}};
        return std::nullopt;
    };
    auto window_of = [](const Pattern& p) {
        const double gap = p.step - p.extent.span;
        return gap > 0.0 ? gap : p.step;
    };
    SectorPlan plan;
    if (pattern) {
        if (*pattern >= symmetry.patterns.size())
            return fail("there is no pattern " + std::to_string(*pattern) + " (the solid has " +
                        std::to_string(symmetry.patterns.size()) + ")");
        const Pattern& p = symmetry.patterns[*pattern];
        if (!p.full_circle || p.n < 2)
            return fail("pattern " + std::to_string(*pattern) +
                        " is not a full circle: no sector repeats it all round");
        plan.order = p.n;
        plan.pattern = pattern;
        plan.preferred = pattern_wedge(p, 0);
        plan.window = window_of(p);
        plan.not_repeating = repeat_breaker(symmetry, p.n);
        for (const FaceSymmetry& f : symmetry.faces)
            if (!f.group && f.face_class == FaceClass::non_axisymmetric)
                plan.features.push_back(f.face);
        return plan;
    }
    std::size_t order = 0;
    for (const CyclicGroup& g : symmetry.groups)
        if (g.full_circle)
            order = std::gcd(order, g.n);
    if (order == 0)
        return fail("no cyclic group is a full circle: nothing repeats all round the axis");
    if (order < 2)
        return fail(
            "the groups' orders share no rotation but the full turn (gcd 1): no "
            "common sector");
    plan.order = order;
    plan.preferred = {0.0, kTwoPi / static_cast<double>(order)};
    plan.window = plan.preferred.span;
    for (std::size_t k = 0; k < symmetry.patterns.size(); ++k) {
        const Pattern& p = symmetry.patterns[k];
        if (!p.full_circle || p.n % order != 0)
            continue;
        if (plan.pattern && symmetry.patterns[*plan.pattern].n <= p.n)
            continue;
        plan.pattern = k;
        plan.preferred.start = pattern_wedge(p, 0).start;
        plan.window = std::min(window_of(p), plan.preferred.span);
    }
    plan.not_repeating = repeat_breaker(symmetry, order);
    for (const FaceSymmetry& f : symmetry.faces)
        if (!f.group && f.face_class == FaceClass::non_axisymmetric)
            plan.features.push_back(f.face);
    if (plan.not_repeating && plan.pattern) {
        for (const Interaction& in : symmetry.interactions) {
            if (in.kind != Interaction::Kind::non_axisymmetric_feature)
                continue;
            for (const Interaction::SectorsOutside& o : in.outside) {
                if (o.pattern == *plan.pattern && !o.starts.empty() &&
                    symmetry.patterns[o.pattern].n == order) {
                    plan.preferred.start = o.starts.front();
                    plan.outside_feature = true;
                    return plan;
                }
            }
        }
    }
    return plan;
}

SectorResult cut_planned_sector(const Model& model, SolidId solid, const Axis& axis,
                                const SectorPlan& plan, const Tolerance& tol) {
    SectorProblem why;
    const auto start = clear_cut_start(model, solid, axis, plan.preferred.start,
                                       plan.preferred.span, plan.window, tol, &why);
    if (!start)
        return {std::nullopt, why};
    return cut_sector(model, solid, axis, {*start, plan.preferred.span}, tol);
}

}  // namespace brepscope::analysis
