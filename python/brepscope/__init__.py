"""brepscope: read STEP B-Reps, score how hard they are to mesh with hexahedra, find their
cyclic symmetry.

    import brepscope
    part = brepscope.read("bracket.step")
    part.info()                          # the same dictionary as `brepscope info --json`
    part.complexity(element_size=2.0)    # `brepscope complexity --json`
    part.symmetry(axis="auto")           # `brepscope symmetry --json`
    mesh = part.tessellate()             # NumPy: vertices, triangles, face_ids

A file with no B-Rep raises brepscope.ReadError, whose .diagnostics list says what the
reader found (line, column, step_id, kind, message).
"""

from ._brepscope import Part, ReadError, __version__, read

__all__ = ["Part", "ReadError", "read", "__version__"]
