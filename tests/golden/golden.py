#!/usr/bin/env python3
"""Golden results of `brepscope analyze`: one reviewed JSON per fixture and per corpus file.

Each golden file holds `brepscope analyze FILE --json --threads 1` with the timing fields
(keys ending in "seconds") removed, the file's path written as `fixtures/step/NAME` or
`corpus/step/NAME` wherever the output names it, and the command's exit code as a first key
`exit_code`. A change in any number, count or string is then a failed test until the golden
is regenerated (scripts/update-golden) and the change reviewed in `git diff tests/golden`.

Used by CTest (`golden.py check ...`, one test per golden file) and by scripts/update-golden.
Python standard library only. tests/golden/README.md describes the layout.
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys

GOLDEN_DIR = pathlib.Path(__file__).resolve().parent
# Exit code CTest reads as "skipped" (SKIP_RETURN_CODE in tests/golden/CMakeLists.txt).
SKIP = 77
# Differences printed per file before the rest are only counted.
MAX_SHOWN = 40
# The sets of files with goldens: name -> (folder of the goldens, neutral prefix).
SETS = ("fixtures", "corpus")
# Objects and lists shorter than this (with their indent) are written on one line.
LINE = 96


def source_dir():
    """The project's source folder: BREPSCOPE_SOURCE_DIR (CTest sets it) or this file's."""
    env = os.environ.get("BREPSCOPE_SOURCE_DIR")
    return pathlib.Path(env) if env else GOLDEN_DIR.parents[1]


def step_dir(which, source=None):
    """Where the STEP files of a set are: the fixtures in the repository, the corpus in
    `../shared/corpus/step` beside the source folder (never copied into the project).
    None when that folder is absent."""
    source = pathlib.Path(source) if source else source_dir()
    d = source / "fixtures" / "step" if which == "fixtures" else \
        (source / ".." / "shared" / "corpus" / "step").resolve()
    return d if d.is_dir() else None


def step_files(which, source=None):
    d = step_dir(which, source)
    if d is None:
        return []
    return sorted(p for p in d.iterdir()
                  if p.is_file() and p.suffix.lower() in (".stp", ".step"))


def golden_path(which, name):
    return GOLDEN_DIR / which / (name + ".json")


def neutral_name(which, name):
    return f"{which}/step/{name}"


def _normalise(value, path, neutral):
    if isinstance(value, dict):
        return {k: _normalise(v, path, neutral) for k, v in value.items()
                if not k.endswith("seconds")}
    if isinstance(value, list):
        return [_normalise(v, path, neutral) for v in value]
    if isinstance(value, str):
        return value.replace(path, neutral)
    return value


def analyze(exe, which, step, threads=1):
    """`brepscope analyze STEP --json --threads N`, normalised as a golden file holds it."""
    cmd = [exe, "analyze", str(step), "--json", "--threads", str(threads)]
    run = subprocess.run(cmd, capture_output=True, text=True, check=False)
    try:
        out = json.loads(run.stdout)
    except json.JSONDecodeError as e:
        raise RuntimeError(f"{' '.join(cmd)} (exit {run.returncode}) printed no JSON ({e}):\n"
                           f"{run.stdout[:2000]}{run.stderr[:2000]}") from None
    result = {"exit_code": run.returncode}
    result.update(_normalise(out, str(step), neutral_name(which, step.name)))
    return result


def _scalar(v):
    return not isinstance(v, (dict, list))


def _flat(v):
    """Written on one line: a scalar, or a list of scalars or of lists of scalars."""
    return _scalar(v) or (isinstance(v, list) and
                          all(_scalar(x) or (isinstance(x, list) and all(map(_scalar, x)))
                              for x in v))


def dumps(value, indent=0):
    """JSON with one key per line, lists of numbers and whatever fits in LINE characters on
    one line: reviewable diffs, small files. Numbers as Python writes them (the shortest text that reads back the same)."""
    one_line = json.dumps(value, ensure_ascii=False)
    if _flat(value) or indent + len(one_line) <= LINE:
        return one_line
    pad, inner = " " * indent, " " * (indent + 1)
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = [f"{inner}{json.dumps(k, ensure_ascii=False)}: {dumps(v, indent + 1)}"
                 for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    items = [inner + dumps(v, indent + 1) for v in value]
    return "[\n" + ",\n".join(items) + "\n" + pad + "]"


def differences(want, got, where=""):
    """The differences between a golden value and the output's, one line per key."""
    if isinstance(want, dict) and isinstance(got, dict):
        out = []
        for k, v in want.items():
            key = f"{where}.{k}" if where else k
            if k not in got:
                out.append(f"{key}: in the golden ({_short(v)}), missing from the output")
            else:
                out += differences(v, got[k], key)
        for k, v in got.items():
            if k not in want:
                key = f"{where}.{k}" if where else k
                out.append(f"{key}: new in the output ({_short(v)})")
        return out
    if isinstance(want, list) and isinstance(got, list):
        out = []
        if len(want) != len(got):
            out.append(f"{where}: {len(want)} items in the golden, {len(got)} in the output")
        for i, (a, b) in enumerate(zip(want, got)):
            out += differences(a, b, f"{where}[{i}]")
        for i in range(len(got), len(want)):
            out.append(f"{where}[{i}]: in the golden ({_short(want[i])}), missing from the output")
        for i in range(len(want), len(got)):
            out.append(f"{where}[{i}]: new in the output ({_short(got[i])})")
        return out
    # Exact: 1 and 1.0 are the same number (true is not 1); any other change is one to review.
    if isinstance(want, bool) or isinstance(got, bool):
        same = want is got
    else:
        same = want == got
    if same:
        return []
    return [f"{where}: golden {_short(want)}, now {_short(got)}"]


