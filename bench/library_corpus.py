#!/usr/bin/env python3
"""A library of STEP files (the KiCad 3D models) as a corpus: brepscope's reading of every
file, and its comparison with Open CASCADE's (compare_occt --reference). Standard library only.

  library_corpus.py run --brepscope BIN --out OURS.jsonl [--resume] [--jobs N]
                        [--timeout CPU_S] [--wall-factor F] [--memory-mb M] FILE|DIR...
  library_corpus.py compare --ours OURS.jsonl --occt OCCT.jsonl [--report REPORT.txt]
                        [--diffs DIFFS.jsonl] [--mesh-check MESH.jsonl]

`run` reads each file with `brepscope info --json --mm` in its own process (an address-space
limit, a CPU-time limit and a wall-clock one: a crash or a hang is that file's record, never
the end of the run), appends one line per file as it finishes, skips with --resume the files OURS already
has, and rewrites OURS sorted by "file" at the end. See bench/README.md for the fields.

`compare` matches solids between the two readings, compares counts, areas and volumes, and
classifies every disagreement (bench/README.md says how).

One file on purpose: its two halves share the record format, and a corpus run then needs
nothing installed but Python and the brepscope binary.
"""

import argparse
import functools
import json
import math
import os
import resource
import signal
import statistics
import sys
import tempfile
import time
from collections import Counter, defaultdict

# --- run ---------------------------------------------------------------------------------

STEP_SUFFIXES = (".stp", ".step")


def collect(inputs):
    """(label, path) of every STEP file named or under a named folder, sorted by label; a
    label is the path relative to the folder named (the files' names in the OCCT records)."""
    jobs = []
    for root in inputs:
        if os.path.isdir(root):
            for d, _, names in os.walk(root):
                for n in names:
                    if n.lower().endswith(STEP_SUFFIXES):
                        p = os.path.join(d, n)
                        jobs.append((os.path.relpath(p, root).replace(os.sep, "/"), p))
        elif os.path.isfile(root):
            jobs.append((root, root))
        else:
            sys.exit(f"library_corpus: {root}: no such file or folder")
    return sorted(jobs)


def read_records(path):
    """Records of a JSON-lines file by "file"; lines cut short by a killed run are ignored."""
    out = {}
    if not os.path.exists(path):
        return out
    with open(path, encoding="utf-8") as f:
        for line in f:
            try:
                r = json.loads(line)
            except ValueError:
                continue
            if isinstance(r, dict) and "file" in r:
                out[r["file"]] = r
    return out


def write_sorted(path, records):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        for k in sorted(records):
            f.write(json.dumps(records[k], sort_keys=False) + "\n")
    os.replace(tmp, path)


class Child:
    def __init__(self, label, path, argv, memory_bytes, cpu_seconds):
        self.label, self.path = label, path
        self.out = tempfile.TemporaryFile()
        self.err = tempfile.TemporaryFile()
        self.start = time.monotonic()
        self.timed_out = False
        # fork + exec by hand rather than subprocess: wait4 gives the child's CPU time and
        # peak memory, and this process has no threads, so the child may set its limit
        # between fork and exec safely.
        pid = os.fork()
        if pid == 0:
            try:
                if memory_bytes:
                    resource.setrlimit(resource.RLIMIT_AS, (memory_bytes, memory_bytes))
                if cpu_seconds:
                    # SIGXCPU at the limit, SIGKILL a little later should it be caught.
                    cpu = math.ceil(cpu_seconds)
                    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 5))
                null = os.open(os.devnull, os.O_RDONLY)
                os.dup2(null, 0)
                os.dup2(self.out.fileno(), 1)
                os.dup2(self.err.fileno(), 2)
                os.execv(argv[0], argv)
            finally:
                os._exit(127)
        self.pid = pid

    def record(self, status, usage):
        seconds = time.monotonic() - self.start
        self.out.seek(0)
        self.err.seek(0)
        stdout = self.out.read().decode("utf-8", "replace")
        stderr = self.err.read().decode("utf-8", "replace")
        self.out.close()
        self.err.close()
        rec = {"file": self.label}
        info = None
        try:
            info = json.loads(stdout) if stdout.strip() else None
        except ValueError:
            info = None
        if self.timed_out or (os.WIFSIGNALED(status) and
                              os.WTERMSIG(status) == signal.SIGXCPU):
            rec["status"] = "timeout"
        elif os.WIFSIGNALED(status):
            rec["status"] = "crash"
            rec["signal"] = os.WTERMSIG(status)
        elif os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0 and info is not None:
            rec["status"] = "ok"
        elif os.WIFEXITED(status) and os.WEXITSTATUS(status) == 3 and info is not None:
            # read whole, but some face could not be measured: info names it
            rec["status"] = "incomplete"
        else:
            rec["status"] = "error"
        rec["exit_code"] = os.WEXITSTATUS(status) if os.WIFEXITED(status) else None
        rec["seconds"] = round(seconds, 4)
        rec["cpu_seconds"] = round(usage.ru_utime + usage.ru_stime, 4)
        rec["max_rss_mb"] = round(usage.ru_maxrss / 1024.0, 1)
        if stderr.strip() and rec["status"] != "ok":
            rec["stderr"] = stderr[-2000:]
        rec["info"] = info
        return rec


