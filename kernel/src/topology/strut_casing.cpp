#include "brepscope/kernel/topology/strut_casing.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "brepscope/kernel/geometry_error.hpp"
#include "shell_assembler.hpp"

namespace brepscope::topology {

namespace {

constexpr double kPi = std::numbers::pi;

void check_spec(const StrutCasingSpec& s) {
    const bool radii = 0.0 < s.r0 && s.r0 < s.r1 && s.r1 < s.r2 && s.r2 < s.r3;
    const bool section = 0.0 < s.void_half_width && s.void_half_width < s.strut_half_width &&
                         0.0 < s.void_half_height && s.void_half_height < s.strut_half_height &&
                         2.0 * s.strut_half_height < s.height && s.strut_half_width < s.r1;
    if (!radii || !section || s.struts < 2) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "strut casing needs 0 < r0 < r1 < r2 < r3, a void inside the strut "
                            "inside the rings' height, and at least 2 struts");
    }
    // A strut's root on r1 spans asin(w / r1) either side of its centre; the seam, half a
    // sector away, must stay clear.
    if (!(std::asin(s.strut_half_width / s.r1) < kPi / s.struts)) {
        throw GeometryError(GeometryErrorKind::invalid_parameter,
                            "struts too wide for their sector");
    }
}

// The four corners of a rectangle (half widths w, h about z = zc) where it crosses the
// cylinder of radius r, in strut 0's frame: (−y, low), (+y, low), (+y, high), (−y, high).
std::array<Vector3, 4> crossing(double r, double w, double zc, double h) {
    const double x = std::sqrt(r * r - w * w);
    return {Vector3(x, -w, zc - h), Vector3(x, w, zc - h), Vector3(x, w, zc + h),
            Vector3(x, -w, zc + h)};
}

}  // namespace

