#include "brepscope/analysis/measures/mass_properties.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <string>

#include "brepscope/kernel/gauss_legendre.hpp"
#include "brepscope/kernel/topology/queries.hpp"
#include "chord_crossings.hpp"
#include "face_quadrature.hpp"
#include "internal.hpp"
#include "knot_lines.hpp"
#include "measure_face.hpp"
#include "periods.hpp"
#include "rectangle_domains.hpp"

namespace brepscope::analysis::measures {

using namespace topology;
using namespace detail;

Point3 detail::reference_point(const ModelSampling& sampling, std::span<const FaceId> faces,
                               const Model& m) {
    Eigen::AlignedBox3d box;
    for (const FaceId f : faces) {
        for (const EdgeId e : face_edges(m, f)) {
            for (const NodeId n : sampling.edges[e.index()].nodes) {
                box.extend(sampling.nodes[n]);
            }
        }
    }
    return box.isEmpty() ? Point3::Zero() : Point3(box.center());
}

FaceIntegrals detail::integrate_face(const Model& m, const FaceTriangulation& tri,
                                     const ModelSampling& /*sampling*/, const Point3& ref,
                                     const Tolerance& tol, int gauss_points, bool orient_by_loops,
                                     const QuadratureRefinement& refine) {
    FaceIntegrals out;
    out.face = tri.face;
    if (!tri.ok()) {
        out.problem = tri.problem;
        return out;
    }
    out.remark = tri.domain.remark;
    out.area_uncertainty = tri.domain.area_uncertainty;
    Rules rules;
    rules.highest = std::max(1, gauss_points);
    for (int k = kMaxKeptGaussPoints + 1; k <= rules.cell_highest(); ++k) {
        rules.beyond.push_back(gauss_legendre(k));
    }
    rules.exact_quadratic = gauss_legendre_rule(2);
    const Sums hi = integrate(m, tri, ref, tol, rules, orient_by_loops, refine, out);
    out.normal_along_uv = tri.domain.normal_along_uv;
    out.area = hi.area;
    out.first_moment = hi.moment;
    out.flux = hi.flux;
    out.second_flux = hi.second;
    out.vector_area = hi.normal;
    out.first_flux = hi.first_flux;
    return out;
}

ModelSampling detail::mass_sampling(const Model& m, std::span<const FaceId> faces,
                                    const Tolerance& tol, const MassOptions& options) {
    TessellationOptions topt = options.tessellation;
    if (!(topt.chordal_deviation > 0.0)) {
        topt.chordal_deviation = options.relative_chordal_deviation *
                                 (options.model_size > 0.0 ? options.model_size : model_size(m));
    }
    std::vector<EdgeId> edges;
    for (const FaceId f : faces) {
        for (const EdgeId e : face_edges(m, f)) {
            edges.push_back(e);
        }
    }
    return sample_edges(m, tol, topt, edges);
}

MassProperties face_mass_properties(const Model& m, std::span<const FaceId> faces,
                                    const Tolerance& tol, const MassOptions& options) {
    return face_mass_table(m, faces, tol, options).total;
}

namespace {

// The face's boundary polygon's length in space (short of the boundary's own by the chords'
// sagittas).
double boundary_length(const FaceTriangulation& tri, const ModelSampling& sampling) {
    double length = 0.0;
    for (const DomainLoop& l : tri.domain.loops) {
        for (std::size_t i = 0; i < l.points.size(); ++i) {
            const NodeId a = l.points[i].node, b = l.points[(i + 1) % l.points.size()].node;
            if (a < sampling.nodes.size() && b < sampling.nodes.size()) {
                length += (sampling.nodes[a] - sampling.nodes[b]).norm();
            }
        }
    }
    return length;
}

}  // namespace

FaceIntegrals detail::measure_face(const Model& m, FaceId f, const FaceTriangulation& tri,
                                   const ModelSampling& sampling, const Point3& ref,
                                   const Tolerance& tol, const MassOptions& options, double size) {
    const QuadratureRefinement refine{options.relative_accuracy, size,
                                      options.max_quadrature_splits};
    FaceIntegrals fi = integrate_face(m, tri, sampling, ref, tol, options.gauss_points,
                                      options.orient_by_loops, refine);
    // The face alone, its edges sampled finer than last time.
    TessellationOptions fine = options.tessellation;
    fine.chordal_deviation = sampling.chordal_deviation;
    const auto resample = [&] {
        fine.angle_tolerance *= kAdaptiveAngleFactor;
        fine.chordal_deviation *= kAdaptiveDeviationFactor;
        const std::vector<EdgeId> own = face_edges(m, f);
        const ModelSampling local = sample_edges(m, tol, fine, own);
        if (local.nodes.size() > kMaxResampledNodes) {
            FaceIntegrals none;
            none.face = f;
            none.problem = "too many boundary samples";
            return none;
        }
        const FaceTriangulation finer = detail::quadrature_triangulation(m, f, local, tol);
        return integrate_face(m, finer, local, ref, tol, options.gauss_points,
                              options.orient_by_loops, refine);
    };
    // Crossed chords first: until they are gone the values are not the face's at all. A
    // crossing that finer samples leave as it was is the file's own (a loop written across
    // itself, chamfers a round-off long folded back over their corner): sampling more
    // changes nothing.
    // What the crossings can misplace within what the file leaves undefined anyway (its
    // linear tolerance along the face's boundary) lets the values stand, that much less sure.
    // Only a crossed face needs it: not measured on the way of every other face.
    const double band =
        fi.ok() && fi.crossed_chords > 0 ? tol.linear() * boundary_length(tri, sampling) : 0.0;
    int levels = 0;
    const double first_misplaced = fi.misplaced_area;
    while (levels < kBoundaryResamplingLevels && fi.ok() && fi.crossed_chords > 0) {
        FaceIntegrals next = resample();
        ++levels;
        if (!next.ok()) {
            break;
        }
        // Finer samples do no more once what the crossings can misplace stays as it was
        // (the file's own crossing), or is within the band: a face whose boundary meets
        // itself tangentially crosses at every sampling, a sliver that only shrinks, and
        // each level costs four times the last. (A triangulation that does not cover the
        // loops can come right at the next level: that alone is no reason to stop.)
        // A region left uncovered just as large as before is the crossing's too.
        const bool uncovered_stays =
            next.uncovered_area == 0.0 ||
            (fi.uncovered_area > 0.0 &&
             next.uncovered_area >= kPersistentCrossing * fi.uncovered_area &&
             fi.uncovered_area >= kPersistentCrossing * next.uncovered_area);
        const bool stays =
            next.crossed_chords > 0 &&
            ((uncovered_stays && next.misplaced_area >= kPersistentCrossing * fi.misplaced_area) ||
             next.misplaced_area + next.uncovered_area <= band);
        // (No extrapolating a crossing's shrinking from the first levels to give up early:
        // real ones shrink slowly over the first finer samplings and then vanish, as in
        // KiCad's Diode_Bridge_DIGITRON_KBPC_T and Fuseholder_Cylinder-5x20mm models.)
        fi = std::move(next);
        if (stays) {
            break;
        }
    }
    const double doubt = fi.misplaced_area + fi.uncovered_area;
    if (fi.ok() && fi.crossed_chords > 0 && doubt <= band) {
        fi.area_error += doubt;
        fi.flux_error += doubt * size;
        fi.crossed_chords = 0;
    }
    if (fi.ok() && fi.crossed_chords > 0) {
        const bool files_own = levels > 0 && fi.misplaced_area > 0.0 &&
                               fi.misplaced_area >= kPersistentCrossing * first_misplaced;
        std::string why = files_own ? "its loops as the file writes them cross (as much after " +
                                          std::to_string(levels) + " finer samplings)"
                                    : "its boundary's (u, v) image still crosses itself after " +
                                          std::to_string(levels) + " finer samplings";
        if (std::isfinite(doubt)) {
            char area[32];
            std::snprintf(area, sizeof area, "%.3g", doubt);
            why += std::string(": an area of ") + area + " could lie on either side";
        }
        // The file's own crossing is as defined as the face will ever be: its values stand
        // with the doubt as their uncertainty, so long as the doubt leaves a value at all.
        // A crossing of our imaging that finer samples still shrink is not the face's.
        if (files_own && std::isfinite(doubt) && doubt < std::abs(fi.area)) {
            fi.area_uncertainty += doubt;
            fi.crossed_chords = 0;
            fi.remark += (fi.remark.empty() ? "" : "; ") + why;
        } else {
            fi.problem = why;
        }
    }
    // A face whose two rules still disagree after the local refinement is
    // re-triangulated finer until they agree to the target or the levels run out.
    for (int level = 0; level < options.max_adaptive_levels && fi.ok() &&
                        (fi.area_error > options.relative_accuracy * std::abs(fi.area) ||
                         fi.flux_error > options.relative_accuracy * std::abs(fi.area) * size);
         ++level) {
        FaceIntegrals next = resample();
        if (!next.ok() || next.crossed_chords > 0) {
            break;
        }
        next.area_uncertainty = fi.area_uncertainty;
        next.remark = fi.remark;
        fi = std::move(next);
    }
    // An area in doubt moves the flux by at most that area times the lever arm.
    fi.flux_uncertainty = fi.area_uncertainty * size;
    return fi;
}

FaceIntegrals detail::about(const FaceIntegrals& fi, const Point3& from, const Point3& to) {
    // r − to = (r − from) + d: every moment is a polynomial in d.
    const Vector3 d = from - to;
    FaceIntegrals out = fi;
    out.first_moment = fi.first_moment + fi.area * d;
    out.flux = fi.flux + d.dot(fi.vector_area);
    out.second_flux = fi.second_flux + 2.0 * d.cwiseProduct(fi.first_flux) +
                      d.cwiseProduct(d).cwiseProduct(fi.vector_area);
    out.first_flux = fi.first_flux + d.cwiseProduct(fi.vector_area);
    return out;
}

MassProperties detail::total_of(std::span<const FaceIntegrals> faces, const Point3& ref) {
    MassProperties out;
    Vector3 moment = Vector3::Zero(), second = Vector3::Zero();
    double flux = 0.0;
    for (const FaceIntegrals& fi : faces) {
        if (!fi.ok()) {
            out.failed_faces.emplace_back(fi.face, fi.problem);
            continue;
        }
        ++out.faces;
        out.triangles += fi.triangles;
        out.area += fi.area;
        moment += fi.first_moment;
        flux += fi.flux;
        second += fi.second_flux;
        out.area_error += fi.area_error;
        out.volume_error += fi.flux_error / 3.0;
        out.area_uncertainty += fi.area_uncertainty;
        out.volume_uncertainty += fi.flux_uncertainty / 3.0;
        out.vector_area += fi.vector_area;
        if (!fi.remark.empty()) {
            out.remarks.emplace_back(fi.face, fi.remark);
        }
    }
    out.volume = flux / 3.0;
    out.area_centroid = out.area > 0.0 ? Point3(ref + moment / out.area) : ref;
    out.centroid = std::abs(out.volume) > 0.0 ? Point3(ref + second / (2.0 * out.volume)) : ref;
    return out;
}

namespace {

// A face's domain with its boundary points as the only vertices, and no triangles.
FaceTriangulation untriangulated(FaceId f, FaceDomain domain) {
    FaceTriangulation out;
    out.face = f;
    for (const DomainLoop& l : domain.loops) {
        for (const BoundaryPoint& p : l.points) {
            out.uv.push_back(p.uv);
            out.nodes.push_back(p.node);
        }
    }
    out.boundary_alias.resize(out.uv.size());
    std::iota(out.boundary_alias.begin(), out.boundary_alias.end(), std::uint32_t{0});
    out.domain = std::move(domain);
    return out;
}

// Whether a face's loops bound its domain as they run, so that Green's theorem round
// them is the domain's integral: one loop runs the domain's way round (its outer one), every
// other the opposite way (its holes), and the polygon of their samples crosses nowhere (where
// it does, the triangulation and its checks decide what the file means: a loop written
// across itself, a hole turned round).
bool bounds_as_written(const FaceDomain& domain, const Tolerance& tol) {
    const double sense = domain.normal_along_uv ? 1.0 : -1.0;
    int outer = 0;
    std::vector<std::vector<Point2>> polygons;
    for (const DomainLoop& l : domain.loops) {
        if (l.points.size() < 2 || !l.closed) {
            return false;
        }
        for (const UvSource src : l.source) {
            if (src == UvSource::pole) {
                return false;
            }
        }
        const double along = sense * l.signed_area;
        if (!(std::abs(along) > 0.0)) {
            return false;  // no area to tell its sense by
        }
        outer += along > 0.0 ? 1 : 0;
        std::vector<Point2>& p = polygons.emplace_back();
        for (const BoundaryPoint& q : l.points) {
            p.push_back(q.uv);
        }
    }
    if (outer != 1) {
        return false;
    }
    // Only whether chords cross counts here, not the area they misplace: any weight will do.
    return crossing_chords(
               polygons, [](const Point2&) { return 1.0; }, tol)
               .chords == 0;
}

// Whether Green's theorem with a 2-point inner rule integrates the face exactly but for its
// boundary (green_rule): a plane (the inner integral along u), a cylinder, or a cone whose
// domain keeps to one side of its apex (along v; across the apex |ρ| kinks and the
// integrands are no polynomials in v).
bool by_boundary_kind(const Surface& surface, const FaceDomain& domain, const Tolerance& tol) {
    if (std::holds_alternative<Plane>(surface) ||
        std::holds_alternative<CylindricalSurface>(surface)) {
        return true;
    }
    const auto* cone = std::get_if<ConicalSurface>(&surface);
    if (!cone) {
        return false;
    }
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const DomainLoop& l : domain.loops) {
        for (const BoundaryPoint& p : l.points) {
            lo = std::min(lo, p.uv.y());
            hi = std::max(hi, p.uv.y());
        }
    }
    if (!(lo <= hi)) {
        return false;
    }
    return !across_apex(*cone, lo, hi, tol);
}

}  // namespace