def cmd_run(a):
    if not os.access(a.brepscope, os.X_OK):
        sys.exit(f"library_corpus: {a.brepscope} is not an executable")
    binary = os.path.abspath(a.brepscope)
    jobs = collect(a.inputs)
    done = read_records(a.out) if a.resume else {}
    todo = [j for j in jobs if j[0] not in done]
    print(f"library_corpus run: {len(jobs)} files, {len(jobs) - len(todo)} already in {a.out},"
          f" {len(todo)} to read", file=sys.stderr)
    mode = "a" if a.resume else "w"
    memory = a.memory_mb * 1024 * 1024 if a.memory_mb > 0 else 0
    states = Counter()
    t0 = time.monotonic()
    with open(a.out, mode, encoding="utf-8") as out:
        if a.resume and out.tell() > 0:
            out.write("\n")  # a record cut short must not swallow the next one
        running = []
        nxt = 0
        n = 0
        while nxt < len(todo) or running:
            while nxt < len(todo) and len(running) < a.jobs:
                label, path = todo[nxt]
                nxt += 1
                running.append(Child(label, path, [binary, "info", "--json", "--mm", path],
                                     memory, a.timeout))
            time.sleep(0.005)
            for c in list(running):
                pid, status, usage = os.wait4(c.pid, os.WNOHANG)
                if pid == 0:
                    # The CPU limit decides; the wall-clock one only catches a child that
                    # waits without computing (on a shared machine a child may wait for a
                    # core for longer than it computes).
                    if not c.timed_out and time.monotonic() - c.start > a.timeout * a.wall_factor:
                        os.kill(c.pid, signal.SIGKILL)
                        c.timed_out = True
                    continue
                rec = c.record(status, usage)
                out.write(json.dumps(rec) + "\n")
                out.flush()
                running.remove(c)
                n += 1
                states[rec["status"]] += 1
                if n % 100 == 0 or rec["status"] != "ok":
                    print(f"[{n}/{len(todo)} {time.monotonic() - t0:.0f} s] {c.label}: "
                          f"{rec['status']} {rec['seconds']:.2f} s", file=sys.stderr)
    write_sorted(a.out, read_records(a.out))
    print(f"library_corpus run: {dict(states)} (this run); {a.out} sorted", file=sys.stderr)


# --- compare -------------------------------------------------------------------------------

# Relative agreement asked of area and volume: both sides integrate the exact geometry to
# 1e-9 (OCCT, adaptive) and 1e-10 (brepscope's measures), so beyond 1e-6 the shapes or
# the integrals differ, not round-off.
REL_TOL = 1e-6
# The triangulated integrals (compare_occt --reference --mesh 1e-4) are a coarse third
# opinion: they decide between the two exact answers only when these are this far apart and
# the mesh is at least ten times closer to one of them.
MESH_DECISIVE = 1e-3


def rel(a, b):
    if a is None or b is None:
        return math.inf
    s = max(abs(a), abs(b))
    return abs(a - b) / s if s > 0 else 0.0


def unmeasured(s):
    """How many faces brepscope could not measure in solid s, and their names if given:
    `unmeasured_faces` is a count today, and may become a list of named faces."""
    v = s.get("unmeasured_faces", 0)
    if isinstance(v, list):
        return len(v), v
    return int(v or 0), []


def our_measures(s):
    """(area, volume, partial): with unmeasured faces the totals may be null with the sum
    over the measured faces in area_partial / volume_partial."""
    area, volume = s.get("area"), s.get("volume")
    partial = False
    if area is None and s.get("area_partial") is not None:
        area, partial = s["area_partial"], True
    if volume is None and s.get("volume_partial") is not None:
        volume, partial = s["volume_partial"], True
    if unmeasured(s)[0]:
        partial = True
    return area, volume, partial


def centre(b):
    if not b:
        return None
    return [(b[i] + b[i + 3]) / 2 for i in range(3)]


def match_cost(o, s):
    """How unlike OCCT's solid o and our solid s are: relative volume and area differences,
    the distance of their box centres against the size of the box, and a small term for the
    face count (topology is what is being compared, so it only breaks ties)."""
    area, volume, _ = our_measures(s)
    c = min(rel(o.get("volume"), volume), 1.0) + min(rel(o.get("area"), area), 1.0)
    co, cs = centre(o.get("bbox")), centre(s.get("bbox"))
    if co and cs:
        b = o["bbox"]
        size = max(b[3] - b[0], b[4] - b[1], b[5] - b[2], 1e-9)
        c += min(math.dist(co, cs) / size, 1.0)
    c += 0.1 * abs(o["faces"] - s["faces"]) / max(o["faces"], s["faces"], 1)
    return c


