#include "brepscope/analysis/symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>

#include "brepscope/analysis/measures/mass_properties.hpp"
#include "brepscope/kernel/topology/queries.hpp"

#include "axis_frame.hpp"
#include "axis_proposal.hpp"
#include "cyclic_faces.hpp"
#include "pattern.hpp"
#include "rotation_match.hpp"
#include "session/solid_faces.hpp"

namespace brepscope::analysis {

using topology::FaceId;
using topology::Model;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr std::size_t kNoGroup = static_cast<std::size_t>(-1);

// face_area() sizes its tessellation from the whole model on every call (O(model) per
// face); fixing the chordal deviation once from the vertices' box keeps n faces O(n).
measures::MassOptions area_options(const Model& m) {
    Eigen::AlignedBox3d box;
    for (const auto v : m.vertices())
        box.extend(m.vertex(v).point);
    measures::MassOptions o;
    const double size = box.isEmpty() ? 0.0 : box.diagonal().norm();
    if (size > 0.0)
        o.tessellation.chordal_deviation = o.relative_chordal_deviation * size;
    // The flux accuracy's scale, also resolved once (the adaptive test reads it per face).
    o.model_size = measures::model_size(m);
    return o;
}

std::optional<double> measured_area(const Model& m, FaceId f, const Tolerance& tol,
                                    const measures::MassOptions& options) {
    try {
        return measures::face_area(m, f, tol, options);
    } catch (const std::exception&) {
        // A face whose domain cannot be built counts as unmeasured, not as a failure.
        return std::nullopt;
    }
}

// Pairs faces within signature buckets: sorted by (key, largest distance from the axis),
// each face is compared only with the faces after it whose distance is within the linear
// tolerance, and each matched face leaves the pool, so a group of n costs n − 1 tests.
std::vector<CyclicGroup> pair_faces(const std::vector<FaceId>& candidates, CyclicMatcher& matcher,
                                    const Tolerance& tol) {
    std::vector<FaceId> order = candidates;
    std::stable_sort(order.begin(), order.end(), [&](FaceId a, FaceId b) {
        const FaceSignature& sa = matcher.signature(a);
        const FaceSignature& sb = matcher.signature(b);
        if (sa.key != sb.key)
            return sa.key < sb.key;
        if (sa.r_max != sb.r_max)
            return sa.r_max < sb.r_max;
        return a < b;
    });
    std::vector<bool> taken(order.size(), false);
    std::vector<CyclicGroup> groups;
    for (std::size_t i = 0; i < order.size(); ++i) {
        if (taken[i])
            continue;
        const FaceSignature& si = matcher.signature(order[i]);
        std::vector<std::pair<double, FaceId>> members{{0.0, order[i]}};
        for (std::size_t j = i + 1; j < order.size(); ++j) {
            const FaceSignature& sj = matcher.signature(order[j]);
            if (sj.key != si.key || sj.r_max - si.r_max > tol.linear())
                break;
            if (taken[j] || !matcher.same_signature(order[i], order[j]))
                continue;
            const std::vector<double> angles = matcher.rotations(order[i], order[j]);
            if (angles.empty())
                continue;
            taken[j] = true;
            members.emplace_back(angles.front(), order[j]);
        }
        if (members.size() >= 2)
            groups.push_back(make_group(std::move(members), angle_tolerance_at(tol, si.r_max)));
    }
    return groups;
}

}  // namespace

std::string_view to_string(Interaction::Kind kind) {
    switch (kind) {
        case Interaction::Kind::mixed_orders:
            return "mixed_orders";
        case Interaction::Kind::broken_pattern:
            return "broken_pattern";
        case Interaction::Kind::non_axisymmetric_feature:
            return "non_axisymmetric_feature";
    }
    return "unknown";
}