FaceTriangulation detail::quadrature_triangulation(const Model& m, FaceId f,
                                                   const ModelSampling& sampling,
                                                   const Tolerance& tol) {
    FaceDomain domain = face_domain(m, f, sampling, tol);
    const Surface& surface = m.face_surface(f);
    // (Only a cylinder or cone can be a whole band: no other surface's FaceSurface is built.)
    if (domain.ok() && (std::holds_alternative<CylindricalSurface>(surface) ||
                        std::holds_alternative<ConicalSurface>(surface))) {
        const detail::FaceSurface s(surface, tol);
        if (const std::optional<WholeRectangle> band = whole_band(m, domain, s, surface, tol)) {
            FaceTriangulation out = untriangulated(f, std::move(domain));
            out.band = *band;
            return out;
        }
    }
    // A plane, cylinder or cone face is integrated along its boundary (green_rule),
    // untriangulated, wherever its loops bound it as they run (a cone's on one side of its
    // apex).
    if (domain.ok() && by_boundary_kind(surface, domain, tol) && bounds_as_written(domain, tol)) {
        FaceTriangulation out = untriangulated(f, std::move(domain));
        out.by_boundary = true;
        return out;
    }
    // A B-spline face whose domain is, or lies close beside, a rectangle is integrated by the
    // rectangle's knot cells (integrate): no triangles.
    if (domain.ok() && std::holds_alternative<BSplineSurface>(surface)) {
        const detail::FaceSurface s(surface, tol);
        std::optional<FaceTriangulation::Band> rectangle;
        const std::optional<WholeRectangle> whole = whole_rectangle(m, domain, s, surface, tol);
        if (whole) {
            rectangle = *whole;
        } else if (const auto near = near_rectangle(m, domain, s, surface,
                                                    knot_lines(surface, s.periods(), tol), tol)) {
            rectangle = FaceTriangulation::Band{near->lo, near->hi, 0.0};
        }
        if (rectangle) {
            FaceTriangulation out = untriangulated(f, std::move(domain));
            out.cells = *rectangle;
            out.cells_whole = whole.has_value();
            return out;
        }
    }
    return triangulate_domain(m, f, std::move(domain), sampling, tol);
}

