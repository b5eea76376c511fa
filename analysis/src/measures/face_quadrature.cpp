#include "face_quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "brepscope/kernel/topology/loop_geometry.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "chord_crossings.hpp"
#include "rectangle_domains.hpp"

namespace brepscope::analysis::measures::detail {

using namespace topology;

Sums integrate(const Model& m, const FaceTriangulation& tri, const Point3& ref,
               const Tolerance& tol, const Rules& rules, bool orient_by_loops,
               const QuadratureRefinement& refine, FaceIntegrals& out) {
    const Surface& surface = m.face_surface(tri.face);
    const detail::FaceSurface s(surface, tol);
    const bool normal_along_uv =
        orient_by_loops ? tri.domain.normal_along_uv : m.face(tri.face).same_sense;
    const double sense = normal_along_uv ? 1.0 : -1.0;
    const double scale = refine.length_scale > 0.0 ? refine.length_scale : 1.0;
    // A whole band is not triangulated (quadrature_triangulation): a domain with triangles
    // is integrated on them, whatever its shape.
    if (tri.band) {
        const WholeRectangle band{*tri.band};
        Sums sums;
        band_rule(s, band, ref, sense, sums);
        // Exact but for round-off, and what the loop strays from the band's sides at the
        // face's mean area element.
        const double error = kRoundOffFraction * std::abs(sums.area) + band.strip(sums.area);
        out.area_error = error;
        out.flux_error = error * scale;
        out.triangles = 1;
        out.triangulated = false;
        out.slivers = 0;
        out.crossed_chords = 0;
        out.misplaced_area = 0.0;
        return sums;
    }
    std::vector<BoundaryCurve> curves;
    std::vector<double> curve_scale;  // −1 where the domain lies left of the chord
    std::vector<Piece> pieces;
    const KnotLines lines = knot_lines(surface, s.periods(), tol);
    const Vector2 thin_reach = thin_sliver_reach(lines);
    const auto uv_area = [&](std::size_t k) {
        const auto& t = tri.triangles[k];
        const Vector2 e = tri.uv[t[1]] - tri.uv[t[0]], f = tri.uv[t[2]] - tri.uv[t[0]];
        return 0.5 * std::abs(e.x() * f.y() - e.y() * f.x());
    };
    double misplaced = 0.0;  // area the polygon's faults can put on the wrong side
    // The knot cells' rectangle, whole or near, as quadrature_triangulation found it.
    const std::optional<WholeRectangle> whole =
        tri.cells && tri.cells_whole ? std::optional<WholeRectangle>(WholeRectangle{*tri.cells})
                                     : std::nullopt;
    const std::optional<NearRectangle> near =
        tri.cells && !whole ? near_rectangle(m, tri.domain, s, surface, lines, tol) : std::nullopt;
    if (tri.cells && !whole && !near) {
        out.problem = "its domain is no rectangle of knot cells";
        return {};
    }
    // A face integrated along its boundary (green_rule): on a plane the loops' straight pieces
    // exactly, into green_straight, and each curved one as pieces of its own with the loop's
    // reference coordinate; on a cylinder or cone (the inner integral along v) every piece but
    // a vertex's gap as pieces of their own; everything counted with the loops' sense in
    // (u, v), which makes it the domain's.
    Sums green_straight;
    std::vector<double> green_ref;  // by boundary curve
    const double green_sense = tri.domain.normal_along_uv ? 1.0 : -1.0;
    const bool green_plane = std::holds_alternative<Plane>(surface);
    const int green_axis = green_plane ? 0 : 1;
    const auto add_cells = [&](const Point2& lo, const Point2& hi) {
        for (const auto& [cell_lo, cell_hi] : knot_cells(lines, lo, hi, tol)) {
            Piece p;
            p.cell = true;
            p.triangle = {cell_lo, cell_hi, Point2::Zero()};
            pieces.push_back(p);
        }
    };
    if (tri.by_boundary) {
        const Tolerance exact = tol.with_parametric(kBoundaryInversionParametric);
        for (const DomainLoop& l : tri.domain.loops) {
            const std::size_t n = l.points.size();
            // The inner integral's start, near the loop's middle, so that G stays of the size
            // of the loop's own terms.
            double inner_ref = 0.0;
            for (const BoundaryPoint& p : l.points) {
                inner_ref += p.uv[green_axis];
            }
            inner_ref /= static_cast<double>(std::max<std::size_t>(n, 1));
            // A straight segment: on a plane exactly; elsewhere (a vertex's gap, a vertex
            // tolerance long) by the full-order rule, exact to round-off over so short a span.
            const auto segment = [&](const Point2& a, const Point2& b) {
                green_segment(s, a, b, green_plane ? rules.exact_quadratic : rules.g(rules.highest),
                              rules.exact_quadratic, inner_ref, ref, sense, green_straight,
                              green_axis);
            };
            // The boundary bc as Green pieces of their own, cut at `cuts` (sorted).
            const auto add_green = [&](const BoundaryCurve& bc, const std::vector<double>& cuts) {
                Piece piece;
                piece.triangle.fill(Point2::Zero());  // unused
                piece.sliver = static_cast<int>(curves.size());
                piece.green = true;
                curves.push_back(bc);
                curve_scale.push_back(green_sense);
                green_ref.push_back(inner_ref);
                add_cut(piece, cuts, pieces);
            };
            // A straight piece of the loop on a cylinder or cone: its outer integrand is
            // trigonometric in u, a piece of its own refined like the curved ones.
            const auto straight_green = [&](const Point2& a, const Point2& b) {
                BoundaryCurve bc;
                bc.s = &s;
                bc.tol = &tol;
                bc.a = bc.c0 = bc.s0 = a;
                bc.b = bc.c1 = bc.s1 = b;
                bc.straight = true;
                add_green(bc, {});
            };
            // Each piece's exact boundary and ends: a gap's or pole's chord is the boundary
            // there (no curve).
            std::vector<std::optional<BoundaryCurve>> exact_of(n);
            std::vector<std::pair<Point2, Point2>> ends(n);
            for (std::size_t i = 0; i < n; ++i) {
                ends[i] = {l.points[i].uv, l.points[(i + 1) % n].uv};
                if (l.source[i] != UvSource::gap && l.source[i] != UvSource::pole) {
                    const BoundaryCurve& bc = exact_of[i].emplace(boundary_curve(m, l, i, s, tol));
                    Vector2 unused;
                    bc.eval(0.0, &ends[i].first, &unused);
                    bc.eval(1.0, &ends[i].second, &unused);
                }
            }
            for (std::size_t i = 0; i < n; ++i) {
                // From where the last piece ends to where this one starts: nothing, or a
                // vertex's gap.
                const Point2& last = ends[(i + n - 1) % n].second;
                const auto& [e0, e1] = ends[i];
                if (!same_uv(last, e0, exact)) {
                    segment(last, e0);
                }
                if (!exact_of[i]) {
                    green_plane ? segment(e0, e1) : straight_green(e0, e1);
                    continue;
                }
                const BoundaryCurve& bc = *exact_of[i];
                if (straight_piece(m, l, i, bc, surface, tol)) {
                    green_plane ? segment(e0, e1) : straight_green(e0, e1);
                    continue;
                }
                // Split where the curve (or p-curve) is only piecewise smooth: its knots.
                std::vector<double> cuts;
                for (const double tau : curve_knot_fractions(bc, tol)) {
                    if (tau > kKinkMargin && tau < 1.0 - kKinkMargin) {
                        cuts.push_back(tau);
                    }
                }
                std::sort(cuts.begin(), cuts.end());
                add_green(bc, cuts);
            }
        }
    } else if (whole) {
        add_cells(whole->lo, whole->hi);
    } else if (near) {
        add_cells(near->lo, near->hi);
        const DomainLoop& l = tri.domain.loops.front();
        const std::size_t n = l.points.size();
        // The loop runs round the rectangle as the face's normal says (near_rectangle).
        const double side_scale = tri.domain.normal_along_uv ? -1.0 : 1.0;
        const Tolerance exact = tol.with_parametric(kBoundaryInversionParametric);
        // A piece one run of a half-edge's pieces along one side can take in: curved, its
        // ends beside that side alone (no corner), no knot line along the side within reach
        // of it (the base keeps to the side, so only the image's crossings are cut).
        const auto side_of = [&](std::size_t i) {
            const std::size_t j = (i + 1) % n;
            const int k = near->sides[i];
            if (near->skipped[i] || k != near->sides[j] || (k & (k - 1)) != 0 ||
                (l.source[i] != UvSource::projected && l.source[i] != UvSource::pcurve) ||
                straight_image(m, l.points[i], l.source[i], surface)) {
                return -1;
            }
            const int side = std::countr_zero(static_cast<unsigned>(k));  // its one bit
            return near->along_free[static_cast<std::size_t>(side)] ? side : -1;
        };
        for (std::size_t i = 0; i < n; ++i) {
            if (near->skipped[i]) {
                continue;
            }
            const int side = side_of(i);
            if (side >= 0) {
                // The run: the pieces of this half-edge that follow along the same side.
                std::size_t last = i;
                while (last + 1 < n && side_of(last + 1) == side &&
                       l.points[last + 1].half_edge == l.points[i].half_edge &&
                       l.source[last + 1] == l.source[i] &&
                       same_uv(l.offset[last + 1], l.offset[i], tol)) {
                    ++last;
                }
                BoundaryCurve bc = boundary_curve(m, l, i, s, tol);
                const BoundaryCurve end = boundary_curve(m, l, last, s, tol);
                const double span = end.t1 - bc.t0;
                if (bc.curve && along_iso_line(*bc.curve, bc.t0, end.t1, surface, tol)) {
                    last = i;  // straight: below, piece by piece
                } else if (std::abs(span) > 0.0) {
                    bc.t1 = end.t1;
                    bc.b = end.b;
                    bc.c0 = near->base[i];
                    bc.c1 = near->base[(last + 1) % n];
                    bc.base_axis = side / 2;
                    bc.base_value = side % 2 == 0 ? near->lo[side / 2] : near->hi[side / 2];
                    for (std::size_t k = i; k <= last; ++k) {
                        bc.guide.emplace_back((l.points[k].t - bc.t0) / span, l.points[k].uv);
                    }
                    bc.guide.emplace_back(1.0, bc.b);
                    add_sliver(bc, side_scale, lines, curves, curve_scale, pieces,
                               side_run_cuts(bc, lines, tol));
                    i = last;
                    continue;
                }
            }
            const std::size_t j = (i + 1) % n;
            BoundaryCurve bc = boundary_curve(m, l, i, s, tol);
            bc.c0 = near->base[i];
            bc.c1 = near->base[j];
            const bool straight =
                l.source[i] == UvSource::pole || straight_piece(m, l, i, bc, surface, tol);
            if (straight) {
                Point2 e0 = l.points[i].uv, e1 = l.points[j].uv;
                if (l.source[i] != UvSource::pole) {
                    Vector2 unused;
                    bc.eval(0.0, &e0, &unused);
                    bc.eval(1.0, &e1, &unused);
                }
                if (same_uv(e0, bc.c0, exact) && same_uv(e1, bc.c1, exact)) {
                    continue;  // on the side itself
                }
                bc.straight = true;
                bc.s0 = e0;
                bc.s1 = e1;
            }
            // Where the image reaches or leaves a border of the patch (an edge beside it, its
            // feet clamped there) it kinks: with the base on that border the sliver is nothing
            // on one side of the kink, and neither rule need see the rest.
            std::vector<double> kinks;
            if (const auto kink = bc.border_change(0.0, 1.0);
                kink && *kink > kKinkMargin && *kink < 1.0 - kKinkMargin) {
                kinks.push_back(*kink);
            }
            add_sliver(bc, side_scale, lines, curves, curve_scale, pieces, std::move(kinks));
        }
    } else {
        {
            // At least a piece per triangle and per boundary chord.
            std::size_t chords = 0;
            for (const DomainLoop& l : tri.domain.loops) {
                chords += l.points.size();
            }
            pieces.reserve(tri.triangles.size() + chords);
            std::vector<std::array<Point2, 3>> cut;
            for (const auto& t : tri.triangles) {
                cut.clear();
                cut_along_knots(tri.uv[t[0]], tri.uv[t[1]], tri.uv[t[2]], lines, tol, cut);
                for (const auto& c : cut) {
                    Piece p;
                    p.triangle = c;
                    pieces.push_back(p);
                }
            }
        }
        // Which side of each boundary chord the domain lies on: directed edges of the domain's
        // counter-clockwise triangles.
        // (from, to, triangle) for every directed edge.
        std::vector<std::array<std::uint32_t, 3>> directed;
        directed.reserve(3 * tri.triangles.size());
        for (std::size_t k = 0; k < tri.triangles.size(); ++k) {
            const auto& t = tri.triangles[k];
            const auto ki = static_cast<std::uint32_t>(k);
            directed.push_back({t[0], t[1], ki});
            directed.push_back({t[1], t[2], ki});
            directed.push_back({t[2], t[0], ki});
        }
        std::sort(directed.begin(), directed.end());
        // The triangle with directed edge a -> b, if any.
        auto triangle_of = [&](std::uint32_t a, std::uint32_t b) -> std::optional<std::size_t> {
            const std::array<std::uint32_t, 3> key{a, b, 0};
            const auto it = std::lower_bound(directed.begin(), directed.end(), key);
            if (it == directed.end() || (*it)[0] != a || (*it)[1] != b) {
                return std::nullopt;
            }
            return (*it)[2];
        };
        // The boundary polygon must bound the domain as the loops say: no two chords cross, and
        // every chord has the triangulated domain on the side its loop puts the face (the left
        // when the loops run counter-clockwise in (u, v); a loop of seams only runs either way
        // round for the same face and is not held to it). A hole whose chords all lie beyond an
        // arc's chord breaks the second rule only.
        const int domain_side = tri.domain.normal_along_uv ? 1 : -1;
        // The surface's area element |Su x Sv|.
        const auto jacobian = [&](const Point2& p) {
            const SurfaceDerivatives d = s.first_derivatives(p);
            return d.du.cross(d.dv).norm();
        };
        {
            std::vector<std::vector<Point2>> polygons;
            for (const DomainLoop& l : tri.domain.loops) {
                std::vector<Point2>& p = polygons.emplace_back();
                for (const BoundaryPoint& q : l.points) {
                    p.push_back(q.uv);
                }
            }
            const ChordCrossings crossings = crossing_chords(polygons, jacobian, tol);
            out.crossed_chords = crossings.chords;
            misplaced = crossings.area;
        }
        std::uint32_t base = 0;
        for (const DomainLoop& l : tri.domain.loops) {
            const auto n = static_cast<std::uint32_t>(l.points.size());
            const bool either_way = seam_only_loop(m, l.loop);
            for (std::uint32_t i = 0; i < n; ++i) {
                const BoundaryPoint& p = l.points[i];
                const BoundaryPoint& q = l.points[(i + 1) % n];
                if (l.source[i] == UvSource::pole || l.source[i] == UvSource::gap) {
                    continue;
                }
                const std::uint32_t a = tri.boundary_alias[base + i];
                const std::uint32_t b = tri.boundary_alias[base + (i + 1) % n];
                // The domain's triangle on the chord's left (side 1) or right (side -1).
                int side = 1;
                std::optional<std::size_t> beside = triangle_of(a, b);
                if (!beside) {
                    side = -1;
                    beside = triangle_of(b, a);
                }
                if (!beside) {
                    // No triangle has the chord as an edge: it is split, by a crossing chord (the
                    // crossing test above judges that) or by another loop's vertex on it (two
                    // loops touching, a hole tangent to the outer boundary). Its sliver is still
                    // the face's: the side is the loops' own.
                    if (either_way || same_uv(p.uv, q.uv, tol)) {
                        continue;
                    }
                    side = domain_side;
                }
                // A seam's two uses lie on one line in (u, v) a round-off apart (a slit), so
                // which side of them the domain's triangles fall on says nothing.
                if (beside && !either_way && side != domain_side && !same_uv(p.uv, q.uv, tol) &&
                    !is_seam(m, m.half_edge(p.half_edge).edge)) {
                    ++out.crossed_chords;
                    const auto& t = tri.triangles[*beside];
                    misplaced += uv_area(*beside) *
                                 jacobian((tri.uv[t[0]] + tri.uv[t[1]] + tri.uv[t[2]]) / 3.0);
                }
                BoundaryCurve bc = boundary_curve(m, l, i, s, tol);
                if (straight_image(m, p, l.source[i], surface)) {
                    // A straight image needs no sliver unless its ends are off the chord's: a
                    // piece that starts (or ends) a tolerance away from the vertex where the
                    // loop's previous piece ended.
                    Point2 e0, e1;
                    Vector2 unused;
                    bc.eval(0.0, &e0, &unused);
                    bc.eval(1.0, &e1, &unused);
                    if (same_uv(e0, bc.a, tol) && same_uv(e1, bc.b, tol)) {
                        continue;
                    }
                } else if (bc.curve && along_iso_line(*bc.curve, bc.t0, bc.t1, surface, tol)) {
                    // The image is the straight segment between its ends' images: what lies
                    // between it and the chord (ends off the chord's by a vertex's gap) is a
                    // quadrilateral, integrated with no further projection; none at all where
                    // the ends are the chord's to the accuracy the boundary is found with.
                    Point2 e0, e1;
                    Vector2 unused;
                    bc.eval(0.0, &e0, &unused);
                    bc.eval(1.0, &e1, &unused);
                    const Tolerance exact = tol.with_parametric(kBoundaryInversionParametric);
                    if (same_uv(e0, bc.a, exact) && same_uv(e1, bc.b, exact)) {
                        continue;
                    }
                    bc.straight = true;
                    bc.s0 = e0;
                    bc.s1 = e1;
                }
                // The sliver lies on the side the loops put the face, whatever triangle the chord
                // has beside it: a hole touching the rim can leave a thin triangle on the wrong
                // side of one of its chords (too thin to matter itself), and the sliver taken by
                // that triangle's side would count the wrong way. Only a loop of seams, which
                // runs either way round, takes the triangle's word.
                add_sliver(bc, -static_cast<double>(either_way ? side : domain_side), lines, curves,
                           curve_scale, pieces);
            }
            base += n;
        }
    }

    const bool affine = affine_parametrisation(surface);
    // The piece's sums by the rule of n points per direction.
    // (kinked, when given: whether a sliver's image kinks at a patch border between nodes.)
    const auto rule = [&](const Piece& p, int n, bool* kinked = nullptr) {
        Sums sums;
        if (p.cell) {
            rectangle_rule(s, p.triangle[0], p.triangle[1], rules.g(n), ref, sense, sums);
        } else if (p.sliver < 0) {
            const auto& [a, b, c] = p.triangle;
            triangle_rule(s, a, b, c, rules.g(n), ref, sense, sums);
        } else if (p.green) {
            const auto k = static_cast<std::size_t>(p.sliver);
            Sums raw;
            green_rule(s, curves[k], p.tau0, p.tau1, rules.g(n), rules.exact_quadratic,
                       green_ref[k], ref, sense, raw, green_axis);
            sums.add(raw, curve_scale[k]);
        } else {
            const auto k = static_cast<std::size_t>(p.sliver);
            Sums raw;
            const bool kink =
                sliver_rule(s, curves[k], p.tau0, p.tau1, rules.g(n),
                            affine ? rules.exact_quadratic : rules.across(n), ref, sense,
                            lines.at[0].empty() && lines.at[1].empty() ? nullptr : &lines, raw,
                            affine ? nullptr : &rules.across(std::min(n, 3)), thin_reach);
            if (kinked) {
                *kinked = kink;
            }
            sums.add(raw, curve_scale[k]);
        }
        return sums;
    };
    // Its estimates from the highest rule's sums and the lower ones' (low: none yet).
    const auto estimate = [&](Piece& p, const Estimated* low) {
        // (A Green piece's terms cancel round the loop, its value may be far larger than the
        // face's: the round-off is claimed once for the face instead.)
        const double magnitude = p.green ? 0.0 : std::abs(p.hi.area);
        const Estimated& mid = p.mid;
        const Estimated none;
        const Estimated& l = low ? *low : none;
        const bool rated = low != nullptr;
        p.rated = rated;
        p.area_error = rule_error(std::abs(p.hi.area - mid.area), std::abs(mid.area - l.area),
                                  rated, magnitude);
        p.flux_error = rule_error(std::abs(p.hi.flux - mid.flux), std::abs(mid.flux - l.flux),
                                  rated, magnitude * scale);
        p.second_error =
            rule_error((p.hi.second - mid.second).norm(), (mid.second - l.second).norm(), rated,
                       magnitude * scale * scale);
    };
    // Only a triangle's estimate is rated: a sliver's boundary image can kink (an edge
    // clamped at its patch's border, a knot of the surface under it) where the rules'
    // differences shrink without converging, so its estimate stays the plain difference;
    // so does a knot cell's, which starts as a whole span (a rational patch's cell of
    // as1-oc-214 had its three rules shrink geometrically and still err six times the
    // rated estimate in its flux).
    const auto can_rate = [&](const Piece& p) {
        return p.sliver < 0 && !p.cell && p.order - 2 * kErrorRuleDrop >= 1;
    };
    // The piece by the rule of `order` points and the one two points lower, with the plain
    // estimate; a piece raised from order − kErrorRuleDrop keeps its rules as the lower ones
    // (and, a triangle, is rated at no cost).
    const auto evaluate = [&](Piece& p, int order) {
        if (p.sliver < 0 && !p.cell && affine) {
            const auto& [a, b, c] = p.triangle;
            p.hi = Sums{};
            triangle_rule(s, a, b, c, rules.exact_quadratic, ref, sense, p.hi);
            p.order = order;
            p.rated = true;
            p.area_error = 0.0;
            p.flux_error = 0.0;
            p.second_error = 0.0;
            return;
        }
        const int mid = std::max(1, order - kErrorRuleDrop);
        const bool raised = p.order > 0 && p.order == mid;
        const Estimated previous_mid = p.mid;
        p.mid = Estimated(raised ? p.hi : rule(p, mid));
        bool kinked = false;
        p.hi = rule(p, order, &kinked);
        p.order = order;
        estimate(p, raised && can_rate(p) ? &previous_mid : nullptr);
        // A sliver beside a side whose image leaves and rejoins the patch border between
        // the samples that set its cuts: across the kinks the rules can agree and both be
        // wrong, so the piece is held to be as uncertain as it is large (and is split).
        if (kinked && curves[static_cast<std::size_t>(p.sliver)].base_axis >= 0) {
            p.area_error = std::max(p.area_error, std::abs(p.hi.area));
            p.flux_error = std::max(p.flux_error, std::abs(p.hi.flux));
            p.second_error = std::max(p.second_error, p.hi.second.norm());
        }
    };
    // The rate from a third rule, four points below the highest: only for pieces the
    // refinement would otherwise raise or split.
    const auto rate = [&](Piece& p) {
        const Estimated low(rule(p, p.order - 2 * kErrorRuleDrop));
        estimate(p, &low);
    };
    // With refinement, a triangle, and any piece of a plane or elementary surface, starts two
    // points lower and is raised to the full order only where its estimate asks for it: there
    // the integrands are low-frequency trigonometric and polynomial (a plane's slivers: its
    // boundary images are affine images of its edges, sampled knot span by knot span), and a
    // triangle (cut along the knot lines) sees a smooth integrand, so the lower rule is
    // already exact to round-off on most pieces; the raise re-uses both of its rules and
    // rates a triangle's estimate at no cost. Elsewhere (B-splines, revolutions, offsets) a
    // sliver whose boundary image kinks can look converged at the lower order while it is
    // not (on nist_ctc_02's ap242-e2 export a B-spline face came out 7e-9 off, 100 times its
    // bound), and a knot cell's estimate is never rated, so those start at the full order.
    const bool refining = refine.relative_accuracy > 0.0 && refine.max_splits > 0;
    const int full_order = rules.highest;
    const bool elementary = std::holds_alternative<Plane>(surface) ||
                            std::holds_alternative<CylindricalSurface>(surface) ||
                            std::holds_alternative<ConicalSurface>(surface) ||
                            std::holds_alternative<SphericalSurface>(surface) ||
                            std::holds_alternative<ToroidalSurface>(surface);
    const int start_order = refining && elementary && full_order - 3 * kErrorRuleDrop >= 1
                                ? full_order - kErrorRuleDrop
                                : full_order;
    const int triangle_start =
        refining && full_order - 3 * kErrorRuleDrop >= 1 ? full_order - kErrorRuleDrop : full_order;
    for (Piece& p : pieces) {
        evaluate(p, p.sliver < 0 && !p.cell ? triangle_start : start_order);
    }

    // Local refinement: raise the order of the piece whose estimate is largest (flux in area
    // units), or split it once it is at the full order (a knot cell's: Rules::cell_highest),
    // until the face's summed estimate meets the target or the budget of splits runs out. A
    // cell's quarters start again from the full order.
    const auto weight = [&](const Piece& p) {
        return std::max({p.area_error, p.flux_error / scale, p.second_error / (scale * scale)});
    };
    double area = 0.0, area_error = 0.0, flux_error = 0.0, second_error = 0.0;
    for (const Piece& p : pieces) {
        area += p.hi.area;
        area_error += p.area_error;
        flux_error += p.flux_error;
        second_error += p.second_error;
    }
    const auto unmet = [&] {
        const double target = refine.relative_accuracy * std::abs(area);
        return area_error > target || flux_error > target * scale ||
               second_error > target * scale * scale;
    };
    if (refining && unmet()) {
        // Largest weight first; ties by index, so the order is the same on every run.
        std::vector<std::pair<double, std::size_t>> heap;
        heap.reserve(pieces.size());
        const auto before = [](const auto& x, const auto& y) {
            return x.first < y.first || (!(y.first < x.first) && x.second > y.second);
        };
        for (std::size_t i = 0; i < pieces.size(); ++i) {
            heap.emplace_back(weight(pieces[i]), i);
        }
        std::make_heap(heap.begin(), heap.end(), before);
        for (int split = 0; split < refine.max_splits && !heap.empty() && unmet();) {
            std::pop_heap(heap.begin(), heap.end(), before);
            const std::size_t k = heap.back().second;
            heap.pop_back();
            // A piece not yet rated gets its rate from a third rule, one below the full order
            // is raised to it; either way it is estimated afresh and queued again.
            const bool to_rate = !pieces[k].rated && can_rate(pieces[k]);
            const int top = pieces[k].cell ? rules.cell_highest() : full_order;
            if (to_rate || pieces[k].order < top) {
                Piece& p = pieces[k];
                area -= p.hi.area;
                area_error -= p.area_error;
                flux_error -= p.flux_error;
                second_error -= p.second_error;
                if (to_rate) {
                    rate(p);
                } else {
                    evaluate(p, std::min(top, p.order + kErrorRuleDrop));
                }
                area += p.hi.area;
                area_error += p.area_error;
                flux_error += p.flux_error;
                second_error += p.second_error;
                heap.emplace_back(weight(p), k);
                std::push_heap(heap.begin(), heap.end(), before);
                continue;
            }
            ++split;
            const Piece parent = pieces[k];
            std::vector<Piece> children;
            if (parent.cell) {
                const Point2& lo = parent.triangle[0];
                const Point2& hi = parent.triangle[1];
                const Point2 mid = 0.5 * (lo + hi);
                for (const auto& [a, b] :
                     {std::pair{lo, mid},
                      std::pair{Point2(mid.x(), lo.y()), Point2(hi.x(), mid.y())},
                      std::pair{Point2(lo.x(), mid.y()), Point2(mid.x(), hi.y())},
                      std::pair{mid, hi}}) {
                    Piece child;
                    child.cell = true;
                    child.triangle = {a, b, Point2::Zero()};
                    children.push_back(child);
                }
            } else if (parent.sliver < 0) {
                const auto& [a, b, c] = parent.triangle;
                const Point2 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
                for (const std::array<Point2, 3>& t :
                     {std::array<Point2, 3>{a, ab, ca}, std::array<Point2, 3>{ab, b, bc},
                      std::array<Point2, 3>{ca, bc, c}, std::array<Point2, 3>{ab, bc, ca}}) {
                    Piece child;
                    child.triangle = t;
                    children.push_back(child);
                }
            } else {
                // Split at a kink where the image meets a border, else in the middle.
                const double span = parent.tau1 - parent.tau0;
                double mid = 0.5 * (parent.tau0 + parent.tau1);
                const auto kink = curves[static_cast<std::size_t>(parent.sliver)].border_change(
                    parent.tau0, parent.tau1);
                if (kink && *kink > parent.tau0 + kKinkMargin * span &&
                    *kink < parent.tau1 - kKinkMargin * span) {
                    mid = *kink;
                }
                Piece first = parent, second = parent;
                first.tau1 = mid;
                second.tau0 = mid;
                children = {first, second};
            }
            area -= parent.hi.area;
            area_error -= parent.area_error;
            flux_error -= parent.flux_error;
            second_error -= parent.second_error;
            for (std::size_t c = 0; c < children.size(); ++c) {
                Piece& child = children[c];
                child.order = 0;
                child.rated = false;
                evaluate(child, parent.cell ? std::min(parent.order, full_order) : parent.order);
                area += child.hi.area;
                area_error += child.area_error;
                flux_error += child.flux_error;
                second_error += child.second_error;
                const std::size_t at = c == 0 ? k : pieces.size();
                if (c == 0) {
                    pieces[k] = child;
                } else {
                    pieces.push_back(child);
                }
                heap.emplace_back(weight(pieces[at]), at);
                std::push_heap(heap.begin(), heap.end(), before);
            }
        }
    }
    Sums sums;
    out.area_error = 0.0;
    out.flux_error = 0.0;
    out.triangles = 0;
    out.slivers = 0;
    for (const Piece& p : pieces) {
        sums.add(p.hi, 1.0);
        out.area_error += p.area_error;
        out.flux_error += p.flux_error;
        out.triangles += p.sliver < 0 ? 1 : 0;
        out.slivers += p.sliver < 0 ? 0 : 1;
    }
    if (tri.by_boundary) {
        // Its loops bound it exactly as they run (quadrature_triangulation checked that the
        // polygon of their samples neither crosses itself nor nests against their senses).
        // Straight pieces are exact (as a polygon's triangles would be): only curved ones
        // need the round-off of their terms claimed.
        sums.add(green_straight, green_sense);
        if (!curves.empty()) {
            const double round_off = kRoundOffFraction * std::abs(sums.area);
            out.area_error += round_off;
            out.flux_error += round_off * scale;
        }
        out.triangulated = false;
        out.crossed_chords = 0;
        out.misplaced_area = 0.0;
        return sums;
    }
    // Faults of the polygon too small to notice at the quadrature's accuracy do not count.
    if (!(misplaced > kHarmlessCrossingFraction * std::abs(sums.area))) {
        out.crossed_chords = 0;
    }
    out.misplaced_area = out.crossed_chords > 0 ? misplaced : 0.0;
    // Whatever the chords did, the triangles must cover what the loops enclose: in (u, v)
    // their area is the loops' signed areas summed (a loop that touches another a round-off
    // away can leave the triangulation's inside-outside reading wrong without any chord
    // crossing measurably).
    // Both sums carry round-off of the size of their terms, not of their result: a sliver
    // face far from the (u, v) origin has a tiny area from large cross products.
    double enclosed = 0.0, covered = 0.0, magnitude = 0.0;
    for (const DomainLoop& l : tri.domain.loops) {
        enclosed += l.signed_area;
        const std::size_t n = l.points.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Point2& a = l.points[i].uv;
            const Point2& b = l.points[(i + 1) % n].uv;
            magnitude += std::abs(a.x() * b.y()) + std::abs(b.x() * a.y());
        }
    }
    if (whole) {
        // The cells cover the rectangle the loop runs round; what the loop strays from its
        // sides, at the face's mean area element, is within the estimate.
        const double strip = whole->strip(sums.area);
        out.area_error += strip;
        out.flux_error += strip * scale;
        out.triangulated = false;
        return sums;
    }
    if (near) {
        out.triangulated = false;
        return sums;  // the slivers make up exactly what the cells leave
    }
    for (std::size_t k = 0; k < tri.triangles.size(); ++k) {
        covered += uv_area(k);
    }
    const double round_off = kShoelaceRoundOff * std::numeric_limits<double>::epsilon() * magnitude;
    if (std::abs(covered - std::abs(enclosed)) > kHarmlessCrossingFraction * covered + round_off) {
        ++out.crossed_chords;
        // In space, about that (u, v) area times the face's mean area element.
        const double missing = std::abs(covered - std::abs(enclosed));
        out.uncovered_area = covered > 0.0 ? missing * std::abs(sums.area) / covered
                                           : std::numeric_limits<double>::infinity();
    }
    return sums;
}

}  // namespace brepscope::analysis::measures::detail