def match_solids(occt, ours):
    """Pairs (i_occt, i_ours) and the method: "order" when the two lists line up index by
    index (same length, each pair alike: faces equal and volume within 1e-3), else "cost"
    (greedy on match_cost over all pairs, cheapest first). Unpaired solids are left out."""
    if len(occt) == len(ours) and all(
            o["faces"] == s["faces"] and rel(o.get("volume"), our_measures(s)[1]) < 1e-3
            for o, s in zip(occt, ours)):
        return [(i, i) for i in range(len(occt))], "order"
    costs = sorted((match_cost(o, s), i, j) for i, o in enumerate(occt)
                   for j, s in enumerate(ours))
    used_o, used_s, pairs = set(), set(), []
    for _, i, j in costs:
        if i not in used_o and j not in used_s:
            pairs.append((i, j))
            used_o.add(i)
            used_s.add(j)
    return sorted(pairs), "cost"


TOPO_KEYS = ("faces", "edges", "seam_edges", "degenerate_edges", "vertices")


def topo(s):
    return tuple(s.get(k) for k in TOPO_KEYS)


def classify_topology(o, s, in_file=None):
    """None when F/E/V, seams and degenerate edges are all equal; else (class, reason).

    `convention` is an arithmetic test, not a proof: the faces agree and the rest adds up to
    what OCCT's shape healing does to a file. ShapeFix_Face::FixMissingSeam gives a full
    periodic face written without a seam (a cylinder between two circles, a cone with an
    apex vertex loop) one seam; where the seam meets a closed edge away from its vertex it
    splits it (one more edge and one more vertex each time); where it ends at a pole or apex
    the file did not mark with a vertex, it adds the vertex with a degenerate edge. So OCCT
    has dS >= 0 more seams, dD >= 0 more degenerate edges and dV - dE between 0 and dD;
    a writer that left out only the degenerate edges gives dD alone."""
    if topo(o) == topo(s):
        return None
    dF = o["faces"] - s["faces"]
    dE = o["edges"] - s["edges"]
    dS = o["seam_edges"] - s["seam_edges"]
    dD = o["degenerate_edges"] - s["degenerate_edges"]
    dV = o["vertices"] - s["vertices"]
    what = f"OCCT-ours: dF={dF} dE={dE} dS={dS} dD={dD} dV={dV}"
    if in_file is not None:
        ours = (s["faces"], s["edges"] + s["seam_edges"], s["vertices"])
        what += f"; the file writes F/E+S/V {in_file[0]}/{in_file[1]}/{in_file[2]}"
        if ours == tuple(in_file):
            return "convention", "ours is the file's topology, OCCT's healing changed it; " + what
    if dF != 0:
        return "unknown", "face counts differ; " + what
    if dE == 0 and dV == 0 and dS == 0:
        return "convention", f"degenerate edges only (OCCT {'more' if dD > 0 else 'fewer'}); " + what
    if dS >= 0 and dD >= 0 and dE >= 0 and 0 <= dV - dE <= dD:
        if dS == 0:
            return "convention", "OCCT splits closed edges (dE = dV), adds degenerate edges; " + what
        kind = "OCCT adds seams, splitting closed edges (dE = dV)" if dV == dE else \
            "OCCT adds seams, and pole / apex vertices with degenerate edges (dV - dE <= dD)"
        return "convention", kind + "; " + what
    if dS <= 0 and dD <= 0 and dE <= 0 and 0 <= dE - dV <= -dD:
        return "convention", "OCCT drops seams (the mirror of the above); " + what
    return "unknown", "topology differs otherwise; " + what


def size_bucket(r):
    if r < 1e-5:
        return "rel < 1e-5"
    if r < 1e-3:
        return "1e-5 <= rel < 1e-3"
    if r < 0.1:
        return "1e-3 <= rel < 0.1"
    return "rel >= 0.1"


def mesh_verdict(o_exact, ours, mesh):
    """With OCCT's triangulated value as a third, independent method: which exact answer it
    sides with, or None when it does not decide."""
    if mesh is None or o_exact is None or ours is None:
        return None
    d_o, d_s = rel(o_exact, mesh), rel(ours, mesh)
    if d_s < MESH_DECISIVE and d_o > 10 * max(d_s, 1e-6):
        return "OCCT wrong"
    if d_o < MESH_DECISIVE and d_s > 10 * max(d_o, 1e-6):
        return "ours wrong"
    return None


# A face whose two areas differ by less than this (relative) is the same on both sides.
FACE_REL = 1e-6
# OCCT's BRepGProp on a surface of revolution with a B-spline profile can return twice (even
# three times) the true area (checked against Pappus's theorem, see bench/README.md): a ratio
# this close to a whole number from 2 up.
DOUBLING = 1e-3
# BRepMesh at --mesh 1e-4 gets a face's area to about 3e-4 (chords of its boundary curves),
# worse on thin B-spline faces: a mesh farther than this from both exact areas decides
# nothing.
MESH_FACE = 1e-2
# Our area must be this many times farther from the mesh than OCCT's exact one (and at least
# 10 x MESH_FLOOR) for the face to count against us: the face's own mesh error calibrates it.
MESH_MARGIN = 10.0
MESH_FLOOR = 1e-4


# A closed form (closed_form_area.py) within this of one answer, and a hundred times farther
# from the other, decides a face.
CLOSED_FORM_REL = 1e-6
CLOSED_FORM_MARGIN = 100.0


@functools.lru_cache(maxsize=8)
def _step_file(path):
    import closed_form_area  # next to this script
    return closed_form_area.Step(path)


