#!/usr/bin/env python3
"""library_corpus.py's classification of disagreements with Open CASCADE, on hand-made
records (the rules decide the KiCad figures, so each is tested on its own). Run by CTest."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "bench"))
import library_corpus as lc  # noqa: E402


def face(step_id, area, gap=0.0, perimeter=4.0, kind="torus"):
    return {"step_id": step_id, "type": kind, "area": area, "gap": gap, "perimeter": perimeter}


def check(got, want, what):
    if got != want:
        sys.exit(f"FAIL {what}: got {got!r}, want {want!r}")
    print(f"ok   {what}")


# A face whose boundary the file writes 1e-6 off its geometry (band 1e-6 x 4 = 4e-6): ours
# 8e-7 from the closed form, OCCT 1e-5 from it. The old rule (closed form within 1e-6
# relative of one answer and a hundred times farther from the other) decided nothing.
exact = {7: 0.8473706}
ours = [face(7, 0.8473714, gap=1e-6)]
occt = {"face_list": [{"step_id": 7, "type": "torus", "area": 0.8473806}]}
v = lc.face_verdict(occt, ours, exact=exact.get, tolerance=2e-7)
check(v[0] if v else None, "OCCT wrong", "OCCT beyond the band the file's gap allows")
# The mirror: OCCT within the band, ours beyond it.
v = lc.face_verdict({"face_list": [{"step_id": 7, "type": "torus", "area": 0.8473714}]},
                    [face(7, 0.8473806, gap=1e-6)], exact=exact.get, tolerance=2e-7)
check(v[0] if v else None, "ours wrong", "ours beyond the band")
# Both within the band of each other: the file does not define the area better.
v = lc.face_verdict({"face_list": [{"step_id": 7, "type": "torus", "area": 0.8473740}]},
                    [face(7, 0.8473714, gap=1e-6)], exact=exact.get, tolerance=2e-7)
check(v[0] if v else None, "file inconsistent", "both within the band")

# A solid whose faces do not close: the areas agree, the volumes lie within the uncertainty
# brepscope reports; beyond it, nothing is decided.
solid_o = {"area": 377.648954, "volume": 168.447771, "faces": 33}
solid_s = {"area": 377.648953, "volume": 168.447354, "closure": 4.1e-4,
           "volume_uncertainty": 2.8e-3, "faces": 33}
v = lc.classify_measures(solid_o, solid_s, None)
check(v[0], "file inconsistent", "volumes within the volume uncertainty")
v = lc.classify_measures(solid_o, dict(solid_s, volume_uncertainty=1e-4), None)
check(v[0], "unknown", "volumes farther apart than the uncertainty")