namespace {

// The solid's total area and the fraction of it in each face class.
void area_fractions(SolidSymmetry& out) {
    double sums[4] = {0, 0, 0, 0};
    out.total_area = 0.0;
    for (const FaceSymmetry& fs : out.faces) {
        sums[static_cast<int>(fs.face_class)] += fs.area;
        out.total_area += fs.area;
    }
    out.area_fraction = {};
    if (out.total_area > 0.0) {
        out.area_fraction.axisymmetric = sums[0] / out.total_area;
        out.area_fraction.pseudo_axisymmetric = sums[1] / out.total_area;
        out.area_fraction.cyclic = sums[2] / out.total_area;
        out.area_fraction.non_axisymmetric = sums[3] / out.total_area;
    }
}

// A proposed axis that carries too little of the area (kDominantAxisFraction): no solid
// keeps groups about it.
void check_dominant(ModelSymmetry& out) {
    double total = 0.0, symmetric = 0.0;
    for (const SolidSymmetry& s : out.solids) {
        total += s.total_area;
        symmetric += s.total_area * (1.0 - s.area_fraction.non_axisymmetric);
    }
    if (!(total > 0.0))
        return;
    out.symmetric_fraction = symmetric / total;
    if (out.symmetric_fraction >= kDominantAxisFraction)
        return;
    out.dominant = false;
    for (SolidSymmetry& s : out.solids) {
        s.groups.clear();
        s.patterns.clear();
        s.interactions.clear();
        for (FaceSymmetry& f : s.faces) {
            if (f.face_class == FaceClass::cyclic)
                f.face_class = FaceClass::non_axisymmetric;
            f.group.reset();
        }
        area_fractions(s);
    }
}

// Whether angle lies inside the arc by more than the tolerance at both ends.
bool strictly_inside(const AngularArc& arc, double angle, const Tolerance& tol) {
    double d = std::fmod(angle - arc.start, kTwoPi);
    if (d < 0.0)
        d += kTwoPi;
    return d > tol.angular() && d < arc.span - tol.angular();
}

// Whether two arcs share more than a boundary.
bool arcs_overlap(const AngularArc& a, const AngularArc& b, const Tolerance& tol) {
    return strictly_inside(a, b.start, tol) || strictly_inside(b, a.start, tol) ||
           (tol.same_angle_mod_2pi(a.start, b.start) && a.span > tol.angular() &&
            b.span > tol.angular());
}

// Non-axisymmetric features: each connected set of the faces in no group and not
// axisymmetric, on a part with a full-circle group for it to interrupt. Its span, the groups
// it interrupts, and per full-circle pattern the sectors between consecutive cut
// half-planes wholly outside the span (the paper's Figure 12 b/c). A face on an
// axisymmetric surface that is not axisymmetric only because a feature meets it (a bore
// with a keyway) goes all round the axis: it is named with the feature it touches but
// neither joins features nor widens their span, or every keyway would span the full turn.
void add_features(const Model& view, const std::vector<CyclicGroup>& groups,
                  const std::vector<Pattern>& patterns, const std::vector<FaceId>& loose,
                  const AxisFrame& frame, const Tolerance& tol,
                  std::vector<Interaction>& interactions) {
    std::vector<std::size_t> full;
    for (std::size_t gi = 0; gi < groups.size(); ++gi)
        if (groups[gi].full_circle && !groups[gi].self_symmetric)
            full.push_back(gi);
    if (full.empty() || loose.empty())
        return;
    std::vector<FaceId> features, carriers;
    for (const FaceId f : loose)
        (is_axisymmetric(view.face_surface(f), frame.axis, tol) ? carriers : features).push_back(f);
    if (features.empty())
        std::swap(features, carriers);
    std::vector<char> is_feature(view.face_capacity(), 0), is_carrier(view.face_capacity(), 0),
        seen(view.face_capacity(), 0);
    for (const FaceId f : features)
        is_feature[f.index()] = 1;
    for (const FaceId f : carriers)
        is_carrier[f.index()] = 1;
    for (const FaceId root : features) {  // in face order: components come in order
        if (seen[root.index()])
            continue;
        std::vector<FaceId> component{root};
        seen[root.index()] = 1;
        for (std::size_t k = 0; k < component.size(); ++k)
            for (const FaceId nb : topology::adjacent_faces(view, component[k]))
                if (is_feature[nb.index()] && !seen[nb.index()]) {
                    seen[nb.index()] = 1;
                    component.push_back(nb);
                }
        std::sort(component.begin(), component.end());
        Interaction in;
        in.kind = Interaction::Kind::non_axisymmetric_feature;
        in.groups = full;
        in.extent = angular_extent(view, component, frame, tol);
        std::vector<FaceId> named = component;
        for (const FaceId f : component)
            for (const FaceId nb : topology::adjacent_faces(view, f))
                if (is_carrier[nb.index()])
                    named.push_back(nb);
        std::sort(named.begin(), named.end());
        named.erase(std::unique(named.begin(), named.end()), named.end());
        in.faces = std::move(named);
        for (std::size_t pi = 0; pi < patterns.size(); ++pi) {
            const Pattern& p = patterns[pi];
            if (!p.full_circle || p.cut_angles.size() < 2)
                continue;
            Interaction::SectorsOutside fit;
            fit.pattern = pi;
            for (std::size_t k = 0; k < p.cut_angles.size(); ++k) {
                const double next = p.cut_angles[(k + 1) % p.cut_angles.size()];
                double span = std::fmod(next - p.cut_angles[k], kTwoPi);
                if (span <= 0.0)
                    span += kTwoPi;
                if (!arcs_overlap({p.cut_angles[k], span}, in.extent, tol))
                    fit.starts.push_back(p.cut_angles[k]);
            }
            in.outside.push_back(std::move(fit));
        }
        interactions.push_back(std::move(in));
    }
}

}  // namespace