def exact_face_area(models, label, face_id):
    """A face's area from the file by closed_form_area.py (planar faces of lines and arcs, on
    a plane or a flat B-spline surface; spheres bounded by circles, by Gauss-Bonnet; toroidal
    faces, by Green's theorem in the torus's angles; extruded circles; surfaces of revolution
    by Pappus's theorem), or None."""
    if not models:
        return None
    try:
        import closed_form_area
        area, _ = closed_form_area.face_area(_step_file(os.path.join(models, label)), face_id)
        return area
    except Exception:  # a file or face the closed form does not cover decides nothing
        return None


def file_topology(models, label, solid_id):
    """(faces, edges with seams, vertices) the file itself writes for the solid #solid_id."""
    if not models or not solid_id:
        return None
    try:
        import closed_form_area
        return closed_form_area.file_counts(_step_file(os.path.join(models, label)), solid_id)
    except Exception:  # an unreadable file decides nothing
        return None


def face_verdict(o_solid, s_faces, exact=lambda face_id: None, tolerance=0.0):
    """With both sides' faces by STEP #id (compare_occt --faces and brepscope_face_areas):
    (class, reason) for the faces whose areas differ, or None when no face differs.
    exact(#id) gives a face's closed-form area where there is one (closed_form_area.py), the
    strongest evidence; else OCCT's mesh is the third opinion. `tolerance` is the file's
    linear tolerance (brepscope_face_areas' linear_tolerance)."""
    occt = {}
    for f in o_solid.get("face_list") or []:
        occt.setdefault(f.get("step_id"), f)
    differing, unexplained, doubled, ours_wrong, occt_wrong, missing = [], [], [], [], [], 0
    inconsistent, within_tolerance = [], []
    for f in s_faces:
        g = occt.get(f.get("step_id"))
        if g is None or not f.get("step_id"):
            missing += 1
            continue
        if "problem" in f:
            differing.append(f)
            cf = exact(f["step_id"])
            what = (f"#{f['step_id']} {f['type']} unmeasured ({f['problem']}), OCCT "
                    f"{g['area']:.9g}" + (f" closed form {cf:.9g}" if cf is not None else ""))
            unexplained.append(what)
            continue
        if rel(f["area"], g["area"]) <= FACE_REL:
            continue
        differing.append(f)
        what = f"#{f['step_id']} {f['type']} ours {f['area']:.9g} OCCT {g['area']:.9g}"
        if g.get("area_mesh") is not None:
            what += f" mesh {g['area_mesh']:.9g}"
        ratio = g["area"] / f["area"] if f["area"] else 0.0
        cf = exact(f["step_id"])
        if cf is not None:
            what += f" closed form {cf:.9g}"
        # A face's area is defined only to about d x perimeter, d the file's linear
        # tolerance or, where the file disagrees with itself by more (a vertex off its
        # edge's curve, an edge off the surface, a p-curve off the edge: `gap`), that gap:
        # readers that trust different entities differ within that band.
        gap, tol = f.get("gap", 0.0), tolerance
        band = max(gap, tol) * f.get("perimeter", 0.0)
        if band > 0.0 and abs(f["area"] - g["area"]) <= band and (
                cf is None or abs(f["area"] - cf) <= band):
            if gap > tol:
                inconsistent.append(what + f" (boundary gap {gap:.3g} x perimeter "
                                    f"{f['perimeter']:.4g} = {band:.3g})")
            else:
                within_tolerance.append(what + f" (tolerance {tol:.3g} x perimeter "
                                        f"{f['perimeter']:.4g} = {band:.3g})")
        elif (cf is not None and rel(g["area"], cf) < CLOSED_FORM_REL and
                rel(f["area"], cf) > CLOSED_FORM_MARGIN * max(rel(g["area"], cf), 1e-10)):
            ours_wrong.append(what)
        elif (cf is not None and rel(f["area"], cf) < CLOSED_FORM_REL and
              rel(g["area"], cf) > CLOSED_FORM_MARGIN * max(rel(f["area"], cf), 1e-10)):
            occt_wrong.append(what)
        elif (cf is not None and band > 0.0 and abs(f["area"] - cf) <= band <
              abs(g["area"] - cf)):
            # The band bounds what the file's own inconsistency can move the area by; the
            # closed form and ours lie within it of each other, OCCT beyond it: nothing in
            # the file supports OCCT's value.
            occt_wrong.append(what + f" (ours within the band {band:.3g} of the closed form, "
                              f"OCCT {abs(g['area'] - cf):.3g} off)")
        elif (cf is not None and band > 0.0 and abs(g["area"] - cf) <= band <
              abs(f["area"] - cf)):
            ours_wrong.append(what + f" (OCCT within the band {band:.3g} of the closed form, "
                              f"ours {abs(f['area'] - cf):.3g} off)")
        elif (cf is not None and g.get("area_mesh") is not None and
              rel(g["area_mesh"], cf) * MESH_MARGIN < min(rel(f["area"], cf), rel(g["area"], cf))):
            # The closed form and OCCT's mesh agree, and both exact answers are off.
            ours_wrong.append(what + " (OCCT off too)")
            occt_wrong.append(what + " (ours off too)")
        elif f["area"] < 0.0:
            ours_wrong.append(what + " (negative)")
        elif f["type"] == "revolution" and round(ratio) >= 2 and abs(ratio - round(ratio)) < DOUBLING:
            doubled.append(what)
        elif (g.get("area_mesh") is not None and rel(g["area"], g["area_mesh"]) < MESH_FACE and
              rel(f["area"], g["area_mesh"]) >
              MESH_MARGIN * max(rel(g["area"], g["area_mesh"]), MESH_FLOOR)):
            ours_wrong.append(what)
        elif (g.get("area_mesh") is not None and rel(f["area"], g["area_mesh"]) < MESH_FACE and
              rel(g["area"], g["area_mesh"]) >
              MESH_MARGIN * max(rel(f["area"], g["area_mesh"]), MESH_FLOOR)):
            occt_wrong.append(what)
        else:
            unexplained.append(what)
    if not differing:
        return None
    parts = []
    if doubled:
        parts.append(f"{len(doubled)} revolution face(s) OCCT = k x ours (k = 2, 3, ...): " +
                     ", ".join(doubled[:3]))
    if ours_wrong:
        parts.append(f"{len(ours_wrong)} face(s) against ours (the closed form, or OCCT's exact "
                     "area and mesh, agree without us): " + ", ".join(ours_wrong[:3]))
    if occt_wrong:
        parts.append(f"{len(occt_wrong)} face(s) against OCCT (the closed form, or ours and "
                     "OCCT's mesh, agree without OCCT's exact area): " + ", ".join(occt_wrong[:3]))
    if inconsistent:
        parts.append(f"{len(inconsistent)} face(s) the file writes inconsistently, the areas "
                     "within the band its gap allows: " + ", ".join(inconsistent[:3]))
    if within_tolerance:
        parts.append(f"{len(within_tolerance)} face(s) whose areas differ by less than the "
                     "file's tolerance allows: " + ", ".join(within_tolerance[:3]))
    if unexplained:
        parts.append(f"{len(unexplained)} other face(s): " + ", ".join(unexplained[:3]))
    if missing:
        parts.append(f"{missing} face(s) without a common #id")
    detail = "; ".join(parts)
    def how(faces):
        return "closed form" if any("closed form" in w for w in faces) else "OCCT's mesh"

    # One face of ours shown wrong makes the solid's answer wrong, whatever the other faces.
    if ours_wrong:
        return "ours wrong", f"on faces decided by {how(ours_wrong)}; " + detail
    if unexplained:
        return "unknown", "faces differ; " + detail
    if inconsistent and not occt_wrong and not doubled:
        return "file inconsistent", "faces whose boundary the file writes off its own " \
            "geometry, both answers within the band; " + detail
    if within_tolerance and not occt_wrong and not doubled:
        return "within the file's tolerance", "faces whose areas differ by less than " \
            "tolerance x perimeter; " + detail
    if doubled and not occt_wrong:
        return "OCCT wrong", "revolution face areas whole multiples of ours; " + detail
    return "OCCT wrong", f"on faces decided by {how(occt_wrong)}; " + detail


