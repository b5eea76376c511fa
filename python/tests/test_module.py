"""The Python module against the CLI: the same dictionaries as its JSON on every fixture,
a watertight NumPy mesh, and bad input raised with the reader's diagnostics."""

import json
import subprocess

import numpy as np
import pytest

import brepscope
from conftest import FIXTURES, fixture_files

TIMING = {"read_seconds", "import_seconds"}


def cli_json(exe, *args):
    done = subprocess.run([exe, *map(str, args), "--json"], capture_output=True, text=True)
    assert done.returncode in (0, 3, 4), done.stderr
    return json.loads(done.stdout)


def untimed(d):
    return {k: v for k, v in d.items() if k not in TIMING}


@pytest.mark.parametrize("path", fixture_files(), ids=lambda p: p.name)
def test_dictionaries_equal_the_cli_json(exe, path):
    part = brepscope.read(str(path))
    assert untimed(part.info()) == untimed(cli_json(exe, "info", path))
    assert part.complexity(element_size=2.0) == cli_json(exe, "complexity", path,
                                                         "--element-size", "2")
    assert part.symmetry() == cli_json(exe, "symmetry", path)
    analyzed = cli_json(exe, "analyze", path)
    # analyze's element size is the module's default; its complexity leaves the import's
    # diagnostics to its info.
    ours = part.complexity()
    ours.pop("diagnostics"), ours.pop("suppressed_diagnostics"), ours.pop("errors")
    assert ours == analyzed["complexity"]
    assert part.symmetry(axis="auto") == cli_json(exe, "symmetry", path, "--axis", "auto")


@pytest.mark.parametrize("name", ["cube.step", "flange_7.step", "torus.step", "blade_hub_5.step",
                                  "sphere.step", "holed_plate_6.step"])
def test_mesh_is_watertight(name):
    mesh = brepscope.read(str(FIXTURES / name)).tessellate()
    v, t, f = mesh["vertices"], mesh["triangles"], mesh["face_ids"]
    assert v.dtype == np.float64 and v.shape[1] == 3 and len(v) > 0
    assert t.dtype == np.uint32 and t.shape[1] == 3 and len(t) > 0
    assert f.shape == (len(t),)
    assert mesh["failed_faces"] == []
    assert t.max() < len(v)
    # Every undirected edge used by exactly two triangles, once each way.
    directed = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    pairs, counts = np.unique(np.sort(directed, axis=1), axis=0, return_counts=True)
    assert (counts == 2).all()
    assert len(np.unique(directed, axis=0)) == len(directed)
    # Every face of the solid has triangles.
    faces = brepscope.read(str(FIXTURES / name)).info()["solids"][0]["faces"]
    assert len(np.unique(f)) == faces


def test_placed_and_definition_meshes():
    part = brepscope.read(str(FIXTURES / "cube.step"))
    placed, once = part.tessellate(), part.tessellate(definitions=True)
    assert len(placed["triangles"]) == len(once["triangles"])  # one placement


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def cube_with(tmp_path, name, line, replacement):
    """The cube fixture with one entity line replaced; the original text and the file."""
    text = (FIXTURES / "cube.step").read_text()
    assert line in text
    return text, write(tmp_path, name, text.replace(line, replacement))


def test_no_brep_raises_with_the_diagnostics(tmp_path):
    text, broken = cube_with(tmp_path, "no_shell.step", "#312=MANIFOLD_SOLID_BREP('',#311);",
                             "#312=MANIFOLD_SOLID_BREP('',#9999);")
    with pytest.raises(brepscope.ReadError) as e:
        brepscope.read(str(broken))
    assert "no B-Rep" in str(e.value)
    assert e.value.file == str(broken)
    at_312 = [d for d in e.value.diagnostics if d["step_id"] == 312]
    assert at_312, e.value.diagnostics
    assert at_312[0]["severity"] == "error"
    assert at_312[0]["line"] == text.splitlines().index("#312=MANIFOLD_SOLID_BREP('',#311);") + 1


