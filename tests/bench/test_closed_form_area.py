#!/usr/bin/env python3
"""closed_form_area.py against areas known in closed form, on hand-written STEP faces (the
script decides KiCad disagreements, so it is tested on its own). Run by CTest."""

import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "bench"))
import closed_form_area as cfa  # noqa: E402


class Writer:
    def __init__(self):
        self.lines, self.n = [], 100

    def add(self, text):
        self.n += 1
        self.lines.append(f"#{self.n}={text};")
        return self.n

    def point(self, p):
        return self.add("CARTESIAN_POINT('',({:.17g},{:.17g},{:.17g}))".format(*p))

    def direction(self, d):
        return self.add("DIRECTION('',({:.17g},{:.17g},{:.17g}))".format(*d))

    def placement(self, o, z, x):
        return self.add(f"AXIS2_PLACEMENT_3D('',#{self.point(o)},#{self.direction(z)},"
                        f"#{self.direction(x)})")

    def vertex(self, p):
        return self.add(f"VERTEX_POINT('',#{self.point(p)})")

    def line(self, p, d):
        return self.add(f"LINE('',#{self.point(p)},#{self.add(f'VECTOR({chr(39)}{chr(39)},#{self.direction(d)},1.)')})")

    def circle(self, o, z, x, r):
        return self.add(f"CIRCLE('',#{self.placement(o, z, x)},{r!r})")

    def edge(self, v0, v1, c, same=True):
        return self.add(f"EDGE_CURVE('',#{v0},#{v1},#{c},{'.T.' if same else '.F.'})")

    def loop(self, oriented):
        uses = [self.add(f"ORIENTED_EDGE('',*,*,#{e},{'.T.' if f else '.F.'})")
                for e, f in oriented]
        return self.add("EDGE_LOOP('',(" + ",".join(f"#{u}" for u in uses) + "))")

    def face(self, loops, surface, same=True):
        bounds = [self.add(f"FACE_BOUND('',#{l},.T.)") for l in loops]
        return self.add("ADVANCED_FACE('',(" + ",".join(f"#{b}" for b in bounds) +
                        f"),#{surface},{'.T.' if same else '.F.'})")

    def text(self):
        return ("ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n" + "\n".join(self.lines) +
                "\nENDSEC;\nEND-ISO-10303-21;\n")


def area(w, face):
    with tempfile.NamedTemporaryFile("w", suffix=".stp", delete=False) as f:
        f.write(w.text())
        path = f.name
    try:
        return cfa.face_area(cfa.Step(path), face)
    finally:
        os.unlink(path)


def polygon_face(points):
    w = Writer()
    vs = [w.vertex(p) for p in points]
    edges = []
    for i, p in enumerate(points):
        q = points[(i + 1) % len(points)]
        d = [q[k] - p[k] for k in range(3)]
        n = math.sqrt(sum(x * x for x in d))
        edges.append((w.edge(vs[i], vs[(i + 1) % len(vs)], w.line(p, [x / n for x in d])), True))
    plane = w.add(f"PLANE('',#{w.placement((0, 0, 0), (0, 0, 1), (1, 0, 0))})")
    return w, w.face([w.loop(edges)], plane)


failures = []


def check(what, got, want, rel=1e-9):
    if got is None or abs(got - want) > rel * abs(want):
        failures.append(f"{what}: got {got}, want {want}")


# A 3 x 2 rectangle.
w, f = polygon_face([(0, 0, 0), (3, 0, 0), (3, 2, 0), (0, 2, 0)])
check("rectangle", area(w, f)[0], 6.0)

# Its corners folded back across themselves (the KiCad SO package's top face): refused,
# Green's theorem would count the ears against the face.
e = 0.05
w, f = polygon_face([(-3 - e, -2, 0), (3 + e, -2, 0), (3, -2 - e, 0), (3, 2 + e, 0),
                     (3 + e, 2, 0), (-3 - e, 2, 0), (-3, 2 + e, 0), (-3, -2 - e, 0)])
got, why = area(w, f)
if got is not None or why != "its loops cross":
    failures.append(f"folded corners: got {got} ({why}), want a refusal")

# Half a spherical cap: sphere R about the origin cut by the plane x = a, and halved by the
# plane y = 0: a great-circle arc and a small-circle arc between the same two vertices. The
# cap's area is 2 pi R (R - a); the half, pi R (R - a).
R, a = 0.76, 0.0425
h = math.sqrt(R * R - a * a)
w = Writer()
top, bottom = w.vertex((a, 0, h)), w.vertex((a, 0, -h))
great = w.circle((0, 0, 0), (0, -1, 0), (1, 0, 0), R)   # runs -z to +z through +x
small = w.circle((a, 0, 0), (-1, 0, 0), (0, 0, -1), h)  # runs -z to +z through -y... or +y
sphere = w.add(f"SPHERICAL_SURFACE('',#{w.placement((0, 0, 0), (0, 0, 1), (1, 0, 0))},{R!r})")
f = w.face([w.loop([(w.edge(bottom, top, great), True), (w.edge(bottom, top, small), False)])],
           sphere)
check("half a spherical cap (Gauss-Bonnet)", area(w, f)[0], math.pi * R * (R - a))

# A torus sector between two meridians (angle phi) and two parallels (v from 0, the outer
# equator, to v1): area phi r (R v1 + r sin v1).
Rt, r, phi, v1 = 5.0, 1.0, 0.7, 1.1
w = Writer()


def tp(u, v):
    return ((Rt + r * math.cos(v)) * math.cos(u), (Rt + r * math.cos(v)) * math.sin(u),
            r * math.sin(v))


