"""`python3 -m brepscope FILE...`: each file's info, complexity and symmetry as one JSON
line, like `brepscope analyze --json` (for a quick check that the module works)."""

import json
import sys

from . import ReadError, read


def main(argv):
    if not argv:
        print("usage: python3 -m brepscope FILE...", file=sys.stderr)
        return 2
    rc = 0
    for path in argv:
        try:
            part = read(path)
        except ReadError as e:
            print(f"{e}", file=sys.stderr)
            rc = 1
            continue
        print(json.dumps({"info": part.info(), "complexity": part.complexity(),
                          "symmetry": part.symmetry()}))
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
