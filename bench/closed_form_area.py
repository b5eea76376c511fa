#!/usr/bin/env python3
"""The area of a STEP face read straight from the file, by a method independent of both
brepscope's and Open CASCADE's surface quadratures, to decide a disagreement on such a face.
Standard library only.

  closed_form_area.py FILE ID...      (ID: the ADVANCED_FACE's #id, with or without '#')

Planar faces bounded by lines, circular arcs and degree-1 B-spline polylines (a closed form;
a B-spline surface whose poles all lie in one plane counts as that plane), full extrusions of a
circle between two closed edges (the seam's length times the integral of |C'(t) x d| round the
circle), spherical faces bounded by circular arcs (Gauss-Bonnet), toroidal faces whose loops
stay inside one period (Green's theorem in the torus's angles, along the file's circles and
B-splines), and full surfaces of
revolution (Pappus's theorem: 2 pi times the integral of the distance to the axis along the
profile, in closed form for a line or a circle, by Gauss-Legendre per knot span for a
non-rational B-spline profile; a B-spline profile swept part way round, between two parallels,
by the same integral times the angle its parallels' arcs sweep), and cylindrical faces bounded
by lines, circles and ellipses (Green's theorem in the cylinder's angle and height, Gauss-
Legendre along each curve). A loop with an edge left out (two edges in a row that do not
meet) is closed only along an ellipse the file's geometry gives: for a planar face, where the
cylinder of another face with both of the gap's vertices cuts the plane; for a cylindrical
face, where another face's plane cuts the cylinder; the shorter arc between the vertices.

Green's theorem on each loop, in the plane's own (x, y) frame: a line from p0 to p1 gives
(p0 x p1) / 2, an arc of centre c and radius r swept through the signed angle D gives
(c x (p1 - p0) + r^2 D) / 2. The face's area is the largest loop's |area| minus the others'
(holes do not nest in a face). A surface of revolution counts when its loops go all the way
round: one seam edge (twice in a loop), every other edge a closed circle; the seam edge's own
curve, between its vertices, is the profile. Lengths are in the file's units. Anything else is
reported as not covered.

One file on purpose: it is the independent second method, so it shares no code with brepscope
and needs nothing but Python to run beside the STEP file it checks."""

import bisect
import math
import re
import sys


def parse(path):
    text = open(path, encoding="latin-1").read()
    data = text[text.index("DATA;"):]
    ents = {}
    for m in re.finditer(r"#(\d+)\s*=\s*(.*?);\s*(?=#\d+\s*=|ENDSEC)", data, re.S):
        ents[int(m.group(1))] = re.sub(r"\s+", " ", m.group(2)).strip()
    return ents


def kind(e):
    return e[: e.index("(")].strip()


def refs(e):
    return [int(x) for x in re.findall(r"#(\d+)", e)]