MassTable face_mass_table(const Model& m, std::span<const FaceId> faces, const Tolerance& tol,
                          const MassOptions& options) {
    MassTable table;
    table.faces.reserve(faces.size());
    const ModelSampling sampling = detail::mass_sampling(m, faces, tol, options);
    const Point3 ref = detail::reference_point(sampling, faces, m);
    const double size = options.model_size > 0.0 ? options.model_size : model_size(m);
    for (const FaceId f : faces) {
        const FaceTriangulation tri = detail::quadrature_triangulation(m, f, sampling, tol);
        table.faces.push_back(detail::measure_face(m, f, tri, sampling, ref, tol, options, size));
    }
    table.total = detail::total_of(table.faces, ref);
    return table;
}

MassProperties shell_mass_properties(const Model& m, ShellId shell, const Tolerance& tol,
                                     const MassOptions& options) {
    const std::vector<FaceId> faces = shell_faces(m, shell);
    return face_mass_properties(m, faces, tol, options);
}

MassProperties solid_mass_properties(const Model& m, SolidId solid, const Tolerance& tol,
                                     const MassOptions& options) {
    return solid_mass_table(m, solid, tol, options).total;
}

MassTable solid_mass_table(const Model& m, SolidId solid, const Tolerance& tol,
                           const MassOptions& options) {
    std::vector<FaceId> faces;
    for (const ShellId sh : solid_shells(m, solid)) {
        for (const FaceId f : shell_faces(m, sh)) {
            faces.push_back(f);
        }
    }
    return face_mass_table(m, faces, tol, options);
}