SolidId make_strut_casing(Model& m, const Frame& frame, const StrutCasingSpec& s,
                          const BuildOptions& options) {
    check_spec(s);
    detail::ShellAssembler as(m, frame, options);
    const double H = s.height, zc = H / 2;
    const double seam_angle = kPi / s.struts;
    const Vector3 seam_dir(std::cos(seam_angle), std::sin(seam_angle), 0.0);
    auto axis_frame = [&](double z) {
        return Frame(as.world(Vector3(0, 0, z)), frame.z(), as.world_dir(seam_dir));
    };

    // Rings: per radius a bottom and a top circle through the seam vertices, and the seam.
    struct Band {
        VertexId bottom_v, top_v;
        EdgeId bottom, top, seam;
    };
    auto band = [&](double r) {
        Band b;
        b.bottom_v = as.new_vertex(r * seam_dir);
        b.top_v = as.new_vertex(r * seam_dir + Vector3(0, 0, H));
        b.bottom = as.curve_edge(b.bottom_v, b.bottom_v, Circle(axis_frame(0.0), r), {0, 2 * kPi});
        b.top = as.curve_edge(b.top_v, b.top_v, Circle(axis_frame(H), r), {0, 2 * kPi});
        b.seam = as.line(b.bottom_v, b.top_v);
        return b;
    };
    const Band b0 = band(s.r0), b1 = band(s.r1), b2 = band(s.r2), b3 = band(s.r3);

    // Per strut: the root outlines on r1 and r2, the void's end on r1 and mouth on r3.
    struct Strut {
        std::array<VertexId, 4> root1, root2, end1, mouth3;
        double angle = 0.0;
    };
    std::vector<Strut> struts(static_cast<std::size_t>(s.struts));
    for (int k = 0; k < s.struts; ++k) {
        Strut& st = struts[static_cast<std::size_t>(k)];
        st.angle = 2.0 * kPi * k / s.struts;
        const Eigen::AngleAxisd turn(st.angle, Vector3::UnitZ());
        auto corners = [&](double r, double w, double h) {
            std::array<VertexId, 4> v;
            const std::array<Vector3, 4> p = crossing(r, w, zc, h);
            for (std::size_t i = 0; i < 4; ++i)
                v[i] = as.new_vertex(turn * p[i]);
            // Outline: verticals at ±y, arcs about the axis at the low and high z.
            as.arc(v[0], v[1], Vector3(0, 0, zc - h));
            as.line(v[1], v[2]);
            as.arc(v[3], v[2], Vector3(0, 0, zc + h));
            as.line(v[0], v[3]);
            return v;
        };
        st.root1 = corners(s.r1, s.strut_half_width, s.strut_half_height);
        st.root2 = corners(s.r2, s.strut_half_width, s.strut_half_height);
        st.end1 = corners(s.r1, s.void_half_width, s.void_half_height);
        st.mouth3 = corners(s.r3, s.void_half_width, s.void_half_height);
        for (std::size_t i = 0; i < 4; ++i) {
            as.line(st.root1[i], st.root2[i]);  // the strut's long edges
            as.line(st.end1[i], st.mouth3[i]);  // the void's
        }
    }

    // Ring faces. A band's loop runs along its bottom circle, up the seam, back along the
    // top circle and down, counter-clockwise about the face normal: forward for a normal
    // away from the axis, backward for one towards it.
    auto band_loop = [](const Band& b, bool outward) {
        return LoopSpec{{{b.bottom, outward, std::nullopt},
                         {b.seam, true, std::nullopt},
                         {b.top, !outward, std::nullopt},
                         {b.seam, false, std::nullopt}},
                        true};
    };
    auto band_face = [&](const Band& b, double r, bool outward,
                         const std::vector<std::array<VertexId, 4>>& holes, double angle_sign) {
        const CylindricalSurface cyl(axis_frame(0.0), r);
        std::vector<LoopSpec> loops = {band_loop(b, outward)};
        for (std::size_t k = 0; k < holes.size(); ++k) {
            const double a = struts[k].angle;
            const Vector3 radial(angle_sign * std::cos(a), angle_sign * std::sin(a), 0.0);
            loops.push_back(as.cycle_loop(cyl, {holes[k].begin(), holes[k].end()}, radial, false));
        }
        as.face_from_loops(cyl, outward, loops);
    };
    auto annulus = [&](const Band& outer, const Band& inner, bool top) {
        const Plane p(Frame(as.world(Vector3(0, 0, top ? H : 0.0)), top ? frame.z() : -frame.z(),
                            as.world_dir(seam_dir)));
        const EdgeId o = top ? outer.top : outer.bottom, i = top ? inner.top : inner.bottom;
        const std::vector<LoopSpec> loops = {LoopSpec{{{o, top, std::nullopt}}, true},
                                             LoopSpec{{{i, !top, std::nullopt}}, false}};
        as.face_from_loops(p, true, loops);
    };
    std::vector<std::array<VertexId, 4>> roots1, roots2, mouths;
    for (const Strut& st : struts) {
        roots1.push_back(st.root1);
        roots2.push_back(st.root2);
        mouths.push_back(st.mouth3);
    }
    band_face(b0, s.r0, false, {}, -1.0);
    annulus(b1, b0, false);
    annulus(b1, b0, true);
    band_face(b1, s.r1, true, roots1, 1.0);
    band_face(b2, s.r2, false, roots2, -1.0);
    band_face(b3, s.r3, true, mouths, 1.0);
    annulus(b3, b2, false);
    annulus(b3, b2, true);

    // Strut and void faces: planes through their long edges, and the void's end on r1.
    for (const Strut& st : struts) {
        const Eigen::AngleAxisd turn(st.angle, Vector3::UnitZ());
        const Vector3 y = turn * Vector3::UnitY(), x = turn * Vector3::UnitX();
        const Vector3 z = Vector3::UnitZ();
        auto plane = [&](VertexId at, const Vector3& normal, const Vector3& along) {
            return Plane(Frame(m.vertex(at).point, as.world_dir(normal), as.world_dir(along)));
        };
        // A wall between outlines a (inner radius) and b (outer): corners i and j of each.
        auto wall = [&](const std::array<VertexId, 4>& a, const std::array<VertexId, 4>& b,
                        std::size_t i, std::size_t j, const Vector3& out) {
            as.face(plane(a[i], out, x), {a[i], b[i], b[j], a[j]}, out);
        };
        wall(st.root1, st.root2, 1, 2, y);   // side +y
        wall(st.root1, st.root2, 3, 2, z);   // top
        wall(st.root1, st.root2, 0, 3, -y);  // side −y
        wall(st.root1, st.root2, 0, 1, -z);  // bottom
        // The void's walls face into it.
        wall(st.end1, st.mouth3, 1, 2, -y);
        wall(st.end1, st.mouth3, 3, 2, -z);
        wall(st.end1, st.mouth3, 0, 3, y);
        wall(st.end1, st.mouth3, 0, 1, z);
        as.face(CylindricalSurface(axis_frame(0.0), s.r1), {st.end1.begin(), st.end1.end()}, x);
    }
    return as.solid();
}

}  // namespace brepscope::topology