def _short(v, limit=120):
    s = json.dumps(v, ensure_ascii=False)
    return s if len(s) <= limit else s[:limit - 3] + "..."


def regenerate_hint(exe, which, name):
    return (f"If the change is intended, regenerate this golden (or, without the name, all of\n"
            f"them) and review the diff:\n"
            f"  cd {source_dir()}\n"
            f"  scripts/update-golden --exe {os.path.abspath(exe)} {which}/{name}\n"
            f"  git diff tests/golden   # then commit the golden with the change")


def check(exe, which, name, threads=1):
    """0: the output matches the golden; 1: it differs (printed); SKIP: no corpus."""
    d = step_dir(which)
    if d is None:
        print(f"SKIP {which}/{name}: the corpus folder ../shared/corpus/step beside the "
              f"source folder is absent (corpus goldens are checked only where it is)")
        return SKIP
    step = d / name
    golden = golden_path(which, name)
    if not step.is_file():
        print(f"FAIL {which}/{name}: {golden.relative_to(GOLDEN_DIR.parents[1])} has no "
              f"STEP file {step}: remove the stale golden (scripts/update-golden does)")
        return 1
    want = json.loads(golden.read_text(encoding="utf-8"))
    got = analyze(exe, which, step, threads)
    diffs = differences(want, got)
    if not diffs:
        print(f"ok   {which}/{name} ({threads} thread{'s' if threads > 1 else ''})")
        return 0
    print(f"FAIL {which}/{name}: `brepscope analyze --json --threads {threads}` differs from "
          f"tests/golden/{which}/{name}.json in {len(diffs)} place(s):")
    for line in diffs[:MAX_SHOWN]:
        print("  " + line)
    if len(diffs) > MAX_SHOWN:
        print(f"  ... and {len(diffs) - MAX_SHOWN} more")
    print(regenerate_hint(exe, which, name))
    return 1


def check_coverage():
    """Every fixture and corpus file has a golden, and every golden a file."""
    bad = []
    for which in SETS:
        d = step_dir(which)
        if d is None:
            print(f"note: no {which} folder here; its goldens are not compared with its files")
            continue
        files = {p.name for p in step_files(which)}
        goldens = {p.name[:-len(".json")] for p in (GOLDEN_DIR / which).glob("*.json")}
        bad += [f"{which}/{n}: no golden" for n in sorted(files - goldens)]
        bad += [f"{which}/{n}: golden without a STEP file" for n in sorted(goldens - files)]
        print(f"{which}: {len(files)} files, {len(goldens)} goldens")
    for line in bad:
        print("FAIL " + line)
    if bad:
        print("Run scripts/update-golden --exe <brepscope> (it adds and removes goldens), "
              "review `git diff tests/golden`, and reconfigure CMake to register the tests.")
    return 1 if bad else 0


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    c = sub.add_parser("check", help="compare one file's output with its golden")
    c.add_argument("--exe", required=True, help="the brepscope program")
    c.add_argument("--threads", type=int, default=1)
    c.add_argument("file", help="fixtures/NAME or corpus/NAME")
    sub.add_parser("coverage", help="every STEP file has a golden and every golden a file")
    a = ap.parse_args(argv)
    if a.command == "coverage":
        return check_coverage()
    which, _, name = a.file.partition("/")
    if which not in SETS or not name:
        ap.error(f"{a.file}: expected fixtures/NAME or corpus/NAME")
    return check(a.exe, which, name, a.threads)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