def has_revolution(o, s):
    return (o.get("surface_types", {}).get("revolution", 0) > 0 or
            s.get("surface_types", {}).get("revolution", 0) > 0)


def classify_measures(o, s, mesh_solid, face_solid=None, our_faces=None,
                      exact=lambda face_id: None, tolerance=0.0):
    """None when area and volume agree to REL_TOL; else (class, reason)."""
    area, volume, partial = our_measures(s)
    da, dv = rel(o.get("area"), area), rel(o.get("volume"), volume)
    if da <= REL_TOL and dv <= REL_TOL:
        return None
    what = (f"area OCCT {o.get('area')} ours {area} (rel {da:.2e}); volume OCCT "
            f"{o.get('volume')} ours {volume} (rel {dv:.2e})")
    bucket = size_bucket(max(da, dv))
    uncertain = s.get("volume_uncertainty") or 0.0
    if (not partial and da <= REL_TOL and volume is not None and o.get("volume") is not None and
            abs(volume - o["volume"]) <= uncertain):
        # The faces do not close: the volume depends on the point it is taken about by up to
        # the uncertainty info reports, and the two answers lie within it.
        return "file inconsistent", (f"{bucket}; the faces do not close (|sum of n dA| "
                                     f"{s.get('closure'):.3g}): the volume is defined only to "
                                     f"+-{uncertain:.3g}, the answers {abs(volume - o['volume']):.3g} "
                                     "apart; " + what)
    area_doubt = s.get("area_uncertainty") or 0.0
    if (not partial and area_doubt > 0.0 and o.get("area") is not None and
            abs(area - o["area"]) <= area_doubt and
            (dv <= REL_TOL or (volume is not None and o.get("volume") is not None and
                               abs(volume - o["volume"]) <= uncertain))):
        # Faces whose loops the file writes across themselves: the area is defined only to
        # the doubt info reports, and the two answers lie within it.
        doubtful = [r.get("step_id") for r in s.get("face_remarks") or []
                    if (r.get("area_uncertainty") or 0.0) > 0.0]
        return "file inconsistent", (f"{bucket}; faces the file leaves in doubt {doubtful[:5]}: "
                                     f"the area is defined only to +-{area_doubt:.3g}, the "
                                     f"answers {abs(area - o['area']):.3g} apart; " + what)
    if partial:
        n, names = unmeasured(s)
        extra = ""
        if face_solid is not None and our_faces is not None:
            v = face_verdict(face_solid, our_faces, exact, tolerance)
            extra = "; " + v[1] if v else ""
        return "ours unmeasured", f"{bucket}; {n} unmeasured face(s) {names[:5]}; " + what + extra
    if face_solid is not None and our_faces is not None:
        v = face_verdict(face_solid, our_faces, exact, tolerance)
        if v is not None and (da > REL_TOL or v[0] != "unknown"):
            return v[0], bucket + ", " + v[1] + "; " + what
    if mesh_solid is not None:
        verdicts = set()
        if da > REL_TOL:
            verdicts.add(mesh_verdict(o.get("area"), area, mesh_solid.get("area_mesh")))
        if dv > REL_TOL:
            verdicts.add(mesh_verdict(o.get("volume"), volume, mesh_solid.get("volume_mesh")))
        mesh_what = (f"; OCCT mesh area {mesh_solid.get('area_mesh')} volume "
                     f"{mesh_solid.get('volume_mesh')}")
        if len(verdicts) == 1 and None not in verdicts:
            return verdicts.pop(), bucket + ", OCCT's triangulation decides; " + what + mesh_what
        what += mesh_what
    if has_revolution(o, s):
        return "unknown", bucket + ", with surfaces of revolution; " + what
    return "unknown", bucket + "; " + what


