#include "pattern.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "brepscope/kernel/topology/queries.hpp"

#include "axis_frame.hpp"

namespace brepscope::analysis {

using topology::EdgeId;
using topology::FaceId;
using topology::Model;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr std::size_t kNoGroup = static_cast<std::size_t>(-1);

double wrap(double a) {
    a = std::fmod(a, kTwoPi);
    if (a < 0.0)
        a += kTwoPi;
    return a >= kTwoPi ? a - kTwoPi : a;
}

struct UnionFind {
    std::vector<std::size_t> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    std::size_t find(std::size_t x) {
        while (parent[x] != x)
            x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(std::size_t a, std::size_t b) {
        a = find(a);
        b = find(b);
        if (a != b)
            parent[std::max(a, b)] = std::min(a, b);
    }
};

// Edges of `f` (seams excluded) shared with another face satisfying `other`, counted once
// per edge and neighbour.
template <class Pred>
std::size_t shared_edges_with(const Model& m, FaceId f, Pred other) {
    std::size_t count = 0;
    for (const EdgeId e : topology::face_edges(m, f)) {
        if (topology::is_seam(m, e))
            continue;
        for (const FaceId g : topology::edge_faces(m, e)) {
            if (g != f && other(g))
                ++count;
        }
    }
    return count;
}

// The fewest positions N (m <= N <= kMaxLatticeOrder, step 2π/N no smaller than the smallest
// gap) of a circle on which every member stands, each at its own position (filled in
// `position`, by member); 0 when there is none. The circle may be turned by a common
// phase: each angle is known to the tolerance, the first member's included, so members
// fit when the spread of their offsets from the nearest positions is at most twice it.
std::size_t lattice_order(const std::vector<std::pair<double, FaceId>>& members, double smallest,
                          const Tolerance& at, std::vector<std::size_t>& position) {
    const std::size_t m = members.size();
    const double widest = std::floor(kTwoPi / std::max(smallest - 2.0 * at.angular(), 0.0));
    const std::size_t last = std::isfinite(widest) && widest < static_cast<double>(kMaxLatticeOrder)
                                 ? static_cast<std::size_t>(widest)
                                 : kMaxLatticeOrder;
    std::vector<bool> taken;
    for (std::size_t order = std::max<std::size_t>(m, 2); order <= last; ++order) {
        const double step = kTwoPi / static_cast<double>(order);
        taken.assign(order, false);
        position.assign(m, 0);
        double lo = 0.0, hi = 0.0;
        bool fits = true;
        for (std::size_t i = 0; i < m && fits; ++i) {
            const double k = std::round(members[i].first / step);
            const std::size_t q = static_cast<std::size_t>(k) % order;
            const double offset = members[i].first - k * step;
            lo = std::min(lo, offset);
            hi = std::max(hi, offset);
            fits = at.same_angle(0.5 * (hi - lo), 0.0) && !taken[q];
            if (fits) {
                taken[q] = true;
                position[i] = q;
            }
        }
        if (fits)
            return order;
    }
    return 0;
}

}  // namespace

CyclicGroup make_group(std::vector<std::pair<double, FaceId>> members, const Tolerance& at) {
    CyclicGroup g;
    std::sort(members.begin(), members.end());
    const std::size_t m = members.size();
    g.n = m;
    g.angle_tolerance = at.angular();
    if (m == 0)
        return g;
    std::vector<double> gaps(m);
    for (std::size_t i = 0; i < m; ++i) {
        gaps[i] = i + 1 < m ? members[i + 1].first - members[i].first
                            : kTwoPi - members[i].first + members[0].first;
    }
    std::size_t root = 0;
    const double even = kTwoPi / static_cast<double>(m);
    const bool evenly_spaced = m >= 2 && std::all_of(gaps.begin(), gaps.end(), [&](double x) {
                                   return at.same_angle(x, even);
                               });
    const double smallest = *std::min_element(gaps.begin(), gaps.end());
    std::vector<std::size_t> position;
    // Fitted to a circle of positions only when the gaps are not all even already.
    const std::size_t order =
        m >= 2 && !evenly_spaced ? lattice_order(members, smallest, at, position) : 0;
    if (evenly_spaced || (m >= 2 && order == m)) {
        // Every position taken (the spacing uneven, if at all, within the angles' tolerance):
        // a full circle, rooted at the lowest face id.
        g.full_circle = g.regular = true;
        g.step = even;
        g.order = m;
        for (std::size_t i = 1; i < m; ++i) {
            if (members[i].second < members[root].second)
                root = i;
        }
    } else if (m >= 2) {
        if (order) {
            // The faces stand on `order` positions: start after the longest run of empty
            // ones; one run of them makes a regular arc, more a circle with gaps.
            g.order = order;
            g.step = kTwoPi / static_cast<double>(order);
            std::vector<std::size_t> member_at(order, m);
            for (std::size_t i = 0; i < m; ++i)
                member_at[position[i]] = i;
            std::size_t runs = 0, longest = 0, after_longest = 0;
            for (std::size_t i = 0; i < m; ++i) {
                // The empty run just before member i's position (members are in angle order).
                const std::size_t prev = position[(i + m - 1) % m];
                const std::size_t empty = (position[i] + order - prev - 1) % order;
                if (empty == 0)
                    continue;
                ++runs;
                if (empty > longest) {
                    longest = empty;
                    after_longest = i;
                }
            }
            root = after_longest;
            g.regular = runs == 1;
            for (std::size_t q = 1; q < order; ++q) {
                if (member_at[(position[root] + q) % order] == m)
                    g.missing.push_back(static_cast<double>(q) * g.step);
            }
        } else {
            // Start after the largest gap; equal spacing elsewhere makes a regular arc.
            const std::size_t largest =
                static_cast<std::size_t>(std::max_element(gaps.begin(), gaps.end()) - gaps.begin());
            root = (largest + 1) % m;
            std::vector<double> others;
            for (std::size_t i = 0; i < m; ++i) {
                if (i != largest)
                    others.push_back(gaps[i]);
            }
            g.regular = std::all_of(others.begin(), others.end(),
                                    [&](double x) { return at.same_angle(x, others.front()); });
            g.step = g.regular ? others.front() : smallest;
        }
    }
    for (std::size_t k = 0; k < m; ++k) {
        const auto& [angle, face] = members[(root + k) % m];
        g.faces.push_back(face);
        g.angles.push_back(k == 0 ? 0.0 : wrap(angle - members[root].first));
    }
    return g;
}

std::vector<Pattern> find_patterns(const Model& model, std::span<const CyclicGroup> groups,
                                   const AxisFrame& frame, const Tolerance& tol) {
    std::vector<Pattern> out;
    std::vector<std::size_t> group_of(model.face_capacity(), kNoGroup);
    std::vector<std::size_t> index_in_group(model.face_capacity(), 0);
    std::vector<std::size_t> eligible;
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
        const CyclicGroup& g = groups[gi];
        if (g.self_symmetric || !g.regular || g.faces.size() < 2)
            continue;
        eligible.push_back(gi);
        for (std::size_t k = 0; k < g.faces.size(); ++k) {
            group_of[g.faces[k].index()] = gi;
            index_in_group[g.faces[k].index()] = k;
        }
    }
    // GroupSameNumberOfRepetition: classes of equal (n, full circle, step), then the
    // groups of a class connected through shared edges.
    std::stable_sort(eligible.begin(), eligible.end(), [&](std::size_t a, std::size_t b) {
        const CyclicGroup &ga = groups[a], &gb = groups[b];
        if (ga.n != gb.n)
            return ga.n < gb.n;
        if (ga.full_circle != gb.full_circle)
            return ga.full_circle;
        return ga.step < gb.step;
    });
    UnionFind uf(groups.size());
    std::vector<std::size_t> klass(groups.size(), kNoGroup);
    for (std::size_t i = 0; i < eligible.size(); ++i) {
        const CyclicGroup& g = groups[eligible[i]];
        const std::size_t prev = i ? eligible[i - 1] : kNoGroup;
        const bool same =
            prev != kNoGroup && groups[prev].n == g.n &&
            groups[prev].full_circle == g.full_circle &&
            tol.with_angular(std::max(groups[prev].angle_tolerance, g.angle_tolerance))
                .same_angle(groups[prev].step, g.step);
        klass[eligible[i]] = same ? klass[prev] : eligible[i];
    }
    for (const std::size_t gi : eligible) {
        for (const FaceId f : groups[gi].faces) {
            for (const FaceId nb : topology::adjacent_faces(model, f)) {
                const std::size_t gj = group_of[nb.index()];
                if (gj != kNoGroup && gj != gi && klass[gj] == klass[gi])
                    uf.unite(gi, gj);
            }
        }
    }
    std::vector<std::vector<std::size_t>> components;
    std::vector<std::size_t> component_of(groups.size(), kNoGroup);
    std::vector<std::size_t> sorted = eligible;
    std::sort(sorted.begin(), sorted.end());
    for (const std::size_t gi : sorted) {
        const std::size_t root = uf.find(gi);
        if (component_of[root] == kNoGroup) {
            component_of[root] = components.size();
            components.emplace_back();
        }
        components[component_of[root]].push_back(gi);
    }