SolidSymmetry analyze_solid_symmetry(const Model& view, topology::SolidId solid, const Axis& axis,
                                     const Tolerance& tol, std::span<const double> face_areas) {
    return analyze_solid_symmetry(view, solid, axis, tol, face_areas,
                                  measures::FaceSides(view, tol));
}

SolidSymmetry analyze_solid_symmetry(const Model& view, topology::SolidId solid, const Axis& axis,
                                     const Tolerance& tol, std::span<const double> face_areas,
                                     const measures::FaceSides& sides) {
    SolidSymmetry out;
    const Axis unit_axis{axis.origin, axis.direction.normalized()};
    const AxisFrame frame = AxisFrame::about(unit_axis);
    const std::vector<FaceId> faces = solid_faces(view, solid);
    std::vector<std::size_t> slot(view.face_capacity(), kNoGroup);
    std::vector<FaceId> candidates;
    std::optional<measures::MassOptions> options;
    for (const FaceId f : faces) {
        FaceSymmetry fs;
        fs.face = f;
        fs.face_class = axisymmetric_class(view, f, unit_axis, tol);
        if (f.index() < face_areas.size()) {
            if (std::isfinite(face_areas[f.index()]))
                fs.area = face_areas[f.index()];
            else
                out.unmeasured_faces.push_back(f);
        } else if (const auto a = measured_area(
                       view, f, tol, options ? *options : *(options = area_options(view)))) {
            fs.area = *a;
        } else {
            out.unmeasured_faces.push_back(f);
        }
        if (fs.face_class == FaceClass::non_axisymmetric)
            candidates.push_back(f);
        slot[f.index()] = out.faces.size();
        out.faces.push_back(fs);
    }

    // Groups of faces equivalent by rotation, then self-symmetric faces among the rest.
    CyclicMatcher matcher(view, unit_axis, tol, sides);
    std::vector<CyclicGroup> groups = pair_faces(candidates, matcher, tol);
    std::vector<bool> grouped(view.face_capacity(), false);
    for (const CyclicGroup& g : groups) {
        for (const FaceId f : g.faces)
            grouped[f.index()] = true;
    }
    for (const FaceId f : candidates) {
        if (grouped[f.index()])
            continue;
        if (const auto step = matcher.self_rotation(f)) {
            CyclicGroup g;
            g.faces = {f};
            g.angles = {0.0};
            g.step = *step;
            g.n = g.order = static_cast<std::size_t>(std::lround(kTwoPi / *step));
            g.full_circle = g.regular = g.self_symmetric = true;
            g.angle_tolerance = angle_tolerance_at(tol, matcher.signature(f).r_max).angular();
            groups.push_back(std::move(g));
        }
    }
    std::stable_sort(groups.begin(), groups.end(), [](const CyclicGroup& a, const CyclicGroup& b) {
        return *std::min_element(a.faces.begin(), a.faces.end()) <
               *std::min_element(b.faces.begin(), b.faces.end());
    });
    std::vector<std::size_t> group_of(view.face_capacity(), kNoGroup);
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
        for (const FaceId f : groups[gi].faces) {
            group_of[f.index()] = gi;
            FaceSymmetry& fs = out.faces[slot[f.index()]];
            fs.face_class = FaceClass::cyclic;
            fs.group = gi;
        }
    }
    out.patterns = find_patterns(view, groups, frame, tol);

    // Interactions. Several orders: where groups of different rotation orders meet. A
    // regular partial arc (copies broken away, the paper's Figure 5) keeps the order of its
    // step, 2π/step, not its count: 5 of 6 copies is still order 6.
    auto order_of = [](const CyclicGroup& g) {
        return g.regular && !g.self_symmetric && !g.full_circle
                   ? static_cast<std::size_t>(std::lround(kTwoPi / g.step))
                   : g.n;
    };
    std::vector<std::size_t> orders;
    for (const CyclicGroup& g : groups)
        orders.push_back(order_of(g));
    std::sort(orders.begin(), orders.end());
    orders.erase(std::unique(orders.begin(), orders.end()), orders.end());
    if (orders.size() > 1) {
        Interaction in;
        in.kind = Interaction::Kind::mixed_orders;
        in.orders = orders;
        in.common_covers_all = true;
        for (std::size_t gi = 0; gi < groups.size(); ++gi) {
            in.groups.push_back(gi);
            if (groups[gi].full_circle)
                in.common_order = std::gcd(in.common_order, groups[gi].n);
            else
                in.common_covers_all = false;
        }
        for (const FaceId f : faces) {
            std::vector<std::size_t> seen;
            if (group_of[f.index()] != kNoGroup)
                seen.push_back(order_of(groups[group_of[f.index()]]));
            for (const FaceId nb : topology::adjacent_faces(view, f)) {
                if (group_of[nb.index()] != kNoGroup)
                    seen.push_back(order_of(groups[group_of[nb.index()]]));
            }
            std::sort(seen.begin(), seen.end());
            seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
            if (seen.size() > 1)
                in.faces.push_back(f);
        }
        out.interactions.push_back(std::move(in));
    }
    // Broken patterns: non-axisymmetric faces touching a group, or standing where a
    // partial arc's missing repetitions would be; irregular spacing breaks it too.
    std::vector<FaceId> loose;  // non-axisymmetric faces in no group
    for (const FaceSymmetry& fs : out.faces) {
        if (fs.face_class == FaceClass::non_axisymmetric)
            loose.push_back(fs.face);
    }
    std::vector<std::optional<AngularArc>> loose_extent(view.face_capacity());
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
        const CyclicGroup& g = groups[gi];
        if (g.self_symmetric)
            continue;
        std::vector<FaceId> breakers;
        for (const FaceId f : g.faces) {
            for (const FaceId nb : topology::adjacent_faces(view, f)) {
                if (out.faces[slot[nb.index()]].face_class == FaceClass::non_axisymmetric)
                    breakers.push_back(nb);
            }
        }
        const bool missing = !g.missing.empty();
        if (missing) {
            const Tolerance at = tol.with_angular(g.angle_tolerance);
            const FaceId root = g.faces.front();
            const AngularArc ra = angular_extent(view, std::span(&root, 1), frame, tol);
            for (const double turn : g.missing) {
                // Where a missing repetition would stand: the first face's arc turned.
                const AngularArc expected{std::fmod(ra.start + turn, kTwoPi), ra.span};
                for (const FaceId f : loose) {
                    auto& ext = loose_extent[f.index()];
                    if (!ext)
                        ext = angular_extent(view, std::span(&f, 1), frame, tol);
                    if (arc_contains(*ext, expected.start, at) ||
                        arc_contains(expected, ext->start, at))
                        breakers.push_back(f);
                }
            }
        }
        std::sort(breakers.begin(), breakers.end());
        breakers.erase(std::unique(breakers.begin(), breakers.end()), breakers.end());
        if (!breakers.empty() || missing || !g.regular) {
            Interaction in;
            in.kind = Interaction::Kind::broken_pattern;
            in.groups = {gi};
            in.faces = std::move(breakers);
            out.interactions.push_back(std::move(in));
        }
    }

    add_features(view, groups, out.patterns, loose, frame, tol, out.interactions);

    area_fractions(out);
    out.groups = std::move(groups);
    return out;
}

