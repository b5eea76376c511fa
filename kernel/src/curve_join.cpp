#include "brepscope/kernel/curve_join.hpp"

#include <algorithm>
#include <vector>

#include "brepscope/kernel/nurbs_construction.hpp"

namespace brepscope {

namespace {

using Homogeneous = Eigen::Vector4d;  // (w x, w y, w z, w)

// One rational Bézier segment over a parameter span of the given length.
struct Bezier {
    std::vector<Homogeneous> poles;
    double span = 0.0;
    int degree() const { return static_cast<int>(poles.size()) - 1; }
};

Homogeneous lift(const Point3& p, double w) {
    return {w * p.x(), w * p.y(), w * p.z(), w};
}

Point3 project(const Homogeneous& h) {
    return h.head<3>() / h.w();
}

// The Bézier segments of a clamped B-spline between parameters lo < hi: knots raised to
// full multiplicity at lo, hi and every knot between, then the pole runs cut out.
std::optional<std::vector<Bezier>> bezier_segments(const BSplineCurve& c, double lo, double hi,
                                                   const Tolerance& tol) {
    if (c.is_periodic()) {
        return std::nullopt;
    }
    const int p = c.degree();
    BSplineCurve b = c;
    std::vector<double> cuts = {lo, hi};
    for (const double k : c.knots()) {
        if (k > lo && k < hi) {
            cuts.push_back(k);
        }
    }
    std::sort(cuts.begin(), cuts.end());
    for (const double t : cuts) {
        b = b.insert_knot(t, p, tol);
    }
    std::vector<Bezier> out;
    const std::vector<double>& kn = b.knots();
    const std::size_t deg = static_cast<std::size_t>(p);
    // Span i (kn[i], kn[i + 1]) of a clamped spline is shaped by poles i - p .. i.
    for (std::size_t i = deg; i + deg + 1 < kn.size(); ++i) {
        const double a = kn[i], z = kn[i + 1];
        if (!(z > a) || z <= lo + tol.parametric() || a >= hi - tol.parametric()) {
            continue;
        }
        Bezier seg;
        seg.span = z - a;
        for (std::size_t j = i - deg; j <= i; ++j) {
            seg.poles.push_back(lift(b.poles()[j], b.weight(j)));
        }
        out.push_back(std::move(seg));
    }
    if (out.empty()) {
        return std::nullopt;
    }
    return out;
}

// The segments of one piece, in the order it runs.
std::optional<std::vector<Bezier>> piece_segments(const CurvePiece& pc, const Tolerance& tol) {
    const double lo = pc.range.lo, hi = pc.range.hi;
    if (!(hi > lo)) {
        return std::nullopt;
    }
    std::optional<std::vector<Bezier>> segs;
    if (const auto* l = std::get_if<Line>(pc.curve)) {
        segs = std::vector<Bezier>{Bezier{{lift(l->point(lo), 1.0), lift(l->point(hi), 1.0)}, hi - lo}};
    } else if (const auto* b = std::get_if<BSplineCurve>(pc.curve)) {
        segs = bezier_segments(*b, lo, hi, tol);
    } else {
        // A circle or ellipse arc: the unit circle's rational quadratic arc, mapped by the
        // conic's affine placement (rational B-splines are affinely invariant).
        Frame frame;
        double a = 0.0, bb = 0.0;
        if (const auto* ci = std::get_if<Circle>(pc.curve)) {
            frame = ci->frame();
            a = bb = ci->radius();
        } else if (const auto* el = std::get_if<Ellipse>(pc.curve)) {
            frame = el->frame();
            a = el->semi_axis_1();
            bb = el->semi_axis_2();
        } else {
            return std::nullopt;
        }
        BSplineCurve arc = nurbs_arc(Frame(), 1.0, lo, hi, tol);
        std::vector<Point3> poles;
        for (const Point3& q : arc.poles()) {
            poles.push_back(frame.to_world(Vector3(a * q.x(), bb * q.y(), 0.0)));
        }
        arc = BSplineCurve(2, arc.knots(), std::move(poles), arc.weights());
        segs = bezier_segments(arc, arc.range().lo, arc.range().hi, tol);
        if (segs) {
            // Shares of the angle range, so each piece keeps its own length of parameter.
            for (Bezier& s : *segs) {
                s.span *= (hi - lo) / arc.range().length();
            }
        }
    }
    if (segs && pc.reversed) {
        std::reverse(segs->begin(), segs->end());
        for (Bezier& s : *segs) {
            std::reverse(s.poles.begin(), s.poles.end());
        }
    }
    return segs;
}

// Raises a Bézier segment's degree by one (in homogeneous coordinates, exact).
void elevate(Bezier& b) {
    const int p = b.degree();
    std::vector<Homogeneous> q(static_cast<std::size_t>(p) + 2);
    q.front() = b.poles.front();
    q.back() = b.poles.back();
    for (int i = 1; i <= p; ++i) {
        const double a = static_cast<double>(i) / (p + 1);
        q[static_cast<std::size_t>(i)] =
            a * b.poles[static_cast<std::size_t>(i - 1)] + (1.0 - a) * b.poles[static_cast<std::size_t>(i)];
    }
    b.poles = std::move(q);
}

}  // namespace

std::optional<BSplineCurve> join_curves(std::span<const CurvePiece> pieces, const Tolerance& tol) {
    std::vector<Bezier> all;
    bool rational = false;
    for (const CurvePiece& pc : pieces) {
        if (pc.curve == nullptr) {
            return std::nullopt;
        }
        const auto* bs = std::get_if<BSplineCurve>(pc.curve);
        rational = rational || (bs ? bs->is_rational() : !std::holds_alternative<Line>(*pc.curve));
        auto segs = piece_segments(pc, tol);
        if (!segs) {
            return std::nullopt;
        }
        if (!all.empty() &&
            !tol.same_point(project(all.back().poles.back()), project(segs->front().poles.front()))) {
            return std::nullopt;
        }
        all.insert(all.end(), segs->begin(), segs->end());
    }
    if (all.empty()) {
        return std::nullopt;
    }
    int q = 1;
    for (const Bezier& b : all) {
        q = std::max(q, b.degree());
    }
    for (Bezier& b : all) {
        while (b.degree() < q) {
            elevate(b);
        }
    }
    // Join: each segment's weights scaled (which leaves a rational curve unchanged) so its
    // first weight is its predecessor's last; the joint pole is the predecessor's.
    std::vector<Point3> poles;
    std::vector<double> weights;
    std::vector<double> knots(static_cast<std::size_t>(q) + 1, 0.0);
    double t = 0.0;
    for (std::size_t k = 0; k < all.size(); ++k) {
        Bezier& b = all[k];
        std::size_t from = 0;
        if (k > 0) {
            const double scale = all[k - 1].poles.back().w() / b.poles.front().w();
            for (Homogeneous& h : b.poles) {
                h *= scale;
            }
            b.poles.front() = all[k - 1].poles.back();
            from = 1;
        }
        for (std::size_t i = from; i < b.poles.size(); ++i) {
            poles.push_back(project(b.poles[i]));
            weights.push_back(b.poles[i].w());
        }
        t += b.span;
        knots.insert(knots.end(), k + 1 < all.size() ? static_cast<std::size_t>(q)
                                                    : static_cast<std::size_t>(q) + 1,
                     t);
    }
    if (!rational) {
        weights.clear();
    }
    return BSplineCurve(q, std::move(knots), std::move(poles), std::move(weights));
}

}  // namespace brepscope