def test_not_step_raises(tmp_path):
    with pytest.raises(brepscope.ReadError) as e:
        brepscope.read(str(write(tmp_path, "x.step", "hello\n")))
    assert e.value.diagnostics[0]["kind"] == "not_step"
    assert e.value.diagnostics[0]["line"] == 1


def test_read_with_errors_is_a_part_unless_strict(tmp_path):
    # One face's surface is missing: the solid is read without it (exit 4 in the CLI).
    _, broken = cube_with(tmp_path, "one_face_bad.step", "#275=ADVANCED_FACE('',(#274),#58,.T.);",
                          "#275=ADVANCED_FACE('',(#274),#9998,.T.);")
    part = brepscope.read(str(broken))
    assert part.exit_code == 4
    assert any(d["step_id"] == 275 for d in part.diagnostics)
    with pytest.raises(brepscope.ReadError):
        brepscope.read(str(broken), strict=True)


def test_bad_arguments_raise_value_errors():
    part = brepscope.read(str(FIXTURES / "cube.step"))
    with pytest.raises(ValueError):
        part.complexity(element_size=-1.0)
    with pytest.raises(ValueError):
        part.complexity(view="sideways")
    with pytest.raises(ValueError):
        part.symmetry(axis="0,0,0,0,0,0")
    with pytest.raises(brepscope.ReadError):
        brepscope.read("/no/such/file.step")


def test_native_file_reads_as_its_step_file(exe, tmp_path):
    step_file = FIXTURES / "flange_7.step"
    native = tmp_path / "flange_7.bsm"
    done = subprocess.run([exe, "convert", str(step_file), str(native)], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    a, b = brepscope.read(str(step_file)), brepscope.read(str(native))
    assert b.file == str(native)
    drop = TIMING | {"file"}
    assert {k: v for k, v in a.info().items() if k not in drop} == \
        {k: v for k, v in b.info().items() if k not in drop}
    assert a.complexity(element_size=2.0) | {"file": None} == \
        b.complexity(element_size=2.0) | {"file": None}
    assert a.symmetry() | {"file": None} == b.symmetry() | {"file": None}


def test_an_assembly_read_by_definition(tmp_path):
    # The cube placed twice by the product's representation (#900 at the origin, #903 at
    # x = 20): two placements of one B-Rep, and one node per representation.
    text = (FIXTURES / "cube.step").read_text().replace(
        "#327=SHAPE_DEFINITION_REPRESENTATION(#326,#317);",
        "#327=SHAPE_DEFINITION_REPRESENTATION(#326,#920);")
    assembly = ("#901=CARTESIAN_POINT('',(0.,0.,0.));\n#902=CARTESIAN_POINT('',(20.,0.,0.));\n"
                "#904=DIRECTION('',(0.,0.,1.));\n#905=DIRECTION('',(1.,0.,0.));\n"
                "#900=AXIS2_PLACEMENT_3D('',#901,#904,#905);\n"
                "#903=AXIS2_PLACEMENT_3D('',#902,#904,#905);\n"
                "#910=REPRESENTATION_MAP(#900,#317);\n"
                "#911=MAPPED_ITEM('',#910,#900);\n#912=MAPPED_ITEM('',#910,#903);\n"
                "#920=SHAPE_REPRESENTATION('pair',(#900,#911,#912),#5);\nENDSEC;")
    path = write(tmp_path, "pair.step", text.replace("ENDSEC;\nEND-ISO", assembly + "\nEND-ISO"))
    every = brepscope.read(str(path)).info()
    once = brepscope.read(str(path), definitions=True).info()
    assert every["every_placement"] and not once["every_placement"]
    assert [s["placements"] for s in every["solids"]] == [1, 1]
    assert [s["placements"] for s in once["solids"]] == [2]
    assert once["assembly"] == every["assembly"]
    assert [n["instances"] for n in every["assembly"]["nodes"]] == [2, 1]
    placed = brepscope.read(str(path)).tessellate()
    assert len(placed["triangles"]) == 2 * len(brepscope.read(str(path)).tessellate(
        definitions=True)["triangles"])