std::vector<double> original_face_areas(const Model& model,
                                        std::span<const topology::SolidId> solids,
                                        const Tolerance& tol) {
    std::vector<double> out(model.face_capacity(), std::numeric_limits<double>::quiet_NaN());
    measures::MassOptions options;
    options.model_size = measures::model_size(model);
    std::vector<topology::SolidId> done;
    for (const topology::SolidId s : solids) {
        if (!model.contains(s) || std::find(done.begin(), done.end(), s) != done.end())
            continue;
        done.push_back(s);
        try {
            for (const measures::FaceIntegrals& fi :
                 measures::solid_mass_table(model, s, tol, options).faces) {
                if (fi.ok())
                    out[fi.face.index()] = fi.area;
            }
        } catch (const std::exception&) {
            // A face whose domain cannot be built throws: measure the faces one by one, so
            // only it counts as unmeasured.
            for (const FaceId f : solid_faces(model, s))
                out[f.index()] = measured_area(model, f, tol, options)
                                     .value_or(std::numeric_limits<double>::quiet_NaN());
        }
    }
    return out;
}

std::vector<double> original_face_areas(const measures::FaceMeasures& measures,
                                        std::span<const topology::SolidId> solids) {
    const Model& model = measures.model();
    std::vector<double> out(model.face_capacity(), std::numeric_limits<double>::quiet_NaN());
    for (const topology::SolidId s : solids) {
        if (!model.contains(s))
            continue;
        for (const FaceId f : solid_faces(model, s))
            out[f.index()] = measures.area(f).value_or(std::numeric_limits<double>::quiet_NaN());
    }
    return out;
}