def file_problem(o, r):
    """A file-level disagreement (one side read nothing, or the solid counts differ)."""
    info = r.get("info") or {}
    ours_solids = info.get("solids") or []
    if r.get("status") != "ok" and not ours_solids:
        return f"brepscope {r.get('status')} (exit {r.get('exit_code')})"
    if o.get("status") != "ok":
        return f"OCCT {o.get('status')}"
    if len(o.get("per_solid") or []) != len(ours_solids):
        return (f"solid count: OCCT {len(o.get('per_solid') or [])}, ours {len(ours_solids)}"
                f" (OCCT free shells {o.get('free_shells')}, ours "
                f"{len(info.get('free_shells') or [])})")
    return None


def percentile(v, p):
    if not v:
        return float("nan")
    v = sorted(v)
    k = min(len(v) - 1, max(0, math.ceil(p / 100 * len(v)) - 1))
    return v[k]


def cmd_compare(a):
    ours = read_records(a.ours)
    occt = read_records(a.occt)
    mesh = read_records(a.mesh_check) if a.mesh_check else {}
    our_faces = read_records(a.ours_faces) if a.ours_faces else {}
    lines = []
    say = lines.append

    # Our side alone: states and times.
    st = Counter(r["status"] for r in ours.values())
    secs = [r["seconds"] for r in ours.values()]
    say(f"brepscope: {len(ours)} files: " + ", ".join(f"{k} {v}" for k, v in sorted(st.items())))
    if secs:
        say(f"  seconds per file (wall, whole `info --json --mm`): median {statistics.median(secs):.3f},"
            f" p90 {percentile(secs, 90):.3f}, p99 {percentile(secs, 99):.3f}, max {max(secs):.3f},"
            f" total {sum(secs):.0f}")
        cpu = [r["cpu_seconds"] for r in ours.values()]
        say(f"  CPU seconds per file (the child's user + system): median "
            f"{statistics.median(cpu):.3f}, p90 {percentile(cpu, 90):.3f}, p99 "
            f"{percentile(cpu, 99):.3f}, max {max(cpu):.3f}, total {sum(cpu):.0f}")
        rss = [r["max_rss_mb"] for r in ours.values()]
        say(f"  peak RSS MB: median {statistics.median(rss):.1f}, max {max(rss):.1f}")
        say("  slowest by CPU time (CPU s, wall s, faces in solids):")
        for r in sorted(ours.values(), key=lambda r: -r["cpu_seconds"])[:10]:
            faces = sum(s.get("faces", 0) for s in ((r.get("info") or {}).get("solids") or []))
            say(f"    {r['cpu_seconds']:8.2f} {r['seconds']:8.2f} {faces:6}  {r['status']:7}  "
                f"{r['file']}")
    for r in ours.values():
        if r["status"] != "ok":
            say(f"  {r['status']}: {r['file']} exit {r.get('exit_code')} "
                f"{(r.get('stderr') or '').strip()[-200:]!r}")
    ost = Counter(r.get("status") for r in occt.values())
    say(f"OCCT: {len(occt)} files: " + ", ".join(f"{k} {v}" for k, v in sorted(ost.items())))
    times = {}  # compare_occt's OUT.times.tsv: file, status, wall s, CPU s, peak RSS MB
    if os.path.exists(a.occt + ".times.tsv"):
        for line in open(a.occt + ".times.tsv", encoding="utf-8"):
            f = line.rstrip("\n").split("\t")
            if len(f) == 5 and f[0] in occt:
                times[f[0]] = (float(f[2]), float(f[3]), float(f[4]))
    if times:
        w = [t[0] for t in times.values()]
        c = [t[1] for t in times.values()]
        say(f"  OCCT seconds per file (read, transfer, counts, BRepGProp to 1e-9), wall: median "
            f"{statistics.median(w):.3f}, p90 {percentile(w, 90):.3f}, p99 {percentile(w, 99):.3f},"
            f" max {max(w):.3f}; CPU: median {statistics.median(c):.3f}, p90 "
            f"{percentile(c, 90):.3f}, p99 {percentile(c, 99):.3f}, max {max(c):.3f}, total "
            f"{sum(c):.0f}")
        for k, t in sorted(times.items(), key=lambda kv: -kv[1][1])[:5]:
            say(f"    {t[1]:8.2f} {t[0]:8.2f}  {k}")
    for r in occt.values():
        if r.get("status") != "ok":
            say(f"  {r.get('status')}: {r['file']}")

    both = sorted(set(ours) & set(occt))
    say(f"files in both: {len(both)} (only ours {len(set(ours) - set(occt))}, only OCCT "
        f"{len(set(occt) - set(ours))})")

    diffs = []  # one dict per disagreement
    n_solids = n_topo_eq = n_meas_eq = n_both_eq = 0
    methods = Counter()
    unmeasured_solids = []
    file_level = []
    for f in sorted(ours):  # our side alone: every file, whether OCCT has read it or not
        for i, s in enumerate((ours[f].get("info") or {}).get("solids") or []):
            n, names = unmeasured(s)
            if n:
                unmeasured_solids.append((f, i, n, names))
    for f in both:
        o, r = occt[f], ours[f]
        info = r.get("info") or {}
        our_solids = info.get("solids") or []
        prob = file_problem(o, r)
        if prob:
            file_level.append((f, prob))
            diffs.append({"file": f, "solid": None, "class": "file", "reason": prob})
        osol = o.get("per_solid") or []
        if not osol or not our_solids:
            continue
        pairs, method = match_solids(osol, our_solids)
        methods[method] += 1
        msol = (mesh.get(f) or {}).get("per_solid") or []
        for i, j in pairs:
            oo, ss = osol[i], our_solids[j]
            n_solids += 1
            t = classify_topology(oo, ss)
            if t and t[0] == "unknown":
                t = classify_topology(oo, ss, file_topology(a.models, f, ss.get("step_id")))
            mm = msol[i] if i < len(msol) else None
            of = (our_faces.get(f) or {}).get("solids") or []
            m = classify_measures(oo, ss, mm, mm if mm and "face_list" in mm else None,
                                  of[j]["faces"] if j < len(of) else None,
                                  functools.partial(exact_face_area, a.models, f),
                                  (our_faces.get(f) or {}).get("linear_tolerance", 0.0))
            n_topo_eq += t is None
            n_meas_eq += m is None
            n_both_eq += t is None and m is None
            base = {"file": f, "occt_solid": i, "solid": j, "match": method,
                    "occt": {k: oo.get(k) for k in TOPO_KEYS + ("area", "volume")},
                    "ours": {k: ss.get(k) for k in TOPO_KEYS + ("area", "volume")},
                    "surface_types_occt": oo.get("surface_types"),
                    "surface_types_ours": ss.get("surface_types")}
            if t:
                diffs.append(dict(base, kind="topology", **{"class": t[0], "reason": t[1]}))
            if m:
                area, volume, _ = our_measures(ss)
                diffs.append(dict(base, kind="measures", rel_area=rel(oo.get("area"), area),
                                  rel_volume=rel(oo.get("volume"), volume),
                                  **{"class": m[0], "reason": m[1]}))

    def pct(k):
        return f"{k} ({100.0 * k / n_solids:.2f} %)" if n_solids else "0"

    say(f"solids compared: {n_solids} (files matched index by index {methods['order']}, "
        f"re-paired by cost {methods['cost']})")
    say(f"  F/E/V with seams and degenerate edges apart equal: {pct(n_topo_eq)}")
    say(f"  area and volume within {REL_TOL:g} relative: {pct(n_meas_eq)}")
    say(f"  both: {pct(n_both_eq)}")
    say(f"solids with unmeasured faces (ours): {len(unmeasured_solids)}")
    for f, i, n, names in unmeasured_solids[:40]:
        # brepscope_face_areas names the faces and says why, when it was run on the file.
        solids = (our_faces.get(f) or {}).get("solids") or []
        why = [f"#{x['step_id']} {x['type']}: {x['problem']}"
               for x in (solids[i]["faces"] if i < len(solids) else []) if "problem" in x]
        say(f"    {f} solid {i}: {n} {names[:5] or why[:4]}")
    say(f"file-level disagreements: {len(file_level)}")
    for f, p in file_level[:40]:
        say(f"    {f}: {p}")
    groups = defaultdict(list)
    for d in diffs:
        if d["class"] != "file":
            groups[(d["kind"], d["class"])].append(d)
    for (kind, cls), ds in sorted(groups.items()):
        say(f"{kind} / {cls}: {len(ds)} solids in {len({d['file'] for d in ds})} files")
        by_reason = defaultdict(list)
        for d in ds:
            by_reason[d["reason"].split(";")[0]].append(d)
        for reason, rs in sorted(by_reason.items(), key=lambda kv: -len(kv[1])):
            say(f"  {len(rs):6}  {reason}")
            seen = set()
            for d in rs:  # examples from different files
                if len(seen) >= a.examples or d["file"] in seen:
                    continue
                seen.add(d["file"])
                types = ",".join(f"{k}:{v}" for k, v in sorted((d.get("surface_types_occt") or
                                                                 {}).items()))
                say(f"          e.g. {d['file']} solid {d['solid']} (OCCT {d['occt_solid']}, "
                    f"{types}): {d['reason'].split(';', 1)[-1].strip()}")
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if a.report:
        with open(a.report, "w", encoding="utf-8") as fh:
            fh.write(text)
    if a.diffs:
        with open(a.diffs, "w", encoding="utf-8") as fh:
            for d in diffs:
                fh.write(json.dumps(d) + "\n")
    return 0