p00, p10, p11, p01 = (w.vertex(tp(0, 0)), w.vertex(tp(phi, 0)), w.vertex(tp(phi, v1)),
                      w.vertex(tp(0, v1)))
outer = w.circle((0, 0, 0), (0, 0, 1), (1, 0, 0), Rt + r)
upper = w.circle((0, 0, r * math.sin(v1)), (0, 0, 1), (1, 0, 0), Rt + r * math.cos(v1))
m0 = w.circle((Rt, 0, 0), (0, -1, 0), (1, 0, 0), r)
m1 = w.circle((Rt * math.cos(phi), Rt * math.sin(phi), 0), (math.sin(phi), -math.cos(phi), 0),
              (math.cos(phi), math.sin(phi), 0), r)
torus = w.add(f"TOROIDAL_SURFACE('',#{w.placement((0, 0, 0), (0, 0, 1), (1, 0, 0))},{Rt!r},{r!r})")
f = w.face([w.loop([(w.edge(p00, p10, outer), True), (w.edge(p10, p11, m1), True),
                    (w.edge(p01, p11, upper), False), (w.edge(p00, p01, m0), False)])], torus)
check("torus sector (Green in the torus's angles)", area(w, f)[0],
      phi * r * (Rt * v1 + r * math.sin(v1)))

# A 3 x 2 rectangle in z = 0 whose corner at (3, 0) a fillet cut off, the edge between them
# left out of the plane's loop (as a KiCad fuse holder writes it): the fillet's cylinder,
# radius r, axis tilted 45 degrees from the plane's normal, meets the plane in an ellipse of
# semi-axes r (along x) and r / cos 45 (along y); the face is the rectangle less the corner
# outside the quarter ellipse, r (r / cos 45) (1 - pi / 4). Without the cylinder's face
# nothing says where the boundary runs: refused.
def filleted(with_fillet):
    L, H, r, c = 3.0, 2.0, 0.5, math.sqrt(0.5)
    w = Writer()
    pts = [(0, 0, 0), (L - r, 0, 0), (L, r / c, 0), (L, H, 0), (0, H, 0)]
    vs = [w.vertex(p) for p in pts]
    edges = []
    for i in (0, 2, 3, 4):
        p, q = pts[i], pts[(i + 1) % len(pts)]
        d = [q[k] - p[k] for k in range(3)]
        n = math.sqrt(sum(x * x for x in d))
        edges.append((w.edge(vs[i], vs[(i + 1) % len(vs)], w.line(p, [x / n for x in d])), True))
    plane = w.add(f"PLANE('',#{w.placement((0, 0, 0), (0, 0, 1), (1, 0, 0))})")
    face = w.face([w.loop(edges)], plane)
    if with_fillet:
        axis = (0.0, c, c)
        cylinder = w.add(f"CYLINDRICAL_SURFACE('',#{w.placement((L - r, r / c, 0), axis, (1, 0, 0))},"
                         f"{r!r})")
        d = [pts[2][k] - pts[1][k] for k in range(3)]
        n = math.sqrt(sum(x * x for x in d))
        w.face([w.loop([(w.edge(vs[1], vs[2], w.line(pts[1], [x / n for x in d])), True)])],
               cylinder)
    return w, face, L * H - r * (r / c) * (1 - math.pi / 4)


w, f, want = filleted(True)
check("a loop with the fillet's edge left out (ellipse)", area(w, f)[0], want)
w, f, _ = filleted(False)
got, why = area(w, f)
if got is not None or why != "a loop with an edge left out":
    failures.append(f"edge left out, no fillet: got {got} ({why}), want a refusal")

# The fillet itself: a quarter of the cylinder of radius r about the y axis, points
# (r cos a, y, r sin a), mitred at both ends by the planes y = +-(Y0 + x); one end an ELLIPSE
# edge, the other left out of the loop beside the mitre plane's face. Its length at angle a
# is 2 (Y0 + r cos a), so the area is 2 r (Y0 pi / 2 + r) (Green's theorem in the cylinder's
# angle and height, along the ellipse and along the closing one).
r, Y0 = 0.5, 2.0
w = Writer()
V1, V2 = w.vertex((r, -Y0 - r, 0)), w.vertex((r, Y0 + r, 0))
V3, V4 = w.vertex((0, Y0, r)), w.vertex((0, -Y0, r))
s2 = math.sqrt(0.5)
ellipse = w.add(f"ELLIPSE('',#{w.placement((0, -Y0, 0), (s2, s2, 0), (-s2, s2, 0))},"
                f"{r * math.sqrt(2)!r},{r!r})")
cylinder = w.add(f"CYLINDRICAL_SURFACE('',#{w.placement((0, 0, 0), (0, 1, 0), (1, 0, 0))},{r!r})")
f = w.face([w.loop([(w.edge(V1, V2, w.line((r, 0, 0), (0, 1, 0))), True),
                    (w.edge(V4, V3, w.line((0, 0, r), (0, 1, 0))), False),
                    (w.edge(V4, V1, ellipse), True)])], cylinder)
mitre = w.add(f"PLANE('',#{w.placement((0, Y0, 0), (-s2, s2, 0), (s2, s2, 0))})")
w.face([w.loop([(w.edge(V2, V3, w.line((r, Y0 + r, 0), (-s2 * 2 / math.sqrt(3), -s2 * 2 / math.sqrt(3), math.sqrt(1 / 3)))), True)])], mitre)
check("a mitred fillet, one end left out (cylinder, Green in angle and height)", area(w, f)[0],
      2 * r * (Y0 * math.pi / 2 + r))

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("closed_form_area: 7 cases pass")