ModelSymmetry analyze_symmetry(const Model& model, std::span<const PlacedSolid> solids,
                               const SymmetryOptions& options, const Tolerance& tol) {
    ModelSymmetry out;
    std::optional<PartAnalysis> built;
    const PartAnalysis& part = options.part != nullptr ? *options.part : built.emplace(model, tol);
    out.view = part.maximal_view();
    const Model& v = out.view->model;
    std::vector<double> own;
    std::span<const double> original = options.face_areas;
    if (original.empty()) {
        std::vector<topology::SolidId> defs;
        for (const PlacedSolid& ps : solids)
            defs.push_back(ps.solid);
        own = original_face_areas(part.measures(), defs);
        original = own;
    }
    // NaN marks a face not measured (yet, or at all).
    std::vector<double> areas(v.face_capacity(), std::numeric_limits<double>::quiet_NaN());
    std::vector<bool> measured(v.face_capacity(), false);
    for (const PlacedSolid& ps : solids) {
        topology::SolidId vs;
        for (const FaceId f : solid_faces(model, ps.solid)) {
            const FaceId vf = out.view->face_map.at(f.index());
            if (vf.valid()) {
                vs = v.shell(v.face(vf).shell).solid;
                break;
            }
        }
        out.view_solids.push_back(vs);
        if (!vs.valid())
            continue;
        for (const FaceId f : solid_faces(v, vs)) {
            if (measured[f.index()])
                continue;
            measured[f.index()] = true;
            // The sum over the original faces (NaN if one is unmeasured or unknown).
            double sum = 0.0;
            for (const FaceId o : out.view->face_origins.at(f.index()))
                sum += o.index() < original.size() ? original[o.index()]
                                                   : std::numeric_limits<double>::quiet_NaN();
            areas[f.index()] = sum;
        }
    }
    if (options.axis) {
        out.axis = {options.axis->origin, options.axis->direction.normalized()};
    } else {
        out.axis_proposed = true;
        std::vector<AxisVoter> voters;
        for (std::size_t i = 0; i < solids.size(); ++i) {
            if (!out.view_solids[i].valid())
                continue;
            for (const FaceId f : solid_faces(v, out.view_solids[i]))
                voters.push_back({&v, f, solids[i].placement,
                                  std::isfinite(areas[f.index()]) ? areas[f.index()] : 0.0});
        }
        out.candidates = propose_axes(voters, tol);
        out.axis = out.candidates.empty() ? Axis{} : out.candidates.front().axis;
    }
    // One reading of the view's face sides for every placed solid (an instanced solid is
    // analysed once per placement), shared with the complexity.
    const measures::FaceSides& sides = part.sides(TopologyView::maximal);
    for (std::size_t i = 0; i < solids.size(); ++i) {
        if (!out.view_solids[i].valid()) {
            out.solids.emplace_back();
            continue;
        }
        const Axis local = out.axis.transformed(solids[i].placement.inverse());
        out.solids.push_back(
            analyze_solid_symmetry(v, out.view_solids[i], local, tol, areas, sides));
    }
    if (out.axis_proposed)
        check_dominant(out);
    return out;
}

}  // namespace brepscope::analysis