def cmd_exact(a):
    """Our faces against the closed forms alone, no OCCT: every planar face of lines and arcs,
    cylindrical face of lines, circles and ellipses and full revolution closed_form_area.py
    covers, and every face left unmeasured."""
    faces = read_records(a.ours_faces)
    checked = 0
    wrong, unmeasured = [], []
    for label in sorted(faces):
        for solid in faces[label].get("solids", []):
            for f in solid.get("faces", []):
                if "problem" in f:
                    unmeasured.append({"file": label, "step_id": f["step_id"],
                                       "problem": f["problem"]})
                    continue
                if (f.get("type") not in ("plane", "revolution", "cylinder") or
                        f.get("step_id") is None):
                    continue
                exact = exact_face_area(a.models, label, f["step_id"])
                if exact is None:
                    continue
                checked += 1
                if abs(f["area"] - exact) > a.relative * abs(exact) + a.absolute:
                    wrong.append({"file": label, "step_id": f["step_id"], "type": f["type"],
                                  "ours": f["area"], "closed_form": exact})
    lines = [f"brepscope_face_areas records: {len(faces)} files; {checked} faces with a "
             f"closed form; {len(wrong)} differ by more than {a.relative:g} (relative) in "
             f"{len({w['file'] for w in wrong})} files; {len(unmeasured)} faces unmeasured in "
             f"{len({u['file'] for u in unmeasured})} files"]
    for w in wrong[:a.examples]:
        lines.append(f"  differs: {w['file']} #{w['step_id']} {w['type']}: ours {w['ours']!r}, "
                     f"closed form {w['closed_form']!r}")
    for u in Counter(u["problem"] for u in unmeasured).most_common():
        lines.append(f"  unmeasured: {u[1]} x {u[0]}")
    print("\n".join(lines))
    if a.diffs:
        with open(a.diffs, "w", encoding="utf-8") as fh:
            for d in wrong + unmeasured:
                fh.write(json.dumps(d) + "\n")
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="brepscope info --json --mm on every file, isolated")
    r.add_argument("--brepscope", required=True, help="the brepscope executable")
    r.add_argument("--out", required=True, help="JSON-lines output, one record per file")
    r.add_argument("--resume", action="store_true", help="skip files already in --out")
    r.add_argument("--jobs", type=int, default=2)
    r.add_argument("--timeout", type=float, default=300.0, help="CPU seconds per file")
    r.add_argument("--wall-factor", type=float, default=10.0,
                   help="wall-clock limit in multiples of --timeout")
    r.add_argument("--memory-mb", type=int, default=4000, help="address-space limit per file")
    r.add_argument("inputs", nargs="+")
    c = sub.add_parser("compare", help="brepscope against OCCT, classified")
    c.add_argument("--ours", required=True)
    c.add_argument("--occt", required=True)
    c.add_argument("--mesh-check", help="compare_occt --reference --mesh [--faces] records "
                   "(a subset of the files)")
    c.add_argument("--ours-faces", help="brepscope_face_areas records of the same files")
    c.add_argument("--models", help="the folder of the STEP files, for the closed-form areas "
                   "of planar and revolved faces (closed_form_area.py)")
    c.add_argument("--report", help="write the summary here too")
    c.add_argument("--diffs", help="every disagreement, one JSON line each")
    c.add_argument("--examples", type=int, default=5, help="examples printed per class")
    e = sub.add_parser("exact", help="brepscope's face areas against the closed forms, no OCCT")
    e.add_argument("--ours-faces", required=True, help="brepscope_face_areas records")
    e.add_argument("--models", required=True, help="the folder the records' file names are in")
    e.add_argument("--relative", type=float, default=1e-6)
    e.add_argument("--absolute", type=float, default=1e-9, help="model units squared")
    e.add_argument("--diffs", help="every disagreement and unmeasured face, one JSON line each")
    e.add_argument("--examples", type=int, default=10)
    a = p.parse_args()
    if a.cmd == "exact":
        return cmd_exact(a)
    return cmd_run(a) if a.cmd == "run" else cmd_compare(a)


if __name__ == "__main__":
    sys.exit(main())