def numbers(e):
    return [float(x) for x in re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?", e)]


class Step:
    def __init__(self, path):
        self.e = parse(path)

    def point(self, i):
        e = self.e[i]
        return numbers(e[e.index("(", e.index("(") + 1):])[:3]

    def direction(self, i):
        return self.point(i)

    def placement(self, i):
        r = refs(self.e[i])
        z = self.direction(r[1]) if len(r) > 1 else [0.0, 0.0, 1.0]
        x = self.direction(r[2]) if len(r) > 2 else None
        return self.point(r[0]), norm(z), x

    def vertex(self, i):
        return self.point(refs(self.e[i])[0])


def sub(a, b):
    return [a[k] - b[k] for k in range(3)]


def dot(a, b):
    return sum(a[k] * b[k] for k in range(3))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm_len(a):
    return math.sqrt(dot(a, a))


def norm(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


# Gauss-Legendre nodes and weights on [-1, 1], 20 points: exact to 1e-15 on the smooth
# integrand of one knot span.
class Circle:
    """A CIRCLE entity: centre, unit axis, the in-plane frame (x, y) and radius; points,
    tangents (d/dt) and the angle of a point about the centre, all in that frame."""

    def __init__(self, s, c):
        self.centre, self.axis, x = s.placement(refs(s.e[c])[0])
        self.axis = norm(self.axis)
        self.x = norm(sub(x, [dot(x, self.axis) * q for q in self.axis]))
        self.y = cross(self.axis, self.x)
        self.radius = numbers(s.e[c].split(",")[-1])[0]

    def point(self, t):
        return [self.centre[q] + self.radius * (math.cos(t) * self.x[q] + math.sin(t) * self.y[q])
                for q in range(3)]

    def tangent(self, t):
        return [self.radius * (-math.sin(t) * self.x[q] + math.cos(t) * self.y[q])
                for q in range(3)]

    def angle(self, p):
        w = sub(p, self.centre)
        return math.atan2(dot(w, self.y), dot(w, self.x))


def coedges(s, loop):
    """Each ORIENTED_EDGE of an EDGE_LOOP as (forward, start vertex, end vertex, curve id,
    the edge's same_sense, the curve's entity text)."""
    for oe in refs(loop):
        o = s.e[oe]
        ec = s.e[refs(o)[-1]]
        v0, v1, c = refs(ec)[:3]
        yield (o.rstrip(")").rstrip().endswith(".T."), v0, v1, c,
               ec.rstrip(")").rstrip().endswith(".T."), s.e[c])


def _gauss(n=20):
    xs, ws = [], []
    for i in range(1, n + 1):
        x = math.cos(math.pi * (i - 0.25) / (n + 0.5))
        for _ in range(100):
            p0, p1 = 1.0, x
            for k in range(2, n + 1):
                p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
            dp = n * (x * p1 - p0) / (x * x - 1)
            dx = p1 / dp
            x -= dx
            if abs(dx) < 1e-16:
                break
        xs.append(x)
        ws.append(2 / ((1 - x * x) * dp * dp))
    return list(zip(xs, ws))


GAUSS = _gauss()


def bspline_profile(s, c):
    """(point(t), derivative(t), [knot spans]) of a non-rational B_SPLINE_CURVE_WITH_KNOTS."""
    e = s.e[c]
    if kind(e) != "B_SPLINE_CURVE_WITH_KNOTS":
        return None
    head, rest = e.split("(", 1)
    degree = int(numbers(rest.split(",", 2)[1])[0])
    poles = [s.point(i) for i in refs(e)]
    groups = re.findall(r"\(([^()#]*)\)", e)
    mults = [int(float(x)) for x in groups[-2].split(",")]
    knots = [float(x) for x in groups[-1].split(",")]
    U = [k for k, m in zip(knots, mults) for _ in range(m)]
    n = len(poles)
    if len(U) != n + degree + 1:
        return None

    def deboor(t, P, p, UU):
        # The span UU[k] <= t < UU[k + 1], p <= k < len(P) (the last one at the end).
        k = max(p, min(len(P) - 1, bisect.bisect_right(UU, t, p, len(P)) - 1))
        d = [list(P[j + k - p]) for j in range(p + 1)]
        for r_ in range(1, p + 1):
            for j in range(p, r_ - 1, -1):
                den = UU[j + 1 + k - r_] - UU[j + k - p]
                al = (t - UU[j + k - p]) / den if den else 0.0
                d[j] = [(1 - al) * d[j - 1][q] + al * d[j][q] for q in range(3)]
        return d[p]

    dP = [[degree * (poles[i + 1][q] - poles[i][q]) / (U[i + degree + 1] - U[i + 1])
           if U[i + degree + 1] > U[i + 1] else 0.0 for q in range(3)] for i in range(n - 1)]
    dU = U[1:-1]
    spans = [(knots[i], knots[i + 1]) for i in range(len(knots) - 1) if knots[i + 1] > knots[i]]
    return (lambda t: deboor(t, poles, degree, U), lambda t: deboor(t, dP, degree - 1, dU), spans)


def profile_moment(s, c, A, d):
    """The integral of the distance to the axis (A, d) along the whole of the non-rational
    B-spline curve #c (Gauss-Legendre per knot span), with its two end points; or None."""
    prof = bspline_profile(s, c)
    if prof is None:
        return None
    point, deriv, spans = prof

    def rho(p):
        w = sub(p, A)
        return math.sqrt(max(0.0, dot(w, w) - dot(w, d) ** 2))

    total = 0.0
    for a, b in spans:
        for gx, gw in GAUSS:
            t = (a + b) / 2 + gx * (b - a) / 2
            dp = deriv(t)
            total += gw * (b - a) / 2 * rho(point(t)) * math.sqrt(dot(dp, dp))
    return total, point(spans[0][0]), point(spans[-1][1])


def partial_revolution_area(s, surface, A, d, edges):
    """The whole profile swept through an angle: four edges, two parallels (arcs about the
    axis) and two copies of the profile between their ends. Pappus: the angle times the
    integral of the distance to the axis along the profile."""
    got = profile_moment(s, refs(surface)[0], A, d)
    if got is None:
        return None, "partial revolution of a profile that is no B-spline"
    moment, e0, e1 = got

    def rz(p):  # (distance to the axis, height along it)
        w = sub(p, A)
        h = dot(w, d)
        return math.sqrt(max(0.0, dot(w, w) - h * h)), h

    ends = {tuple(round(q, 9) for q in rz(e0)), tuple(round(q, 9) for q in rz(e1))}
    parallels = []
    for ec in edges:
        v0, v1, c = refs(s.e[ec])[:3]
        curve = s.e[c]
        if kind(curve) == "CIRCLE":
            centre, z, _ = s.placement(refs(curve)[0])
            off = sub(centre, A)
            if (abs(abs(dot(norm(z), d)) - 1) < 1e-9 and
                    math.sqrt(max(0.0, dot(off, off) - dot(off, d) ** 2)) < 1e-9 * (1 + norm_len(off))):
                parallels.append((ec, v0, v1))
                continue
        # A meridian: its ends must be the profile's.
        if {tuple(round(q, 9) for q in rz(s.vertex(v0))),
                tuple(round(q, 9) for q in rz(s.vertex(v1)))} != ends:
            return None, "an edge that is neither a parallel nor the whole profile"
    if len(parallels) != 2 or len(edges) != 4:
        return None, "not two parallels and two profiles"
    # The angle between the two profile copies: the sweep of a parallel's arc, from its
    # start vertex to its end along the circle (counter-clockwise about the circle's axis
    # when the edge runs with its curve).
    ec, v0, v1 = next((p for p in parallels if rz(s.vertex(p[1]))[0] > 1e-9), parallels[0])
    c = Circle(s, refs(s.e[ec])[2])
    t0, t1 = c.angle(s.vertex(v0)), c.angle(s.vertex(v1))
    same = s.e[ec].rstrip(")").rstrip().endswith(".T.")
    angle = ((t1 - t0) if same else (t0 - t1)) % (2 * math.pi)
    if v0 == v1 or angle < 1e-12:
        return None, "a parallel that is a whole circle"
    return angle * moment, "Pappus, partial revolution of a B-spline profile"


def revolution_area(s, face_id, face, surface):
    axis_e = s.e[refs(surface)[-1]]
    ar = refs(axis_e)
    A = s.point(ar[0])
    d = norm(s.direction(ar[1]))
    counts = {}
    for b in refs(face)[:-1]:
        loop = s.e[refs(s.e[b])[0]]
        if kind(loop) == "VERTEX_LOOP":
            continue
        for oe in refs(loop):
            ec = refs(s.e[oe])[-1]
            counts[ec] = counts.get(ec, 0) + 1
    seams = [ec for ec, n in counts.items() if n == 2]
    if not seams:
        return partial_revolution_area(s, surface, A, d, list(counts))
    if len(seams) != 1:
        return None, "not one seam edge"
    for ec, n in counts.items():
        v0, v1, c = refs(s.e[ec])[:3]
        if ec != seams[0] and (v0 != v1 or kind(s.e[c]) != "CIRCLE"):
            return None, "an edge that is not a closed circle"
        if ec != seams[0]:
            # A parallel: a circle about the axis. A closed circle that is not (a copy of a
            # profile circle, the seam then a parallel arc: a bend swept part way round) is
            # not a full revolution.
            centre, z, _ = s.placement(refs(s.e[c])[0])
            off = sub(centre, A)
            if (abs(abs(dot(norm(z), d)) - 1) > 1e-9 or
                    math.sqrt(max(0.0, dot(off, off) - dot(off, d) ** 2)) > 1e-9 * (1 + norm_len(off))):
                return None, "a closed edge that is not a parallel of the revolution"
    v0, v1, c = refs(s.e[seams[0]])[:3]
    P0, P1 = s.vertex(v0), s.vertex(v1)

    def rho(p):
        w = sub(p, A)
        return math.sqrt(max(0.0, dot(w, w) - dot(w, d) ** 2))

    # The surface's own profile when it is a B-spline (the seam edge's curve may be the circle
    # it approximates); else the seam edge's curve, which gives the range too.
    swept = refs(surface)[0]
    if kind(s.e[swept]) == "B_SPLINE_CURVE_WITH_KNOTS":
        c = swept
    curve = s.e[c]
    k = kind(curve)
    if k == "LINE":
        return 2 * math.pi * math.dist(P0, P1) * (rho(P0) + rho(P1)) / 2, "Pappus, line"
    if k == "CIRCLE":
        circ = Circle(s, c)
        t0, t1 = circ.angle(P0), circ.angle(P1)
        same = s.e[seams[0]].rstrip(")").rstrip().endswith(".T.")
        if not same:
            t0, t1 = t1, t0
        sweep = (t1 - t0) % (2 * math.pi)
        pts, R = circ.point, circ.radius
        total, n = 0.0, 64
        for i in range(n):  # rho is smooth along the arc unless it meets the axis
            a, b = t0 + sweep * i / n, t0 + sweep * (i + 1) / n
            for gx, gw in GAUSS:
                total += gw * (b - a) / 2 * rho(pts((a + b) / 2 + gx * (b - a) / 2)) * R
        return 2 * math.pi * total, "Pappus, circle"
    got = profile_moment(s, c, A, d)
    if got is None:
        return None, f"profile {k}"
    total, e0, e1 = got
    if not ({tuple(round(q, 6) for q in P0), tuple(round(q, 6) for q in P1)} ==
            {tuple(round(q, 6) for q in p) for p in (e0, e1)}):
        return None, "seam is part of its B-spline only"
    return 2 * math.pi * total, "Pappus, B-spline profile, Gauss-Legendre"


def extrusion_area(s, face, surface):
    """A full surface of linear extrusion of a circle, between two closed edges and along
    one seam line twice: the seam's length times the integral of |C'(t) x d| round the
    circle (a smooth periodic integrand: the trapezoidal rule converges geometrically)."""
    basis = s.e[refs(surface)[0]]
    if kind(basis) != "CIRCLE":
        return None, f"extrusion of {kind(basis)}"
    vec = s.e[refs(surface)[1]]
    d = norm(s.direction(refs(vec)[0]))
    counts = {}
    for b in refs(face)[:-1]:
        loop = s.e[refs(s.e[b])[0]]
        if kind(loop) == "VERTEX_LOOP":
            return None, "a vertex loop"
        for oe in refs(loop):
            ec = refs(s.e[oe])[-1]
            counts[ec] = counts.get(ec, 0) + 1
    seams = [ec for ec, n in counts.items() if n == 2]
    closed = [ec for ec, n in counts.items() if n == 1]
    if len(seams) != 1 or len(closed) != 2 or len(counts) != 3:
        return None, "not one seam between two closed edges"
    circ = Circle(s, refs(surface)[0])
    radius = circ.radius
    for ec in closed:
        v0, v1, c = refs(s.e[ec])[:3]
        if v0 != v1 or kind(s.e[c]) != "CIRCLE" or abs(
                numbers(s.e[c].split(",")[-1])[0] - radius) > 1e-12 * radius:
            return None, "a closed edge that is not a copy of the extruded circle"
    v0, v1, c = refs(s.e[seams[0]])[:3]
    if kind(s.e[c]) != "LINE":
        return None, "seam is not a line"
    seam = sub(s.vertex(v1), s.vertex(v0))
    if norm_len(cross(norm(seam), d)) > 1e-9:
        return None, "seam not along the extrusion"
    n = 4096
    total = 0.0
    for i in range(n):
        total += norm_len(cross(circ.tangent(2 * math.pi * i / n), d))
    return norm_len(seam) * total * 2 * math.pi / n, "extruded circle, trapezoidal rule"


def sphere_area(s, face, surface):
    """A spherical face bounded by circular arcs, by the Gauss-Bonnet theorem: the sphere's
    curvature 1/R^2 times the area, plus the boundary's geodesic curvature (constant along a
    circle of radius r on the sphere, sqrt(R^2 - r^2) / (R r)) and the turning at its
    vertices, make 2 pi chi (chi = 2 - the number of loops)."""
    C, _, _ = s.placement(refs(surface)[0])
    R = numbers(surface.split(",")[-1])[0]
    sense = face.rstrip(")").rstrip().endswith(".T.")
    loops = [b for b in refs(face)[:-1]]
    geodesic, turning = 0.0, 0.0
    for b in loops:
        bound = s.e[b]
        loop = s.e[refs(bound)[0]]
        if kind(loop) != "EDGE_LOOP":
            return None, "a vertex loop on a sphere"
        flip = not bound.rstrip(")").rstrip().endswith(".T.")
        arcs = []  # (start, end, centre, axis, radius, forward along the circle, closed)
        for forward, v0, v1, c, same, curve in coedges(s, loop):
            if kind(curve) != "CIRCLE":
                return None, f"edge curve {kind(curve)} on a sphere"
            centre, axis, _ = s.placement(refs(curve)[0])
            r = numbers(curve.split(",")[-1])[0]
            if abs(dot(sub(centre, C), sub(centre, C)) + r * r - R * R) > 1e-9 * R * R:
                return None, "a circle off the sphere"
            a, b2 = (v0, v1) if forward else (v1, v0)
            arcs.append((s.vertex(a), s.vertex(b2), centre, norm(axis), r, same == forward,
                         v0 == v1))
        if flip:
            arcs = [(e1, e0, c, ax, r, not f, cl) for (e0, e1, c, ax, r, f, cl) in reversed(arcs)]

        def normal(p):
            n = norm(sub(p, C))
            return n if sense else [-q for q in n]

        def tangent(p, centre, axis, ccw):
            t = norm(cross(axis, sub(p, centre)))
            return t if ccw else [-q for q in t]

        for k, (p0, p1, centre, axis, r, ccw, closed) in enumerate(arcs):
            x = norm(sub(p0, centre))
            y = cross(axis, x)
            sweep = math.atan2(dot(sub(p1, centre), y), dot(sub(p1, centre), x))
            sweep = sweep % (2 * math.pi) if ccw else (-sweep) % (2 * math.pi)
            if closed or sweep < 1e-12:
                sweep = 2 * math.pi
            mid_angle = sweep / 2 if ccw else -sweep / 2
            m = [centre[q] + r * (math.cos(mid_angle) * x[q] + math.sin(mid_angle) * y[q])
                 for q in range(3)]
            t = tangent(m, centre, axis, ccw)
            left = cross(normal(m), t)
            towards_centre = norm(sub(centre, m)) if r > 0 else [0.0, 0.0, 0.0]
            geodesic += sweep * dot(towards_centre, left)  # (1/r) (N . L) times the length r sweep
            # Turning into the next arc at this arc's end.
            nxt = arcs[(k + 1) % len(arcs)]
            t_in = tangent(p1, centre, axis, ccw)
            t_out = tangent(nxt[0], nxt[2], nxt[3], nxt[5])
            n = normal(p1)
            if len(arcs) > 1 or not closed:
                turning += math.atan2(dot(n, cross(t_in, t_out)), dot(t_in, t_out))
    chi = 2 - len(loops)
    return R * R * (2 * math.pi * chi - geodesic - turning), "Gauss-Bonnet, circles on a sphere"


def parameter_of(point, spans, p):
    """The parameter of the curve's point nearest p: the nearest of 16 samples per span,
    then a golden-section search about it."""
    best, bt = None, None
    for lo, hi in spans:
        for i in range(17):
            t = lo + (hi - lo) * i / 16
            d = math.dist(point(t), p)
            if best is None or d < best:
                best, bt, step = d, t, (hi - lo) / 16
    if bt is None:
        return None
    a, b = max(spans[0][0], bt - step), min(spans[-1][1], bt + step)
    g = (math.sqrt(5) - 1) / 2
    for _ in range(80):
        c, d = b - g * (b - a), a + g * (b - a)
        if math.dist(point(c), p) < math.dist(point(d), p):
            b = d
        else:
            a = c
    return (a + b) / 2


def trimmed(spans, t0, t1):
    """The knot spans cut to [t0, t1]."""
    return [(max(lo, t0), min(hi, t1)) for lo, hi in spans if hi > t0 and lo < t1]


def torus_area(s, face, surface):
    """A toroidal face whose loops stay inside one period of (u, v), by Green's theorem in
    the torus's own angles: with the area element r (R + r cos v) du dv, the area is the
    loop integral of r (R v + r sin v) du, taken along the file's edges (circles exactly,
    non-rational B-splines by Gauss-Legendre per knot span, through their derivatives)."""
    O, Z, X = s.placement(refs(surface)[0])
    R, r = numbers(surface.split(",", 2)[2])[:2]
    X = norm(sub(X, [dot(X, Z) * q for q in Z]))
    Y = cross(Z, X)

    def uv_rate(p, dp):
        w = sub(p, O)
        x, y, z = dot(w, X), dot(w, Y), dot(w, Z)
        dx, dy = dot(dp, X), dot(dp, Y)
        rho = math.hypot(x, y)
        return math.atan2(y, x), math.atan2(z, rho - R), (x * dy - y * dx) / (rho * rho)

    loops = []
    for b in refs(face)[:-1]:
        loop = s.e[refs(s.e[b])[0]]
        if kind(loop) != "EDGE_LOOP":
            return None, "a vertex loop on a torus"
        total, du_sum = 0.0, 0.0
        v_first, v_prev = None, None  # v unwrapped along the loop: F(v) must be continuous
        for forward, v0, v1, c, same, curve in coedges(s, loop):
            k = kind(curve)
            a, b2 = (v0, v1) if forward else (v1, v0)
            along = same == forward  # the loop runs with the curve's parameter
            if k == "CIRCLE":
                circ = Circle(s, c)
                t0, t1 = circ.angle(s.vertex(a)), circ.angle(s.vertex(b2))
                sweep = ((t1 - t0) if along else (t0 - t1)) % (2 * math.pi)
                if a == b2 or sweep < 1e-12:
                    sweep = 2 * math.pi
                sign = 1.0 if along else -1.0
                pts = circ.point
                der = lambda t, circ=circ, sign=sign: [sign * q for q in circ.tangent(t)]
                n = 64
                spans = [(t0 + sign * sweep * i / n, t0 + sign * sweep * (i + 1) / n)
                         for i in range(n)]
                point, deriv = pts, lambda t: der(t)
                jac = lambda a_, b_: abs(b_ - a_) / 2
            elif k == "B_SPLINE_CURVE_WITH_KNOTS":
                prof = bspline_profile(s, c)
                if prof is None:
                    return None, "a B-spline edge the script cannot evaluate"
                point, deriv0, kspans = prof
                t_start = parameter_of(point, kspans, s.vertex(v0))
                t_end = parameter_of(point, kspans, s.vertex(v1))
                if (t_start is None or t_end is None or not t_start < t_end or
                        max(math.dist(point(t_start), s.vertex(v0)),
                            math.dist(point(t_end), s.vertex(v1))) > 1e-6 * (1 + R)):
                    return None, "a B-spline edge whose vertices are not on it in order"
                kspans = trimmed(kspans, t_start, t_end)
                spans = kspans if along else [(hi, lo) for lo, hi in reversed(kspans)]
                sign = 1.0 if along else -1.0
                deriv = lambda t, d0=deriv0, sg=sign: [sg * q for q in d0(t)]
                jac = lambda a_, b_: abs(b_ - a_) / 2
            else:
                return None, f"edge curve {k} on a torus"
            for lo, hi in spans:
                mid, half = (lo + hi) / 2, (hi - lo) / 2
                for gx, gw in GAUSS:
                    t = mid + gx * half
                    u, v, du = uv_rate(point(t), deriv(t))
                    if v_prev is not None:
                        v += 2 * math.pi * round((v_prev - v) / (2 * math.pi))
                    else:
                        v_first = v
                    v_prev = v
                    total += gw * jac(lo, hi) * r * (R * v + r * math.sin(v)) * du
                    du_sum += gw * jac(lo, hi) * du
        if abs(du_sum) > 1e-6 or v_prev is None or abs(v_prev - v_first) > 1.0:
            return None, "a loop round the torus"
        loops.append(total)
    if not loops:
        return None, "no edge loop"
    loops.sort(key=abs, reverse=True)
    return abs(loops[0]) - sum(abs(x) for x in loops[1:]), "Green's theorem in the torus's angles"


def pole_plane(poles, relative=1e-12):
    """(origin, unit normal) of the plane through every pole, to `relative` of their spread,
    or None."""
    o = poles[0]
    far = max(poles, key=lambda q: norm_len(sub(q, o)))
    size = norm_len(sub(far, o))
    if size == 0.0:
        return None
    third = max(poles, key=lambda q: norm_len(cross(sub(far, o), sub(q, o))))
    n = cross(sub(far, o), sub(third, o))
    if norm_len(n) <= 1e-9 * size * size:
        return None
    n = norm(n)
    if any(abs(dot(sub(q, o), n)) > relative * size for q in poles):
        return None
    return o, n


def loops_cross(chords, relative=1e-9):
    """Whether two chords cross away from their ends (ends shared by neighbours touch)."""
    if not chords:
        return False
    xs = [p[0] for c in chords for p in c]
    ys = [p[1] for c in chords for p in c]
    eps = relative * max(max(xs) - min(xs), max(ys) - min(ys), 1e-300)

    def orient(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    order = sorted(range(len(chords)), key=lambda i: min(chords[i][0][0], chords[i][1][0]))
    for k, i in enumerate(order):
        a, b = chords[i]
        hi = max(a[0], b[0])
        for j in order[k + 1:]:
            c, d = chords[j]
            if min(c[0], d[0]) > hi:
                break
            d1, d2 = orient(c, d, a), orient(c, d, b)
            d3, d4 = orient(a, b, c), orient(a, b, d)
            if ((d1 > 0 > d2) or (d1 < 0 < d2)) and ((d3 > 0 > d4) or (d3 < 0 < d4)):
                x = (a[0] + (b[0] - a[0]) * d1 / (d1 - d2), a[1] + (b[1] - a[1]) * d1 / (d1 - d2))
                if min(math.dist(x, q) for q in (a, b, c, d)) > eps:
                    return True
    return False


def faces_at(s, v):
    """The ADVANCED_FACEs with an edge at vertex #v (a map built once per file)."""
    if not hasattr(s, "_faces_at"):
        s._faces_at = {}
        for fid, e in s.e.items():
            if not e.startswith("ADVANCED_FACE"):
                continue
            for b in refs(e)[:-1]:
                loop = s.e[refs(s.e[b])[0]]
                if kind(loop) != "EDGE_LOOP":
                    continue
                for _, v0, v1, _, _, _ in coedges(s, loop):
                    s._faces_at.setdefault(v0, set()).add(fid)
                    s._faces_at.setdefault(v1, set()).add(fid)
    return s._faces_at.get(v, set())


def plane_cuts_cylinder(origin, normal, c0, axis, radius):
    """The ellipse the plane through `origin` with unit `normal` cuts from the cylinder of
    `radius` about the line through c0 along unit `axis`, as (centre, major, minor): the
    points centre + major cos t + minor sin t; None when the axis lies in the plane's
    direction (lines, not an ellipse)."""
    tilt = dot(axis, normal)
    if abs(tilt) < 1e-9:
        return None
    centre = [c0[k] + axis[k] * dot(sub(origin, c0), normal) / tilt for k in range(3)]
    minor = norm(cross(axis, normal))
    major = cross(normal, minor)
    return (centre, [radius / abs(tilt) * q for q in major], [radius * q for q in minor])


def gap_ellipse(s, face_id, va, vb, origin, zaxis, to2):
    """A planar face's loop that jumps from vertex #va to #vb (an edge left out), closed along
    the plane's intersection with the cylinder of another face that has both vertices: an
    arc of the ellipse the plane cuts from the cylinder, the shorter way round. Its Green
    term (c x (p1 - p0) + (A x B)(t1 - t0)) / 2 for the ellipse c + A cos t + B sin t, and
    points along it; None when no such cylinder holds both vertices."""
    p0, p1 = to2(s.vertex(va)), to2(s.vertex(vb))
    for g in sorted((faces_at(s, va) & faces_at(s, vb)) - {face_id}):
        surface = s.e[refs(s.e[g])[-1]]
        if kind(surface) != "CYLINDRICAL_SURFACE":
            continue
        c0, axis, _ = s.placement(refs(surface)[0])
        cut = plane_cuts_cylinder(origin, zaxis, c0, axis, numbers(surface.split(",")[-1])[0])
        if cut is None:
            continue
        centre, major, minor = cut
        # 2D frame vectors: to2 of a direction is to2(origin + d) (to2 is affine).
        def vec2(d):
            q = to2([origin[k] + d[k] for k in range(3)])
            return q[0], q[1]
        c = to2(centre)
        A = vec2(major)
        B = vec2(minor)
        det = A[0] * B[1] - A[1] * B[0]

        def angle(p):
            dx, dy = p[0] - c[0], p[1] - c[1]
            cs = (dx * B[1] - dy * B[0]) / det
            sn = (A[0] * dy - A[1] * dx) / det
            return math.atan2(sn, cs), math.hypot(cs, sn)

        (t0, r0), (t1, r1) = angle(p0), angle(p1)
        if abs(r0 - 1) > 1e-9 or abs(r1 - 1) > 1e-9:
            continue  # a vertex off the intersection
        sweep = (t1 - t0 + math.pi) % (2 * math.pi) - math.pi
        if abs(abs(sweep) - math.pi) < 1e-6:
            continue  # either way round
        term = (c[0] * (p1[1] - p0[1]) - c[1] * (p1[0] - p0[0]) + det * sweep) / 2
        points = [(c[0] + A[0] * math.cos(t0 + sweep * i / 64) + B[0] * math.sin(t0 + sweep * i / 64),
                   c[1] + A[1] * math.cos(t0 + sweep * i / 64) + B[1] * math.sin(t0 + sweep * i / 64))
                  for i in range(64)]
        return term, points
    return None


def conic_path(centre, major, minor, p0, p1, ccw=None):
    """The arc of the ellipse centre + major cos t + minor sin t (3D vectors) from point p0 to
    p1: the way `ccw` says (increasing t), or the shorter way when None. (point, derivative,
    t0, t1), or None when a point is off the ellipse or the shorter way is ambiguous."""
    def param(p):
        w = sub(p, centre)
        cs, sn = dot(w, major) / dot(major, major), dot(w, minor) / dot(minor, minor)
        return math.atan2(sn, cs), math.hypot(cs, sn)
    (t0, r0), (t1, r1) = param(p0), param(p1)
    if abs(r0 - 1) > 1e-9 or abs(r1 - 1) > 1e-9:
        return None
    if ccw is None:
        sweep = (t1 - t0 + math.pi) % (2 * math.pi) - math.pi
        if abs(abs(sweep) - math.pi) < 1e-6:
            return None
    else:
        sweep = (t1 - t0) % (2 * math.pi) if ccw else -((t0 - t1) % (2 * math.pi))
        if abs(sweep) < 1e-12:
            sweep = 2 * math.pi if ccw else -2 * math.pi
    return (lambda t: [centre[k] + major[k] * math.cos(t) + minor[k] * math.sin(t) for k in range(3)],
            lambda t: [-major[k] * math.sin(t) + minor[k] * math.cos(t) for k in range(3)],
            t0, t0 + sweep)


def cylinder_area(s, face_id, face, surface):
    """A cylindrical face bounded by lines, circles, ellipses and edges left out where a
    neighbour's plane cuts the cylinder (an ellipse): Green's theorem in the cylinder's
    (angle, height), area = r |sum of the integral of h d(angle)| along each loop (the
    largest loop less the others), by Gauss-Legendre on each curve's own parameter."""
    origin, axis, xref = s.placement(refs(surface)[0])
    radius = numbers(surface.split(",")[-1])[0]
    if xref is None or abs(dot(norm(xref), axis)) > 0.5:
        xref = [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 1.0, 0.0]
    xaxis = norm(sub(xref, [dot(xref, axis) * z for z in axis]))
    yaxis = cross(axis, xaxis)

    def integral(path):
        point, deriv, t0, t1 = path
        total = 0.0
        pieces = 16
        for j in range(pieces):
            a = t0 + (t1 - t0) * j / pieces
            b = t0 + (t1 - t0) * (j + 1) / pieces
            for x, wgt in GAUSS:
                t = (a + b) / 2 + (b - a) / 2 * x
                w = sub(point(t), origin)
                h = dot(w, axis)
                perp = [w[k] - h * axis[k] for k in range(3)]
                rate = dot(cross(perp, deriv(t)), axis) / dot(perp, perp)
                total += wgt * (b - a) / 2 * h * rate
        return total

    loops = []
    for bnd in refs(face)[:-1]:
        loop = s.e[refs(s.e[bnd])[0]]
        if kind(loop) == "VERTEX_LOOP":
            continue
        total = 0.0
        uses = list(coedges(s, loop))
        for at, (forward, v0, v1, c, same, curve) in enumerate(uses):
            a, b2 = (v0, v1) if forward else (v1, v0)
            pa, pb = s.vertex(a), s.vertex(b2)
            if kind(curve) in ("SURFACE_CURVE", "SEAM_CURVE"):
                c = refs(curve)[0]
                curve = s.e[c]
            k = kind(curve)
            if k == "LINE":
                path = (lambda t, pa=pa, pb=pb: [pa[q] + (pb[q] - pa[q]) * t for q in range(3)],
                        lambda t, pa=pa, pb=pb: sub(pb, pa), 0.0, 1.0)
            elif k in ("CIRCLE", "ELLIPSE"):
                centre, z, x = s.placement(refs(curve)[0])
                semi = numbers(curve[curve.index(",", curve.index("#")):])
                r1 = semi[0]
                r2 = semi[1] if k == "ELLIPSE" else r1
                if x is None:
                    x = [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0]
                xc = norm(sub(x, [dot(x, z) * q for q in z]))
                yc = cross(z, xc)
                path = conic_path(centre, [r1 * q for q in xc], [r2 * q for q in yc], pa, pb,
                                  ccw=(same == forward))
                if path is None:
                    return None, f"a vertex off its {k.lower()} #{c}"
            else:
                return None, f"edge curve {k}"
            total += integral(path)
            nf, n0, n1 = uses[(at + 1) % len(uses)][:3]
            following = n0 if nf else n1
            if following != b2:
                closing = None
                for g in sorted((faces_at(s, b2) & faces_at(s, following)) - {face_id}):
                    plane = s.e[refs(s.e[g])[-1]]
                    if kind(plane) != "PLANE":
                        continue
                    po, n, _ = s.placement(refs(plane)[0])
                    cut = plane_cuts_cylinder(po, n, origin, axis, radius)
                    if cut is None:
                        continue
                    closing = conic_path(*cut, pb, s.vertex(following))
                    if closing is not None:
                        break
                if closing is None:
                    return None, "a loop with an edge left out"
                total += integral(closing)
        loops.append(radius * total)
    if not loops:
        return None, "no edge loop"
    loops.sort(key=abs, reverse=True)
    return abs(loops[0]) - sum(abs(x) for x in loops[1:]), "closed form"


def face_area(s, face_id):
    face = s.e[face_id]
    if kind(face) != "ADVANCED_FACE":
        return None, "not an ADVANCED_FACE"
    r = refs(face)
    surface = s.e[r[-1]]
    if kind(surface) == "SURFACE_OF_REVOLUTION":
        return revolution_area(s, face_id, face, surface)
    if kind(surface) == "SURFACE_OF_LINEAR_EXTRUSION":
        return extrusion_area(s, face, surface)
    if kind(surface) == "SPHERICAL_SURFACE":
        return sphere_area(s, face, surface)
    if kind(surface) == "TOROIDAL_SURFACE":
        return torus_area(s, face, surface)
    if kind(surface) == "CYLINDRICAL_SURFACE":
        return cylinder_area(s, face_id, face, surface)
    if kind(surface) == "PLANE":
        origin, zaxis, xref = s.placement(refs(surface)[0])
    elif kind(surface) == "B_SPLINE_SURFACE_WITH_KNOTS":
        # A B-spline surface all of whose poles lie in one plane is that plane (the surface
        # is a convex combination of its poles, whatever the weights).
        frame = pole_plane([s.point(i) for i in refs(surface)])
        if frame is None:
            return None, "B-spline surface not planar"
        origin, zaxis = frame
        xref = None
    else:
        return None, f"surface is {kind(surface)}"
    if xref is None or abs(dot(norm(xref), zaxis)) > 0.5:
        xref = [1.0, 0.0, 0.0] if abs(zaxis[0]) < 0.9 else [0.0, 1.0, 0.0]
    xaxis = norm(sub(xref, [dot(xref, zaxis) * z for z in zaxis]))
    yaxis = cross(zaxis, xaxis)

    def to2(p):
        d = sub(p, origin)
        return dot(d, xaxis), dot(d, yaxis)

    loops = []
    chords = []  # every loop as a polygon (arcs sampled), to refuse loops that cross
    for b in r[:-1]:
        loop = s.e[refs(s.e[b])[0]]
        if kind(loop) == "VERTEX_LOOP":
            continue
        total = 0.0
        polygon = []
        uses = list(coedges(s, loop))
        for at, (forward, v0, v1, c, same, curve) in enumerate(uses):
            a, b2 = (v0, v1) if forward else (v1, v0)
            p0, p1 = to2(s.vertex(a)), to2(s.vertex(b2))
            k = kind(curve)
            polygon.append(p0)
            if k == "LINE":
                total += (p0[0] * p1[1] - p1[0] * p0[1]) / 2
            elif k == "CIRCLE":
                centre3, axis, _ = s.placement(refs(curve)[0])
                radius = numbers(curve.split(",")[-1])[0]
                if abs(abs(dot(axis, zaxis)) - 1) > 1e-9:
                    return None, f"circle #{c} not in the plane"
                cx, cy = to2(centre3)
                # The circle runs counter-clockwise in the face frame when its axis is the
                # plane's normal; the edge runs along it when same_sense and the oriented edge
                # agree.
                ccw = (dot(axis, zaxis) > 0) == (same == forward)
                t0 = math.atan2(p0[1] - cy, p0[0] - cx)
                t1 = math.atan2(p1[1] - cy, p1[0] - cx)
                sweep = (t1 - t0) if ccw else (t0 - t1)
                sweep %= 2 * math.pi
                if a == b2 or sweep < 1e-12:
                    sweep = 2 * math.pi
                signed = sweep if ccw else -sweep
                total += ((cx * (p1[1] - p0[1]) - cy * (p1[0] - p0[0])) + radius * radius *
                          signed) / 2
                n = max(2, int(64 * sweep / (2 * math.pi)))
                polygon += [(cx + radius * math.cos(t0 + signed * i / n),
                             cy + radius * math.sin(t0 + signed * i / n)) for i in range(1, n)]
            elif (k == "B_SPLINE_CURVE_WITH_KNOTS" and int(numbers(curve.split(",")[1])[0]) == 1
                  and kind(s.e[refs(curve)[0]]) == "CARTESIAN_POINT"):
                # Degree 1: the polyline through its poles, from vertex to vertex.
                q = [to2(s.point(i)) for i in refs(curve) if kind(s.e[i]) == "CARTESIAN_POINT"]
                if not same:
                    q.reverse()
                if not forward:
                    q.reverse()
                ends = math.dist(q[0], p0) + math.dist(q[-1], p1)
                if ends > 1e-9 * max(1.0, math.dist(p0, p1)):
                    return None, f"polyline #{c} trimmed between its vertices"
                total += sum((q[j][0] * q[j + 1][1] - q[j + 1][0] * q[j][1]) / 2
                             for j in range(len(q) - 1))
                polygon += q[1:-1]
            else:
                return None, f"edge curve {k}"
            nf, n0, n1 = uses[(at + 1) % len(uses)][:3]
            following = n0 if nf else n1
            if following != b2:
                # An edge the file leaves out: closed where a neighbour's cylinder meets the
                # plane (an ellipse), else not covered.
                arc = gap_ellipse(s, face_id, b2, following, origin, zaxis, to2)
                if arc is None:
                    return None, "a loop with an edge left out"
                total += arc[0]
                polygon += arc[1]
        loops.append(total)
        chords += [(polygon[i], polygon[(i + 1) % len(polygon)]) for i in range(len(polygon))]
    if loops_cross(chords):
        # Green's theorem counts a loop's parts by winding number; the face is then not
        # what its loops enclose.
        return None, "its loops cross"
    if not loops:
        return None, "no edge loop"
    loops.sort(key=abs, reverse=True)
    return abs(loops[0]) - sum(abs(x) for x in loops[1:]), "closed form"


def file_counts(s, solid_id):
    """(faces, edges with seams, vertices) of a MANIFOLD_SOLID_BREP (or any shape item) as the
    file writes them: the distinct ADVANCED_FACEs, EDGE_CURVEs and VERTEX_POINTs under it."""
    faces, edges, vertices = set(), set(), set()
    todo, seen = [solid_id], set()
    while todo:
        i = todo.pop()
        if i in seen or i not in s.e:
            continue
        seen.add(i)
        k = kind(s.e[i])
        if k == "ADVANCED_FACE":
            faces.add(i)
            todo.extend(refs(s.e[i])[:-1])  # the bounds, not the surface
            continue
        if k == "EDGE_CURVE":
            edges.add(i)
            vertices.update(refs(s.e[i])[:2])
            continue
        if k == "VERTEX_POINT":
            vertices.add(i)
            continue
        todo.extend(refs(s.e[i]))
    return len(faces), len(edges), len(vertices)


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    s = Step(sys.argv[1])
    for a in sys.argv[2:]:
        fid = int(a.lstrip("#"))
        area, how = face_area(s, fid)
        print(f"#{fid}\t{'' if area is None else repr(area)}\t{how}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