std::optional<double> face_area(const Model& m, FaceId face, const Tolerance& tol,
                                const MassOptions& options) {
    const FaceId one[] = {face};
    const MassProperties mp = face_mass_properties(m, one, tol, options);
    if (!mp.ok()) {
        return std::nullopt;
    }
    return mp.area;
}

std::vector<std::optional<double>> face_areas(const Model& m, std::span<const FaceId> faces,
                                              const Tolerance& tol, const MassOptions& options) {
    const ModelSampling sampling = detail::mass_sampling(m, faces, tol, options);
    const Point3 ref = detail::reference_point(sampling, faces, m);
    std::vector<std::optional<double>> out;
    out.reserve(faces.size());
    for (const FaceId f : faces) {
        const FaceTriangulation tri = detail::quadrature_triangulation(m, f, sampling, tol);
        const FaceIntegrals fi = integrate_face(m, tri, sampling, ref, tol, options.gauss_points);
        out.push_back(fi.ok() ? std::optional<double>(fi.area) : std::nullopt);
    }
    return out;
}

std::optional<double> shell_volume(const Model& m, ShellId shell, const Tolerance& tol) {
    MassOptions opt;
    opt.orient_by_loops = false;
    const MassProperties mp = shell_mass_properties(m, shell, tol, opt);
    if (!mp.ok() || mp.faces == 0) {
        return std::nullopt;
    }
    return mp.volume;
}

}  // namespace brepscope::analysis::measures
