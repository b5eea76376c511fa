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

# A solid with a face whose loops the file writes across themselves: the areas differ by
# less than the area uncertainty brepscope reports (and the volumes by less than theirs):
# the file does not define it better; beyond it, nothing is decided.
doubt_o = {"area": 159.0931, "volume": 107.9421, "faces": 40}
doubt_s = {"area": 159.0987, "volume": 107.9458, "area_uncertainty": 0.0115,
           "volume_uncertainty": 0.0668, "closure": 0.0057, "faces": 40,
           "face_remarks": [{"face": 38, "step_id": 1291, "area_uncertainty": 0.0115,
                             "remark": "its loops as the file writes them cross"}]}
v = lc.classify_measures(doubt_o, doubt_s, None)
check(v[0], "file inconsistent", "areas within the area uncertainty")
check("[1291]" in v[1], True, "the doubtful face named")
v = lc.classify_measures(doubt_o, dict(doubt_s, area_uncertainty=1e-3), None)
check(v[0], "unknown", "areas farther apart than the area uncertainty")