    std::vector<bool> in_pattern(model.face_capacity(), false);
    for (const std::vector<std::size_t>& comp : components) {
        std::vector<bool> in_comp(groups.size(), false);
        for (const std::size_t gi : comp)
            in_comp[gi] = true;
        auto comp_face = [&](FaceId f) {
            const std::size_t g = group_of[f.index()];
            return g != kNoGroup && in_comp[g];
        };
        std::vector<FaceId> chosen(groups.size());
        std::vector<bool> has_choice(groups.size(), false);
        auto choose = [&](FaceId f) {
            const std::size_t g = group_of[f.index()];
            chosen[g] = f;
            has_choice[g] = true;
            in_pattern[f.index()] = true;
        };
        // FindPatterns: seed with the face of maximal cardinality among the groups not yet
        // reached (once for a connected component; again if the data are not symmetric).
        for (;;) {
            FaceId seed;
            std::size_t best = 0;
            for (const std::size_t gi : comp) {
                if (has_choice[gi])
                    continue;
                for (const FaceId f : groups[gi].faces) {
                    const std::size_t card = shared_edges_with(model, f, [&](FaceId o) {
                        return comp_face(o) && group_of[o.index()] != gi;
                    });
                    if (!seed.valid() || card > best || (card == best && f < seed)) {
                        seed = f;
                        best = card;
                    }
                }
            }
            if (!seed.valid())
                break;
            choose(seed);
            std::vector<FaceId> front{seed};
            while (!front.empty()) {
                std::vector<FaceId> next;
                for (const FaceId f : front) {
                    for (const FaceId nb : topology::adjacent_faces(model, f)) {
                        if (comp_face(nb) && !has_choice[group_of[nb.index()]]) {
                            choose(nb);
                            next.push_back(nb);
                        }
                    }
                }
                front = std::move(next);
            }
        }
        // Optimisation: each swap strictly raises the shared-edge count, so this ends; the
        // guard only bounds malformed input.
        const std::size_t guard = comp.size() * groups[comp.front()].n + 1;
        for (std::size_t pass = 0; pass < guard; ++pass) {
            bool changed = false;
            for (const std::size_t gi : comp) {
                auto with_pattern = [&](FaceId f) {
                    return shared_edges_with(model, f, [&](FaceId o) {
                        return in_pattern[o.index()] && group_of[o.index()] != gi;
                    });
                };
                const FaceId current = chosen[gi];
                FaceId best = current;
                std::size_t best_count = with_pattern(current);
                for (const FaceId f : groups[gi].faces) {
                    const std::size_t c = with_pattern(f);
                    if (c > best_count) {
                        best = f;
                        best_count = c;
                    }
                }
                if (best != current) {
                    in_pattern[current.index()] = false;
                    in_pattern[best.index()] = true;
                    chosen[gi] = best;
                    changed = true;
                }
            }
            if (!changed)
                break;
        }
        for (const std::size_t gi : comp)
            in_pattern[chosen[gi].index()] = false;

        Pattern p;
        const CyclicGroup& g0 = groups[comp.front()];
        p.n = g0.n;
        p.step = g0.step;
        p.full_circle = g0.full_circle;
        p.groups = comp;
        // A full circle has n instances; an arc those k for which every group has a face
        // k steps from the chosen one.
        long lo = p.full_circle ? 0 : 1 - static_cast<long>(p.n), hi = static_cast<long>(p.n) - 1;
        if (!p.full_circle) {
            for (const std::size_t gi : comp) {
                const long a = static_cast<long>(index_in_group[chosen[gi].index()]);
                lo = std::max(lo, -a);
                hi = std::min(hi, static_cast<long>(p.n) - 1 - a);
            }
        }
        for (long k = lo; k <= hi; ++k) {
            std::vector<FaceId> inst;
            for (const std::size_t gi : comp) {
                const long a = static_cast<long>(index_in_group[chosen[gi].index()]);
                const long n = static_cast<long>(p.n);
                inst.push_back(groups[gi].faces[static_cast<std::size_t>(((a + k) % n + n) % n)]);
            }
            p.instances.push_back(std::move(inst));
        }
        if (p.instances.empty())
            continue;
        const std::vector<FaceId>& first = p.instances.front();
        std::vector<bool> in_first(model.face_capacity(), false);
        for (const FaceId f : first)
            in_first[f.index()] = true;
        std::size_t twice = 0;
        for (const FaceId f : first)
            twice += shared_edges_with(model, f, [&](FaceId o) { return in_first[o.index()]; });
        p.shared_edges = twice / 2;
        p.extent = angular_extent(model, first, frame, tol);
        const Tolerance at = tol.with_angular(g0.angle_tolerance);
        if (p.extent.span < p.step || at.same_angle(p.extent.span, p.step)) {
            const double first_cut =
                p.extent.start + p.extent.span + 0.5 * (p.step - p.extent.span);
            const std::size_t cuts = p.full_circle ? p.n : p.instances.size() - 1;
            for (std::size_t k = 0; k < cuts; ++k)
                p.cut_angles.push_back(wrap(first_cut + static_cast<double>(k) * p.step));
            std::sort(p.cut_angles.begin(), p.cut_angles.end());
        }
        out.push_back(std::move(p));
    }
    return out;
}

}  // namespace brepscope::analysis
